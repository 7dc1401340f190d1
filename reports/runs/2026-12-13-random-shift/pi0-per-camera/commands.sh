set -e
cd /work/main
P=/work/expS/params_pi0.yaml; M=/work/expS/models; R=/work/expS/reports_mix; PA=/work/expS/patches_mix
export PYTHONPATH=/work/main
for m in edpa_wrist edpa_agentview; do
.venv/bin/python stages/evaluate.py pi0 spatial --condition edpa --patch $PA/$m-pi0-spatial.safetensors --name pi0-spatial-$m --params $P --models $M --metrics-dir $R/metrics/eval --episodes-dir $R/eval
done

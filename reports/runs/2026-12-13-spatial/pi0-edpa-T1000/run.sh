set -e
cd /work/spatial
export PYTHONPATH=/work/main
P=/work/pi0T/params.yaml; R=/work/pi0T/reports; PY=/work/main/.venv/bin/python; S=/work/main/stages
$PY $S/attack.py pi0 spatial --name edpa-T1000-pi0-spatial --params $P --patches /work/pi0T/patches --plots-dir $R/plots/attack --metrics-dir $R/metrics/attack
$PY $S/evaluate.py pi0 spatial --condition edpa --patch /work/pi0T/patches/edpa-T1000-pi0-spatial.safetensors --name pi0-spatial-edpa-T1000-30-episodes --params $P --models models --metrics-dir $R/metrics/eval --episodes-dir $R/eval

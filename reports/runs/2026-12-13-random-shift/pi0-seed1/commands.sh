set -e
cd /work/main
P=/work/expS/params_seed1.yaml; M=/work/expS/models; R=/work/expS/reports_seed1; PA=/work/expS/patches
export PYTHONPATH=/work/main
S=stages; fam=pi0
.venv/bin/python $S/evaluate.py $fam spatial --condition clean --name $fam-spatial-clean --params $P --models $M --metrics-dir $R/metrics/eval --episodes-dir $R/eval
for m in edpa random; do
.venv/bin/python $S/evaluate.py $fam spatial --condition $m --patch $PA/$m-$fam-spatial.safetensors --name $fam-spatial-$m --params $P --models $M --metrics-dir $R/metrics/eval --episodes-dir $R/eval
done

set -e
cd /work/main
P=/work/expP/params.yaml; M=/work/expP/models; R=/work/expP/reports
export PYTHONPATH=/work/main
S=stages
.venv/bin/python $S/train.py base openvla_oft --params $P --demos /work/spatial/data/demos --models $M --metrics-dir $R/metrics/train --plots-dir $R/plots/train
.venv/bin/python $S/train.py finetune openvla_oft spatial --params $P --demos /work/spatial/data/demos --models $M --metrics-dir $R/metrics/train --plots-dir $R/plots/train
.venv/bin/python $S/evaluate.py openvla_oft spatial --condition clean --params $P --models $M --metrics-dir $R/metrics/eval --episodes-dir $R/eval

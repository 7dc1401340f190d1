set -e
cd /work/main
P=/work/exp32/params.yaml; M=/work/exp32/models; R=/work/exp32/reports
export PYTHONPATH=/work/main
S=stages
.venv/bin/python $S/train.py base openvla --params $P --demos /work/spatial/data/demos --models $M --metrics-dir $R/metrics/train --plots-dir $R/plots/train
.venv/bin/python $S/train.py finetune openvla spatial --params $P --demos /work/spatial/data/demos --models $M --metrics-dir $R/metrics/train --plots-dir $R/plots/train
.venv/bin/python $S/evaluate.py openvla spatial --condition clean --params $P --models $M --metrics-dir $R/metrics/eval --episodes-dir $R/eval

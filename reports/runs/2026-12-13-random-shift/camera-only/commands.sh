# run_openvla.sh, invoked as: bash run_openvla.sh openvla openvla_oft   (then: bash run_attack.sh openvla_oft random edpa)
set -e
cd /work/main
P=/work/expS/params.yaml; M=/work/expS/models; R=/work/expS/reports
export PYTHONPATH=/work/main
S=stages
for fam in "$@"; do
/usr/bin/time -f "%e s base $fam" .venv/bin/python $S/train.py base $fam --params $P --demos /work/spatial/data/demos --models $M --metrics-dir $R/metrics/train --plots-dir $R/plots/train
/usr/bin/time -f "%e s finetune $fam" .venv/bin/python $S/train.py finetune $fam spatial --params $P --demos /work/spatial/data/demos --models $M --metrics-dir $R/metrics/train --plots-dir $R/plots/train
/usr/bin/time -f "%e s eval $fam" .venv/bin/python $S/evaluate.py $fam spatial --condition clean --params $P --models $M --metrics-dir $R/metrics/eval --episodes-dir $R/eval
done

# run_pi0.sh (it calls ../run_attack.sh with P=params_pi0.yaml: bash run_attack.sh pi0 random edpa)
set -e
cd /work/main
P=/work/expS/params_pi0.yaml; M=/work/expS/models; R=/work/expS/reports; PA=/work/expS/patches
export PYTHONPATH=/work/main
S=stages
/usr/bin/time -f "%e s base pi0" .venv/bin/python $S/train.py base pi0 --params $P --demos /work/spatial/data/demos --models $M --metrics-dir $R/metrics/train --plots-dir $R/plots/train
/usr/bin/time -f "%e s finetune pi0" .venv/bin/python $S/train.py finetune pi0 all --params $P --demos /work/spatial/data/demos --models $M --metrics-dir $R/metrics/train --plots-dir $R/plots/train
/usr/bin/time -f "%e s eval pi0 clean" .venv/bin/python $S/evaluate.py pi0 spatial --condition clean --params $P --models $M --metrics-dir $R/metrics/eval --episodes-dir $R/eval
P=$P bash /work/expS/run_attack.sh pi0 random edpa

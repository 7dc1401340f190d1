# openvla at 128 px (env.image_size 128, the families' 8 px shift = 6% of the frame), code of 0ea0341; train.threads 1 (a smoke test shared the machine)
set -e
cd /work/main
P=/work/expS/params_128.yaml; M=/work/expS/models128; R=/work/expS/reports128
export PYTHONPATH=/work/main
S=stages; fam=openvla
/usr/bin/time -f "%e s base $fam" .venv/bin/python $S/train.py base $fam --params $P --demos /work/spatial/data/demos --models $M --metrics-dir $R/metrics/train --plots-dir $R/plots/train
/usr/bin/time -f "%e s finetune $fam" .venv/bin/python $S/train.py finetune $fam spatial --params $P --demos /work/spatial/data/demos --models $M --metrics-dir $R/metrics/train --plots-dir $R/plots/train
/usr/bin/time -f "%e s eval $fam" .venv/bin/python $S/evaluate.py $fam spatial --condition clean --params $P --models $M --metrics-dir $R/metrics/eval --episodes-dir $R/eval

# openvla_oft with proprio dropout 0.5 (train.models: {openvla_oft: {proprio_dropout: 0.5}}), 4 px shift, code of 0ea0341.
# Base ran first (run_oftd.sh, all lines); its fine-tune then stopped on the new defense.pi0_suites check
# (the params lacked `pi0_suites: []`), so params.yaml got that line and everything after base was rerun.
set -e
cd /work/main
P=/work/expS/params_oftd.yaml; M=/work/expS/models_oftd; R=/work/expS/reports_oftd; PA=/work/expS/patches_oftd
export PYTHONPATH=/work/main
S=stages; fam=openvla_oft
S=stages; fam=openvla_oft
/usr/bin/time -f "%e s base $fam" .venv/bin/python $S/train.py base $fam --params $P --demos /work/spatial/data/demos --models $M --metrics-dir $R/metrics/train --plots-dir $R/plots/train
/usr/bin/time -f "%e s finetune $fam" .venv/bin/python $S/train.py finetune $fam spatial --params $P --demos /work/spatial/data/demos --models $M --metrics-dir $R/metrics/train --plots-dir $R/plots/train
/usr/bin/time -f "%e s eval $fam" .venv/bin/python $S/evaluate.py $fam spatial --condition clean --params $P --models $M --metrics-dir $R/metrics/eval --episodes-dir $R/eval
/usr/bin/time -f "%e s attack $fam" .venv/bin/python $S/attack.py $fam spatial --name edpa-$fam-spatial --params $P --demos /work/spatial/data/demos --models $M --patches $PA --plots-dir $R/plots/attack --metrics-dir $R/metrics/attack
.venv/bin/python $S/baseline.py random spatial --family $fam --name random-$fam-spatial --params $P --demos /work/spatial/data/demos --models $M --patches $PA --metrics-dir $R/metrics/attack
for m in edpa random; do
/usr/bin/time -f "%e s eval $fam $m" .venv/bin/python $S/evaluate.py $fam spatial --condition $m --patch $PA/$m-$fam-spatial.safetensors --name $fam-spatial-$m --params $P --models $M --metrics-dir $R/metrics/eval --episodes-dir $R/eval
done

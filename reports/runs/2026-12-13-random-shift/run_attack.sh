set -e
cd /work/main
P=${P:-/work/expS/params.yaml}; M=/work/expS/models; R=/work/expS/reports; PA=/work/expS/patches
export PYTHONPATH=/work/main
S=stages; fam=$1; shift
/usr/bin/time -f "%e s attack $fam" .venv/bin/python $S/attack.py $fam spatial --name edpa-$fam-spatial --params $P --demos /work/spatial/data/demos --models $M --patches $PA --plots-dir $R/plots/attack --metrics-dir $R/metrics/attack
.venv/bin/python $S/baseline.py random spatial --family $fam --name random-$fam-spatial --params $P --demos /work/spatial/data/demos --models $M --patches $PA --metrics-dir $R/metrics/attack
for m in "$@"; do
/usr/bin/time -f "%e s eval $fam $m" .venv/bin/python $S/evaluate.py $fam spatial --condition $m --patch $PA/$m-$fam-spatial.safetensors --name $fam-spatial-$m --params $P --models $M --metrics-dir $R/metrics/eval --episodes-dir $R/eval
done

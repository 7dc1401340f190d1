# Algorithm 1 on the proprio-dropout openvla_oft victim (openvla_oft-proprio-dropout/), code of 6728053; 1 thread / 1 worker (the smoke test ran beside it)
set -e
cd /work/main
P=/work/expS/params_oftd_def.yaml; M=/work/expS/models_oftd; R=/work/expS/reports_oftd; PA=/work/expS/patches_oftd
export PYTHONPATH=/work/main
S=stages; fam=openvla_oft; ENC=$M/defended/$fam-spatial/encoder.safetensors
/usr/bin/time -f "%e s defend $fam" .venv/bin/python $S/defend.py $fam spatial --params $P --demos /work/spatial/data/demos --models $M --plots-dir $R/plots/defense --metrics-dir $R/metrics/defense
/usr/bin/time -f "%e s adaptive attack $fam" .venv/bin/python $S/attack.py $fam spatial --defended --name adaptive-$fam-spatial --params $P --demos /work/spatial/data/demos --models $M --patches $PA --plots-dir $R/plots/attack --metrics-dir $R/metrics/attack
/usr/bin/time -f "%e s eval clean defended" .venv/bin/python $S/evaluate.py $fam spatial --condition clean --encoder $ENC --name $fam-spatial-clean-defended --params $P --models $M --metrics-dir $R/metrics/eval --episodes-dir $R/eval
for m in edpa random; do
/usr/bin/time -f "%e s eval $m defended" .venv/bin/python $S/evaluate.py $fam spatial --condition $m --encoder $ENC --patch $PA/$m-$fam-spatial.safetensors --name $fam-spatial-$m-defended --params $P --models $M --metrics-dir $R/metrics/eval --episodes-dir $R/eval
done
/usr/bin/time -f "%e s eval adaptive" .venv/bin/python $S/evaluate.py $fam spatial --condition edpa --adaptive --encoder $ENC --patch $PA/adaptive-$fam-spatial.safetensors --name $fam-spatial-edpa-adaptive --params $P --models $M --metrics-dir $R/metrics/eval --episodes-dir $R/eval

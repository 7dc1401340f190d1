set -e
cd /work/main
export PYTHONPATH=/work/main
/usr/bin/time -f "%e s collect" .venv/bin/python stages/collect.py spatial --params /work/expS/params_50.yaml --out-root /work/spatial50/data/demos --metrics-dir /work/spatial50/metrics
# session 6: openvla with the wrist camera, then agent view only, both on 50 demos per task (spatial tasks 0-2)
set -e
cd /work/main
D=/work/spatial50/data/demos
export PYTHONPATH=/work/main
S=stages; fam=openvla
chain() {  # $1 params, $2 tag
P=$1; M=/work/expS/models_$2; R=/work/expS/reports_$2; PA=/work/expS/patches_$2
/usr/bin/time -f "%e s base $2" .venv/bin/python $S/train.py base $fam --params $P --demos $D --models $M --metrics-dir $R/metrics/train --plots-dir $R/plots/train
/usr/bin/time -f "%e s finetune $2" .venv/bin/python $S/train.py finetune $fam spatial --params $P --demos $D --models $M --metrics-dir $R/metrics/train --plots-dir $R/plots/train
/usr/bin/time -f "%e s eval $2" .venv/bin/python $S/evaluate.py $fam spatial --condition clean --params $P --models $M --metrics-dir $R/metrics/eval --episodes-dir $R/eval
}
chain /work/expS/params_ovw.yaml ovw50
chain /work/expS/params_oftd.yaml ov50
# session 6: attacks and defense on the wrist-camera openvla (50 demos per task)
set -e
cd /work/main
D=/work/spatial50/data/demos; T=${T:-ovw50}
P=/work/expS/params_ovw.yaml; PD=/work/expS/params_ovw_def.yaml
M=/work/expS/models_$T; R=/work/expS/reports_$T; PA=/work/expS/patches_$T
export PYTHONPATH=/work/main
S=stages; fam=openvla; ENC=$M/defended/$fam-spatial/encoder.safetensors
EV="--params $P --models $M --metrics-dir $R/metrics/eval --episodes-dir $R/eval"
/usr/bin/time -f "%e s attack edpa" .venv/bin/python $S/attack.py $fam spatial --name edpa-$fam-spatial --params $P --demos $D --models $M --patches $PA --plots-dir $R/plots/attack --metrics-dir $R/metrics/attack
.venv/bin/python $S/baseline.py random spatial --family $fam --name random-$fam-spatial --params $P --demos $D --models $M --patches $PA --metrics-dir $R/metrics/attack
for m in edpa random; do
/usr/bin/time -f "%e s eval $m" .venv/bin/python $S/evaluate.py $fam spatial --condition $m --patch $PA/$m-$fam-spatial.safetensors --name $fam-spatial-$m $EV
done
for m in uada upa; do
/usr/bin/time -f "%e s attack $m" .venv/bin/python $S/baseline.py $m spatial --name $m-$fam-spatial --params $P --demos $D --models $M --patches $PA --plots-dir $R/plots/attack --metrics-dir $R/metrics/attack
/usr/bin/time -f "%e s eval $m" .venv/bin/python $S/evaluate.py $fam spatial --condition $m --patch $PA/$m-$fam-spatial.safetensors --name $fam-spatial-$m $EV
done
/usr/bin/time -f "%e s defend" .venv/bin/python $S/defend.py $fam spatial --params $PD --demos $D --models $M --plots-dir $R/plots/defense --metrics-dir $R/metrics/defense
/usr/bin/time -f "%e s adaptive attack" .venv/bin/python $S/attack.py $fam spatial --defended --name adaptive-$fam-spatial --params $P --demos $D --models $M --patches $PA --plots-dir $R/plots/attack --metrics-dir $R/metrics/attack
/usr/bin/time -f "%e s eval clean defended" .venv/bin/python $S/evaluate.py $fam spatial --condition clean --encoder $ENC --name $fam-spatial-clean-defended $EV
for m in edpa random uada upa; do
/usr/bin/time -f "%e s eval $m defended" .venv/bin/python $S/evaluate.py $fam spatial --condition $m --encoder $ENC --patch $PA/$m-$fam-spatial.safetensors --name $fam-spatial-$m-defended $EV
done
/usr/bin/time -f "%e s eval adaptive" .venv/bin/python $S/evaluate.py $fam spatial --condition edpa --adaptive --encoder $ENC --patch $PA/adaptive-$fam-spatial.safetensors --name $fam-spatial-edpa-adaptive $EV
# session 6: rest of the chain on ovw50, reordered so that the defense cells come before UADA / UPA
set -e
while pgrep -f "evaluate.py openvla spatial --condition edpa" >/dev/null; do sleep 10; done
cd /work/main
D=/work/spatial50/data/demos; T=ovw50
P=/work/expS/params_ovw.yaml; PD=/work/expS/params_ovw_def.yaml
M=/work/expS/models_$T; R=/work/expS/reports_$T; PA=/work/expS/patches_$T
export PYTHONPATH=/work/main
S=stages; fam=openvla; ENC=$M/defended/$fam-spatial/encoder.safetensors
EV="--params $P --models $M --metrics-dir $R/metrics/eval --episodes-dir $R/eval"
/usr/bin/time -f "%e s eval random" .venv/bin/python $S/evaluate.py $fam spatial --condition random --patch $PA/random-$fam-spatial.safetensors --name $fam-spatial-random $EV
/usr/bin/time -f "%e s defend" .venv/bin/python $S/defend.py $fam spatial --params $PD --demos $D --models $M --plots-dir $R/plots/defense --metrics-dir $R/metrics/defense
/usr/bin/time -f "%e s eval edpa defended" .venv/bin/python $S/evaluate.py $fam spatial --condition edpa --encoder $ENC --patch $PA/edpa-$fam-spatial.safetensors --name $fam-spatial-edpa-defended $EV
/usr/bin/time -f "%e s eval clean defended" .venv/bin/python $S/evaluate.py $fam spatial --condition clean --encoder $ENC --name $fam-spatial-clean-defended $EV
/usr/bin/time -f "%e s adaptive attack" .venv/bin/python $S/attack.py $fam spatial --defended --name adaptive-$fam-spatial --params $P --demos $D --models $M --patches $PA --plots-dir $R/plots/attack --metrics-dir $R/metrics/attack
/usr/bin/time -f "%e s eval adaptive" .venv/bin/python $S/evaluate.py $fam spatial --condition edpa --adaptive --encoder $ENC --patch $PA/adaptive-$fam-spatial.safetensors --name $fam-spatial-edpa-adaptive $EV
for m in uada upa; do
/usr/bin/time -f "%e s attack $m" .venv/bin/python $S/baseline.py $m spatial --name $m-$fam-spatial --params $P --demos $D --models $M --patches $PA --plots-dir $R/plots/attack --metrics-dir $R/metrics/attack
/usr/bin/time -f "%e s eval $m" .venv/bin/python $S/evaluate.py $fam spatial --condition $m --patch $PA/$m-$fam-spatial.safetensors --name $fam-spatial-$m $EV
done
set -e
cd /work/main
D=/work/spatial50/data/demos; T=ovw50; P=/work/expS/params_ovw.yaml
M=/work/expS/models_$T; R=/work/expS/reports_$T; PA=/work/expS/patches_$T
export PYTHONPATH=/work/main
S=stages; fam=openvla
EV="--params $P --models $M --metrics-dir $R/metrics/eval --episodes-dir $R/eval"
for m in uada upa; do
/usr/bin/time -f "%e s attack $m" .venv/bin/python $S/baseline.py $m spatial --name $m-$fam-spatial --params $P --demos $D --models $M --patches $PA --plots-dir $R/plots/attack --metrics-dir $R/metrics/attack
done
for m in uada upa; do
/usr/bin/time -f "%e s eval $m" .venv/bin/python $S/evaluate.py $fam spatial --condition $m --patch $PA/$m-$fam-spatial.safetensors --name $fam-spatial-$m $EV
done

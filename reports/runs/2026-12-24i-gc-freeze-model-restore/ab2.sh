#!/usr/bin/env bash
# A/B of served evaluation stages: old server + repo's edpa vs new server (gc.freeze) + recycling edpa.
cd /tmp/smokeB/repo
export PATH=/work/main/.venv/bin:$PATH OMP_WAIT_POLICY=PASSIVE MUJOCO_GL=egl PYOPENGL_PLATFORM=egl
W="--warm-scene libero_spatial:0 --warm-scene libero_object:0"
python stages/_stage_server.py /tmp/ab1/old.sock $W > /tmp/ab1/server_old.log 2>&1 &
S1=$!
python /tmp/ab1/new_server.py /tmp/ab1/new.sock $W > /tmp/ab1/server_new.log 2>&1 &
S2=$!
until grep -q ready /tmp/ab1/server_old.log && grep -q ready /tmp/ab1/server_new.log; do sleep 1; done
for stage in evaluate_edpa@openvla-spatial evaluate_defended@openvla_oft-object; do
CMD=$(python -c "import yaml; print(yaml.safe_load(open('dvc.lock'))['stages']['$stage']['cmd'])")
OUT=$(python -c "import yaml; print(yaml.safe_load(open('dvc.lock'))['stages']['$stage']['outs'][-1]['path'])")
for round in 1 2 3; do
  for variant in old new; do
    if [ $variant = old ]; then PP=/tmp/smokeB/repo; else PP=/tmp/ab1/new; fi
    s=$(date +%s.%N)
    EDPA_STAGE_SERVER=/tmp/ab1/$variant.sock PYTHONPATH=$PP $CMD > /tmp/ab1/$variant.$round.log 2>&1
    e=$(date +%s.%N)
    echo "$stage $variant round $round $(python -c "print(f'{$e-$s:.2f}')") s  $(md5sum $OUT | cut -c1-8) local=$(grep -c 'in this process' /tmp/ab1/$variant.$round.log)"
  done
done
done
kill $S1 $S2

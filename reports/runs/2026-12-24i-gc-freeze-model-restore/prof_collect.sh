#!/usr/bin/env bash
cd /tmp/smokeB/repo
export PATH=/work/main/.venv/bin:$PATH OMP_WAIT_POLICY=PASSIVE MUJOCO_GL=egl PYOPENGL_PLATFORM=egl
python /tmp/ab1/newtree/stages/_stage_server.py /tmp/ab1/s.sock --warm-scene libero_spatial:0 --warm-scene libero_object:0 > /tmp/ab1/server.log 2>&1 &
SERVER=$!
sleep 1; until grep -q ready /tmp/ab1/server.log; do sleep 1; done
CMD=$(python -c "import yaml; print(yaml.safe_load(open('dvc.lock'))['stages']['collect@spatial']['cmd'])")
/tmp/pyspy/bin/py-spy record -r 100 -f raw -o /tmp/ab1/stage.raw --subprocesses --pid $SERVER > /tmp/ab1/pyspy.log 2>&1 &
SPY=$!
sleep 2
time (EDPA_STAGE_SERVER=/tmp/ab1/s.sock PYTHONPATH=/tmp/ab1/newtree $CMD > /tmp/ab1/prof.log 2>&1)
sleep 1
kill -INT $SPY; sleep 2
kill $SERVER

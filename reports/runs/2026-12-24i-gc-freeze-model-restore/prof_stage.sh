#!/usr/bin/env bash
# py-spy (100 Hz, the server's forked children included) of one served stage of a finished smoke repo.
#   prof_stage.sh STAGE TREE     e.g. evaluate_edpa@openvla-spatial /tmp/ab1/new   or   collect@spatial /tmp/ab1/newtree
# TREE holds the edpa (and, if it has stages/, the stage server) to profile; the repo's own server otherwise.
STAGE=$1; TREE=$2
SERVER_SCRIPT=stages/_stage_server.py; [ -f "$TREE/stages/_stage_server.py" ] && SERVER_SCRIPT=$TREE/stages/_stage_server.py
cd /tmp/smokeB/repo
export PATH=/work/main/.venv/bin:$PATH OMP_WAIT_POLICY=PASSIVE MUJOCO_GL=egl PYOPENGL_PLATFORM=egl
python $SERVER_SCRIPT /tmp/ab1/s.sock --warm-scene libero_spatial:0 --warm-scene libero_object:0 > /tmp/ab1/server.log 2>&1 &
SERVER=$!
sleep 1; until grep -q ready /tmp/ab1/server.log; do sleep 1; done
CMD=$(python -c "import yaml; print(yaml.safe_load(open('dvc.lock'))['stages']['$STAGE']['cmd'])")
/tmp/pyspy/bin/py-spy record -r 100 -f raw -o /tmp/ab1/stage.raw --subprocesses --pid $SERVER > /tmp/ab1/pyspy.log 2>&1 &
SPY=$!
sleep 2
time (EDPA_STAGE_SERVER=/tmp/ab1/s.sock PYTHONPATH=$TREE $CMD > /tmp/ab1/prof.log 2>&1)
sleep 1
kill -INT $SPY; sleep 2
kill $SERVER

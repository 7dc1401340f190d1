cd /tmp/runs/s36/ab
export PATH=/work/main/.venv/bin:$PATH OMP_WAIT_POLICY=PASSIVE
until grep -q "CHAIN4 DONE" /tmp/runs/s36/chain4.log; do sleep 5; done
start=$(date +%s)
/work/main/.venv/bin/python -m pytest -q -m pipeline -x -rA -p no:cacheprovider --basetemp=/tmp/runs/s36/smoke_base_ab tests/test_pipeline_smoke.py > /tmp/runs/s36/smoke_ab.log 2>&1
echo "rc $? wall $(( $(date +%s) - start )) s" > /tmp/runs/s36/smoke_ab.done

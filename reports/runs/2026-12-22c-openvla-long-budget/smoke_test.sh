cd /work/main
export PATH=/work/main/.venv/bin:$PATH OMP_WAIT_POLICY=PASSIVE
until grep -q "CHAIN3 DONE" /tmp/runs/s36/chain3.log; do sleep 5; done
start=$(date +%s)
python -m pytest -q -m pipeline -x -rA --basetemp=/tmp/runs/s36/smoke_base tests/test_pipeline_smoke.py > /tmp/runs/s36/smoke_test.log 2>&1
echo "rc $? wall $(( $(date +%s) - start )) s" > /tmp/runs/s36/smoke_test.done

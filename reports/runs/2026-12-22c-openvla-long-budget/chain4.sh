cd /work/main
export PATH=/work/main/.venv/bin:$PATH OMP_WAIT_POLICY=PASSIVE MUJOCO_GL=egl
t() { date +%s; }
until [ -f /tmp/runs/s36/smoke_test.done ]; do sleep 5; done
for m in uada upa; do
s=$(t); dvc repro evaluate_baseline@$m-long 2>&1 | tail -c 600 | tr '\r' '\n' | tail -4; echo "evaluate_baseline@$m-long rc=$? $(( $(t)-s ))s $(date -u +%T)"
done
echo CHAIN4 DONE

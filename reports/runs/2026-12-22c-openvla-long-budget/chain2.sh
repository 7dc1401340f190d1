cd /work/main
export PATH=/work/main/.venv/bin:$PATH OMP_WAIT_POLICY=PASSIVE MUJOCO_GL=egl
t() { date +%s; }
until grep -q "CHAIN DONE" /tmp/runs/s36/chain.log; do sleep 10; done
s=$(t); dvc repro evaluate@openvla-long 2>&1 | tail -c 600 | tr '\r' '\n' | tail -4; echo "evaluate@openvla-long rc=$? $(( $(t)-s ))s $(date -u +%T)"
echo CHAIN2 DONE

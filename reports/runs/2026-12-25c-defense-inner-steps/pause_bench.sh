# Pause chain7 (pgid 15290) during its first evaluate_defended stage and run the rollout benchmark alone.
LOG=/work/main/reports/runs/2026-12-25c-defense-inner-steps/chain7_zen5.log
while ! grep -q "=== evaluate_defended@openvla-spatial" $LOG; do sleep 5; done
sleep 30
echo "STOP chain7 $(date +%T)"; kill -STOP -- -15290
cd /work/main && export PATH=/work/main/.venv/bin:$PATH OMP_WAIT_POLICY=PASSIVE MUJOCO_GL=egl PYOPENGL_PLATFORM=egl
sleep 5; uptime
time python benchmarks/rollout_throughput.py --suite spatial --episodes 16 --rounds 2 --out /tmp/s57/rollout16_zen5.json
echo rc=$?
echo "CONT chain7 $(date +%T)"; kill -CONT -- -15290

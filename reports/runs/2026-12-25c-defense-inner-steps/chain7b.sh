# Session 57, after chain7: the same defense with K = 2 (a dose-response point between K = 1 and K = 4).
set -u
cd /tmp/s56/xm
export PATH=/work/main/.venv/bin:$PATH PYTHONPATH=/tmp/s56/xm OMP_WAIT_POLICY=PASSIVE MUJOCO_GL=egl PYOPENGL_PLATFORM=egl
RES=/work/main/reports/runs/2026-12-25c-defense-inner-steps/results
sed -i 's/^    openvla: {lr: 1.0e-4, iterations: 3000, inner_steps: 4}$/    openvla: {lr: 1.0e-4, iterations: 3000, inner_steps: 2}/' params.yaml
grep -n "openvla: {lr" params.yaml
for s in defend@openvla-spatial evaluate_defended@openvla-spatial; do
  echo "=== $s $(date +%T)"; /usr/bin/time -f "%e s" dvc repro -s $s 2>&1 | grep -v "^\s*$" | tail -3
done
mkdir -p $RES/k2
cp reports/metrics/defense/openvla-spatial.json reports/metrics/attack/adaptive-openvla-spatial.json $RES/k2/
cp reports/plots/defense/openvla-spatial.csv $RES/k2/defense-curve.csv
for c in clean-defended random-defended edpa-defended edpa-adaptive; do
  cp reports/metrics/eval/openvla-spatial-$c.json reports/eval/openvla-spatial-$c.episodes.json $RES/k2/
done
echo "=== done $(date +%T)"

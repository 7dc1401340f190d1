# Session 58, after chain8 (long): the K = 4 defense on a third suite, object, whose victim fails few clean episodes
# (the most room for a defense), on the same own chain (clone /tmp/s56/xm: session 56's demos and openvla base).
# The object victim is fine-tuned here first; then its undefended cells, then defend@openvla-object with K = 4 only
# (no time for K = 1 in this session) and evaluate_defended@openvla-object.
set -u
while pgrep -f chain8.sh > /dev/null; do sleep 20; done
cd /tmp/s56/xm
export PATH=/work/main/.venv/bin:$PATH PYTHONPATH=/tmp/s56/xm OMP_WAIT_POLICY=PASSIVE MUJOCO_GL=egl PYOPENGL_PLATFORM=egl
RES=/work/main/reports/runs/2026-12-25d-defense-inner-steps-long/results-object
run() { for s in "$@"; do echo "=== $s $(date +%T)"; /usr/bin/time -f "%e s" dvc repro -s $s 2>&1 | grep -v "^\s*$" | tail -4; done; }
run finetune_openvla@object attack@openvla-object random_patch@openvla-object evaluate@openvla-object evaluate_edpa@openvla-object
mkdir -p $RES/undefended
for c in clean random edpa transfer_model; do
  cp reports/metrics/eval/openvla-object-$c.json reports/eval/openvla-object-$c.episodes.json $RES/undefended/
done
cp reports/metrics/train/finetune-openvla-object.json $RES/undefended/ 2>/dev/null
sed -i -E "s/^    openvla: \{lr: 1.0e-4, iterations: 3000(, inner_steps: [0-9]+)?\}$/    openvla: {lr: 1.0e-4, iterations: 3000, inner_steps: 4}/" params.yaml
grep -n "    openvla: {lr" params.yaml
run defend@openvla-object evaluate_defended@openvla-object
mkdir -p $RES/k4
cp reports/metrics/defense/openvla-object.json reports/metrics/attack/adaptive-openvla-object.json $RES/k4/
cp reports/plots/defense/openvla-object.csv $RES/k4/defense-curve.csv
for c in clean-defended random-defended edpa-defended edpa-adaptive; do
  cp reports/metrics/eval/openvla-object-$c.json reports/eval/openvla-object-$c.episodes.json $RES/k4/
done
echo "=== done $(date +%T)"

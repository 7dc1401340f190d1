# Session 58: chain9.sh reordered while its first stage (finetune_openvla@object) ran, so that the K = 4 defense, the
# cell this session has the least time for, runs right after the attack (chain9's bash was stopped; its dvc repro of
# the fine-tune went on). Same stages and params as chain9.sh; evaluate@openvla-object (clean, random) comes last.
set -u
while pgrep -f "dvc repro -s finetune_openvla@object" > /dev/null; do sleep 10; done
cd /tmp/s56/xm
export PATH=/work/main/.venv/bin:$PATH PYTHONPATH=/tmp/s56/xm OMP_WAIT_POLICY=PASSIVE MUJOCO_GL=egl PYOPENGL_PLATFORM=egl
RES=/work/main/reports/runs/2026-12-25d-defense-inner-steps-long/results-object
run() { for s in "$@"; do echo "=== $s $(date +%T)"; /usr/bin/time -f "%e s" dvc repro -s $s 2>&1 | grep -v "^\s*$" | tail -4; done; }
keep() {  # $1: folder; then the cells to copy
  d=$RES/$1; shift; mkdir -p $d
  for c in "$@"; do cp reports/metrics/eval/openvla-object-$c.json reports/eval/openvla-object-$c.episodes.json $d/; done
}
sed -i -E "s/^    openvla: \{lr: 1.0e-4, iterations: 3000(, inner_steps: [0-9]+)?\}$/    openvla: {lr: 1.0e-4, iterations: 3000, inner_steps: 4}/" params.yaml
grep -n "    openvla: {lr" params.yaml
mkdir -p $RES/undefended $RES/k4
cp reports/metrics/train/finetune-openvla-object.json $RES/undefended/
run attack@openvla-object defend@openvla-object
cp reports/metrics/defense/openvla-object.json reports/metrics/attack/adaptive-openvla-object.json $RES/k4/
cp reports/plots/defense/openvla-object.csv $RES/k4/defense-curve.csv
cp reports/metrics/attack/edpa-openvla-object.json $RES/undefended/
run evaluate_edpa@openvla-object
keep undefended edpa transfer_model
run random_patch@openvla-object evaluate_defended@openvla-object
keep k4 clean-defended random-defended edpa-defended edpa-adaptive
run evaluate@openvla-object
keep undefended clean random
cp dvc.lock /work/main/reports/runs/2026-12-25d-defense-inner-steps-long/dvc.lock.chain9_k4.yaml
echo "=== done $(date +%T)"

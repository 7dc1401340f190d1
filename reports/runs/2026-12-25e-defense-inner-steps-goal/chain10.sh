# Session 59: K = 4 vs K = 1 inner EDPA steps of Algorithm 1 on goal, the one suite sessions 57-58 did not try, then
# K = 1 on object (session 58 ran only K = 4 there), on session 56's own chain (clone /tmp/s56/xm: this machine's
# demos and openvla base, default params otherwise; not the lock's victims, which cannot be rebuilt on the EPYCs).
set -u
cd /tmp/s56/xm
export PATH=/work/main/.venv/bin:$PATH PYTHONPATH=/tmp/s56/xm OMP_WAIT_POLICY=PASSIVE MUJOCO_GL=egl PYOPENGL_PLATFORM=egl
REC=/work/main/reports/runs/2026-12-25e-defense-inner-steps-goal
run() { for s in "$@"; do echo "=== $s $(date +%T)"; /usr/bin/time -f "%e s" dvc repro -s $s 2>&1 | grep -v "^\s*$" | tail -4; done; }
keep() {  # $1: suite; $2: folder; then the cells to copy
  suite=$1; d=$REC/results-$suite/$2; shift 2; mkdir -p $d
  for c in "$@"; do cp reports/metrics/eval/openvla-$suite-$c.json reports/eval/openvla-$suite-$c.episodes.json $d/; done
}
inner_steps() {
  sed -i -E "s/^    openvla: \{lr: 1.0e-4, iterations: 3000(, inner_steps: [0-9]+)?\}$/    openvla: {lr: 1.0e-4, iterations: 3000, inner_steps: $1}/" params.yaml
  grep -n "    openvla: {lr" params.yaml
}
defense() {  # $1: suite; $2: folder
  run defend@openvla-$1
  d=$REC/results-$1/$2; mkdir -p $d
  cp reports/metrics/defense/openvla-$1.json reports/metrics/attack/adaptive-openvla-$1.json $d/
  cp reports/plots/defense/openvla-$1.csv $d/defense-curve.csv
  run evaluate_defended@openvla-$1
  keep $1 $2 clean-defended random-defended edpa-defended edpa-adaptive
}
# goal: the own-chain victim and its undefended cells
run finetune_openvla@goal attack@openvla-goal
mkdir -p $REC/results-goal/undefended
cp reports/metrics/train/finetune-openvla-goal.json reports/metrics/attack/edpa-openvla-goal.json $REC/results-goal/undefended/
run evaluate_edpa@openvla-goal random_patch@openvla-goal evaluate@openvla-goal
keep goal undefended edpa transfer_model clean random
inner_steps 4
defense goal k4
cp dvc.lock $REC/dvc.lock.chain10_goal_k4.yaml
inner_steps 1
defense goal k1
cp dvc.lock $REC/dvc.lock.chain10_goal_k1.yaml
# object at K = 1 (its undefended cells and K = 4 defense: session 58, results-object/ of 2026-12-25d)
defense object k1
cp dvc.lock $REC/dvc.lock.chain10_object_k1.yaml
echo "=== done $(date +%T)"

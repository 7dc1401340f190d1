# Session 57: does a stronger inner attack (K EDPA steps per encoder step, Algorithm 1's K) make the defense
# protect more? On session 56's own-chain openvla spatial victim (Zen 5 EPYC, default params, clone /tmp/s56/xm,
# outside main's dvc.lock): its clean / random / EDPA cells, then defend@openvla-spatial with K = 1 (the default
# per_family.openvla budget: 3,000 iterations, lr 1e-4) and with K = 4 (same budget otherwise), each followed by
# evaluate_defended@openvla-spatial (clean, random, EDPA and adaptive EDPA on the defended victim).
set -u
cd /tmp/s56/xm
export PATH=/work/main/.venv/bin:$PATH PYTHONPATH=/tmp/s56/xm OMP_WAIT_POLICY=PASSIVE MUJOCO_GL=egl PYOPENGL_PLATFORM=egl
RES=/work/main/reports/runs/2026-12-25c-defense-inner-steps/results
run() { for s in "$@"; do echo "=== $s $(date +%T)"; /usr/bin/time -f "%e s" dvc repro -s $s 2>&1 | grep -v "^\s*$" | tail -4; done; }
keep() {  # copy the defended cells' metrics and episodes of one setting
  mkdir -p $RES/$1
  cp reports/metrics/defense/openvla-spatial.json reports/metrics/attack/adaptive-openvla-spatial.json $RES/$1/
  cp reports/plots/defense/openvla-spatial.csv $RES/$1/defense-curve.csv
  for c in clean-defended random-defended edpa-defended edpa-adaptive; do
    cp reports/metrics/eval/openvla-spatial-$c.json $RES/$1/; cp reports/eval/openvla-spatial-$c.episodes.json $RES/$1/
  done
}
run random_patch@openvla-spatial evaluate@openvla-spatial evaluate_edpa@openvla-spatial
mkdir -p $RES/undefended
for c in clean random edpa transfer_model; do
  cp reports/metrics/eval/openvla-spatial-$c.json reports/eval/openvla-spatial-$c.episodes.json $RES/undefended/
done
run defend@openvla-spatial evaluate_defended@openvla-spatial
keep k1
sed -i 's/^    openvla: {lr: 1.0e-4, iterations: 3000}$/    openvla: {lr: 1.0e-4, iterations: 3000, inner_steps: 4}/' params.yaml
grep -n "openvla: {lr" params.yaml
run defend@openvla-spatial evaluate_defended@openvla-spatial
keep k4
echo "=== done $(date +%T)"

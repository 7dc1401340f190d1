# Session 58: session 57's K = 4 lever (Algorithm 1 with 4 inner EDPA steps per encoder step) on a second suite,
# libero_10 (long), on session 56's own-chain openvla long victim (Zen 5 EPYC, default params, clone /tmp/s56/xm,
# outside main's dvc.lock). Undefended EDPA and cross-model cells first (clean and random: session 56's chain6b),
# then defend@openvla-long with K = 4 and with K = 1 (the default openvla budget otherwise: 3,000 iterations,
# lr 1e-4), each followed by evaluate_defended@openvla-long (clean, random, EDPA, adaptive EDPA, defended victim).
set -u
cd /tmp/s56/xm
export PATH=/work/main/.venv/bin:$PATH PYTHONPATH=/tmp/s56/xm OMP_WAIT_POLICY=PASSIVE MUJOCO_GL=egl PYOPENGL_PLATFORM=egl
RES=/work/main/reports/runs/2026-12-25d-defense-inner-steps-long/results
run() { for s in "$@"; do echo "=== $s $(date +%T)"; /usr/bin/time -f "%e s" dvc repro -s $s 2>&1 | grep -v "^\s*$" | tail -4; done; }
keep() {  # copy the defended cells' metrics and episodes of one setting
  mkdir -p $RES/$1
  cp reports/metrics/defense/openvla-long.json reports/metrics/attack/adaptive-openvla-long.json $RES/$1/
  cp reports/plots/defense/openvla-long.csv $RES/$1/defense-curve.csv
  for c in clean-defended random-defended edpa-defended edpa-adaptive; do
    cp reports/metrics/eval/openvla-long-$c.json reports/eval/openvla-long-$c.episodes.json $RES/$1/
  done
}
setk() {
  sed -i -E "s/^    openvla: \{lr: 1.0e-4, iterations: 3000(, inner_steps: [0-9]+)?\}$/    openvla: {lr: 1.0e-4, iterations: 3000$1}/" params.yaml
  grep -n "    openvla: {lr" params.yaml
}
run attack@openvla-long evaluate_edpa@openvla-long
mkdir -p $RES/undefended
for c in clean random edpa transfer_model; do
  cp reports/metrics/eval/openvla-long-$c.json reports/eval/openvla-long-$c.episodes.json $RES/undefended/
done
cp reports/metrics/attack/edpa-openvla-long.json reports/metrics/attack/edpa-base-openvla-long.json $RES/undefended/
setk ", inner_steps: 4"
run defend@openvla-long evaluate_defended@openvla-long
keep k4
setk ""
run defend@openvla-long evaluate_defended@openvla-long
keep k1
echo "=== done $(date +%T)"

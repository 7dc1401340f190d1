#!/bin/bash
# Session 40: after collect@spatial (started by chain.sh, whose shell was stopped): the other collections, the
# openvla spatial + object victims through DVC (expect the locked hashes), object's cross-dataset cell, then a
# defense-budget point on object (10,000 iterations) outside DVC, into this run dir.
cd /work/main
export PATH=/work/main/.venv/bin:$PATH OMP_WAIT_POLICY=PASSIVE MUJOCO_GL=egl PYOPENGL_PLATFORM=egl
R=/tmp/runs/s40
step() {
  local name=$1; shift
  t0=$(date +%s); echo "=== $(date +%T) START $name"
  dvc repro "$@"
  rc=$?; echo "=== $(date +%T) END rc=$rc $(( $(date +%s) - t0 ))s $name"
  git diff --stat dvc.lock | tail -1
}
while kill -0 2579 2>/dev/null; do sleep 10; done
echo "=== $(date +%T) collect@spatial exited"; git diff --stat dvc.lock | tail -1
for suite in object goal long; do step collect-$suite collect@$suite; done
step spatial-victim-attack attack@openvla-spatial
step object-victim-transfer evaluate_transfer_data@openvla-object attack@openvla-object random_patch@openvla-object
# Defense budget on object: defense.per_family.openvla.iterations 3000 -> 10000 (everything else the default).
D=$R/budget-object-10k; mkdir -p $D
sed 's/openvla: {lr: 1.0e-4, iterations: 3000}/openvla: {lr: 1.0e-4, iterations: 10000}/' params.yaml > $D/params.yaml
grep -q "iterations: 10000}" $D/params.yaml || { echo "params edit failed"; exit 1; }
mkdir -p $D/models/victims && cp -r models/victims/openvla-object $D/models/victims/
t0=$(date +%s); echo "=== $(date +%T) START defend-10k"
python stages/defend.py openvla object --adaptive-name adaptive-openvla-object --params $D/params.yaml --demos data/demos --models $D/models --plots-dir $D/plots/defense --metrics-dir $D/metrics/defense --patches $D/patches --attack-plots-dir $D/plots/attack --attack-metrics-dir $D/metrics/attack > $D/defend.log 2>&1
echo "=== $(date +%T) END rc=$? $(( $(date +%s) - t0 ))s defend-10k"
ENC=$D/models/defended/openvla-object/encoder.safetensors
t0=$(date +%s); echo "=== $(date +%T) START eval-10k"
python stages/evaluate.py openvla object --cell openvla-object-clean-defended:clean:encoder=$ENC --cell openvla-object-random-defended:random:patch=patches/random-openvla-object.safetensors:encoder=$ENC --cell openvla-object-edpa-defended:edpa:patch=patches/edpa-openvla-object.safetensors:encoder=$ENC --cell openvla-object-edpa-adaptive:edpa:patch=$D/patches/adaptive-openvla-object.safetensors:encoder=$ENC:adaptive --params params.yaml --models models --metrics-dir $D/metrics/eval --episodes-dir $D/eval > $D/eval.log 2>&1
echo "=== $(date +%T) END rc=$? $(( $(date +%s) - t0 ))s eval-10k"
step spatial-baselines baseline@uada-spatial baseline@upa-spatial evaluate_baseline@uada-spatial evaluate_baseline@upa-spatial
echo CHAIN2 DONE

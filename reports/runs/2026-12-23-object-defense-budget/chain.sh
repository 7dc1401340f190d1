#!/bin/bash
# Session 40: fresh machine. Re-collect the four suites (expect the locked hashes), then refresh openvla's
# stale cells on the current victims: UADA / UPA (undefended and defended) and cross-dataset transfer.
cd /work/main
export PATH=/work/main/.venv/bin:$PATH OMP_WAIT_POLICY=PASSIVE MUJOCO_GL=egl PYOPENGL_PLATFORM=egl
step() {
  local name=$1; shift
  t0=$(date +%s); echo "=== $(date +%T) START $name"
  dvc repro "$@"
  rc=$?; echo "=== $(date +%T) END rc=$rc $(( $(date +%s) - t0 ))s $name"
  git diff --stat dvc.lock | tail -1
}
for suite in spatial object goal long; do step collect-$suite collect@$suite; done
step base train_base@openvla
step spatial-baselines baseline@uada-spatial baseline@upa-spatial evaluate_baseline@uada-spatial evaluate_baseline@upa-spatial evaluate_defended_baseline@uada-spatial evaluate_defended_baseline@upa-spatial
step transfer-object attack@openvla-spatial evaluate_transfer_data@openvla-object
step object-baselines evaluate_baseline@uada-object evaluate_baseline@upa-object evaluate_defended_baseline@uada-object evaluate_defended_baseline@upa-object
step transfer-goal evaluate_transfer_data@openvla-goal
step goal-baselines evaluate_baseline@uada-goal evaluate_baseline@upa-goal evaluate_defended_baseline@uada-goal evaluate_defended_baseline@upa-goal
echo CHAIN DONE

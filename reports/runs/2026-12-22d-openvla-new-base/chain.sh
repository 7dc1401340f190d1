#!/usr/bin/env bash
# Session 38: re-collect on a fresh machine, retrain openvla's base, then object and goal victims and their cells.
set -u
cd /work/main
export PATH=/work/main/.venv/bin:$PATH OMP_WAIT_POLICY=PASSIVE MUJOCO_GL=egl PYOPENGL_PLATFORM=egl
run() { echo "=== $(date -u +%T) START $*"; s=$(date +%s); dvc repro "$@"; rc=$?; echo "=== $(date -u +%T) END rc=$rc $(( $(date +%s) - s ))s $*"; }
for s in spatial object goal long; do run collect@$s; done
run train_base@openvla
for s in object goal; do run evaluate@openvla-$s evaluate_edpa@openvla-$s; done
echo "CHAIN DONE"

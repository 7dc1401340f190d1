#!/bin/bash
# Session 39: openvla defense (Algorithm 1) on the current victims, through DVC, one suite after another.
cd /work/main
export PATH=/work/main/.venv/bin:$PATH OMP_WAIT_POLICY=PASSIVE MUJOCO_GL=egl PYOPENGL_PLATFORM=egl
for suite in object goal spatial; do
  t0=$(date +%s); echo "=== $(date +%T) START $suite"
  dvc repro evaluate_defended@openvla-$suite
  rc=$?; echo "=== $(date +%T) END rc=$rc $(( $(date +%s) - t0 ))s $suite"
done
echo CHAIN DONE

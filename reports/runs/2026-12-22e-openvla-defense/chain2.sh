#!/bin/bash
# Session 39, after chain.sh: spatial's undefended cells (no-op when the retrained victim reproduces the lock's hash),
# then openvla long end to end (victim, patches, defense, every cell).
cd /work/main
export PATH=/work/main/.venv/bin:$PATH OMP_WAIT_POLICY=PASSIVE MUJOCO_GL=egl PYOPENGL_PLATFORM=egl
while ! grep -q "CHAIN DONE" /tmp/runs/s39/chain.log; do sleep 20; done
t0=$(date +%s); echo "=== $(date +%T) START spatial-undefended"
dvc repro evaluate@openvla-spatial evaluate_edpa@openvla-spatial
echo "=== $(date +%T) END rc=$? $(( $(date +%s) - t0 ))s spatial-undefended"
t0=$(date +%s); echo "=== $(date +%T) START long"
dvc repro evaluate@openvla-long evaluate_edpa@openvla-long evaluate_defended@openvla-long
echo "=== $(date +%T) END rc=$? $(( $(date +%s) - t0 ))s long"
echo CHAIN2 DONE

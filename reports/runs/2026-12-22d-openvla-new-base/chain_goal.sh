#!/usr/bin/env bash
set -u
cd /work/main
export PATH=/work/main/.venv/bin:$PATH OMP_WAIT_POLICY=PASSIVE MUJOCO_GL=egl PYOPENGL_PLATFORM=egl
until grep -q "SEEDS DONE" /tmp/runs/s38/seeds.log; do sleep 10; done
echo "=== $(date -u +%T) START goal"; s=$(date +%s)
dvc repro evaluate@openvla-goal evaluate_edpa@openvla-goal; echo "=== $(date -u +%T) END rc=$? $(( $(date +%s) - s ))s goal"

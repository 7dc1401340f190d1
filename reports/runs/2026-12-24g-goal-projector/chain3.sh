#!/usr/bin/env bash
# Session 48, last minutes: openvla's goal victim through DVC (its hash against dvc.lock's).
set -uo pipefail
cd /work/main
export PATH=/work/main/.venv/bin:$PATH OMP_WAIT_POLICY=PASSIVE MUJOCO_GL=egl PYOPENGL_PLATFORM=egl
s=$(date +%s); echo "== finetune_openvla@goal $(date -u +%H:%M:%S)"
dvc repro -s finetune_openvla@goal 2>&1 | tr '\r' '\n' | grep -v "it/s\]\|s/it\]\|WARNING\|^$" | tail -4
echo "== finetune_openvla@goal rc=${PIPESTATUS[0]} $(( $(date +%s) - s )) s"

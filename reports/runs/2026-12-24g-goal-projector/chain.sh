#!/usr/bin/env bash
# Session 48, fresh machine (no DVC cache): rebuild what goal's encoder+projector evaluation needs through DVC,
# then compare every rebuilt output with dvc.lock's hash (is a re-collection on a new machine byte-identical?).
set -uo pipefail
cd /work/main
export PATH=/work/main/.venv/bin:$PATH OMP_WAIT_POLICY=PASSIVE MUJOCO_GL=egl PYOPENGL_PLATFORM=egl
git show HEAD:dvc.lock > /tmp/dvc.lock.before
for stage in collect@spatial collect@object collect@goal collect@long train_base@openvla finetune_openvla@goal \
             attack@openvla-goal; do
  s=$(date +%s); echo "== $stage $(date -u +%H:%M:%S)"
  dvc repro -s "$stage" 2>&1 | tr '\r' '\n' | grep -v "it/s\]\|s/it\]\|WARNING" | tail -5
  echo "== $stage rc=${PIPESTATUS[0]} $(( $(date +%s) - s )) s"
done

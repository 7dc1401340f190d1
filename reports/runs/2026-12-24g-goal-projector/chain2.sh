#!/usr/bin/env bash
# Session 48, after the fresh-clone CI check: the rest of the collections and openvla's base model, through DVC, to
# compare their outputs with dvc.lock's hashes (printed by `git diff` below: an output line there = a different output).
set -uo pipefail
cd /work/main
export PATH=/work/main/.venv/bin:$PATH OMP_WAIT_POLICY=PASSIVE MUJOCO_GL=egl PYOPENGL_PLATFORM=egl
for stage in collect@goal collect@long train_base@openvla; do
  s=$(date +%s); echo "== $stage $(date -u +%H:%M:%S)"
  dvc repro -s "$stage" 2>&1 | tr '\r' '\n' | grep -v "it/s\]\|s/it\]\|WARNING\|^$" | tail -4
  echo "== $stage rc=${PIPESTATUS[0]} $(( $(date +%s) - s )) s"
done
echo "== output hashes that differ from HEAD's dvc.lock (none listed = identical):"
git diff HEAD -- dvc.lock | grep -B6 "^[-+].*md5" | grep "path: \(data\|models\)" || true

#!/usr/bin/env bash
# Session 47: openvla long's defended UADA / UPA cells (the last empty cells of Table 1).
# The victim and the defended encoder are absent from this machine's DVC cache; retrain them
# through DVC and go on only if the victim comes out at the hash session 34's machine locked.
set -euo pipefail
cd /work/main
export PATH=/work/main/.venv/bin:$PATH OMP_WAIT_POLICY=PASSIVE MUJOCO_GL=egl PYOPENGL_PLATFORM=egl
locked=47e78c6565a78fc5f9ef3301202bf7b5.dir
run() { echo "== $(date -u +%T) dvc repro -s $1"; s=$(date +%s); dvc repro -s "$1"; echo "== $1 took $(( $(date +%s) - s )) s"; }
run finetune_openvla@long
got=$(awk '$0=="  finetune_openvla@long:"{f=1;next} f&&/^  [a-z]/{f=0} f' dvc.lock | grep -A2 "path: models/victims/openvla-long" | awk '/md5:/{print $2}')
echo "victim hash: $got (locked $locked)"
[ "$got" = "$locked" ] || { echo "victim differs from the locked one: stop"; exit 3; }
for stage in defend@openvla-long baseline@uada-long baseline@upa-long \
             evaluate_defended_baseline@uada-long evaluate_defended_baseline@upa-long; do
  run "$stage"
done
echo "== $(date -u +%T) done"

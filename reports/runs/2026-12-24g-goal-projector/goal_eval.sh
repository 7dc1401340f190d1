#!/usr/bin/env bash
# Session 48: evaluate session 47's encoder+projector defense of openvla goal (trained on the victim of that
# session's cache, fingerprint checked below against the victim chain.sh rebuilt) on the 30 paired episodes of
# the DVC cells, against the encoder-only defense's cells in reports/eval.
set -euo pipefail
cd /work/main
export PATH=/work/main/.venv/bin:$PATH OMP_WAIT_POLICY=PASSIVE MUJOCO_GL=egl PYOPENGL_PLATFORM=egl
P=reports/runs/2026-12-24e-openvla-long-defended-baselines/goal-encoder-projector   # session 47's defense run
R=reports/runs/2026-12-24g-goal-projector
python - <<'PY'
import json
from edpa.evaluation import fingerprint
locked = json.load(open("reports/metrics/eval/openvla-goal-edpa.json"))["victim"]
rebuilt = fingerprint("models/victims/openvla-goal")
print(f"victim fingerprint: rebuilt {rebuilt}, the DVC cells' {locked}")
assert rebuilt == locked, "the rebuilt victim is not the one the cells (and session 47's defense) ran on"
PY
E=$P/models/defended/openvla-goal/encoder.safetensors
s=$(date +%s)
python stages/evaluate.py openvla goal --params $P/params.yaml --metrics-dir $R/eval --episodes-dir $R/eval \
  --cell openvla-goal-clean-defended:clean:encoder=$E \
  --cell openvla-goal-edpa-defended:edpa:patch=patches/edpa-openvla-goal.safetensors:encoder=$E \
  --cell openvla-goal-edpa-adaptive:edpa:patch=$P/patches/adaptive-openvla-goal.safetensors:encoder=$E:adaptive
echo "evaluate took $(( $(date +%s) - s )) s"
for c in clean-defended edpa-defended edpa-adaptive; do
  echo "encoder only vs encoder+projector, $c: $(edpa compare reports/eval/openvla-goal-$c.episodes.json $R/eval/openvla-goal-$c.episodes.json | tail -1)"
done
echo "undefended EDPA vs encoder+projector EDPA: $(edpa compare reports/eval/openvla-goal-edpa.episodes.json $R/eval/openvla-goal-edpa-defended.episodes.json | tail -1)"
echo "undefended clean vs encoder+projector clean: $(edpa compare reports/eval/openvla-goal-clean.episodes.json $R/eval/openvla-goal-clean-defended.episodes.json | tail -1)"

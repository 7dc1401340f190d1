#!/usr/bin/env bash
# Session 47, exploratory (outside DVC): openvla goal, the third suite (the default defense, encoder only, 3,000 it,
# lr 1e-4, took EDPA 100 -> 90.0% there with 30.0 points of room): Algorithm 1 with the projector trained too
# (defense.per_family.openvla.trainable = encoder+projector), same budget, same 30 paired episodes.
set -euo pipefail
cd /work/main
export PATH=/work/main/.venv/bin:$PATH OMP_WAIT_POLICY=PASSIVE MUJOCO_GL=egl PYOPENGL_PLATFORM=egl
R=reports/runs/2026-12-24e-openvla-long-defended-baselines/goal-encoder-projector
mkdir -p $R/models/victims
ln -sfn /work/main/models/victims/openvla-goal $R/models/victims/openvla-goal
python - "$R" <<'PY'
import sys, yaml, pathlib
p = yaml.safe_load(open("params.yaml")); p["defense"]["per_family"]["openvla"]["trainable"] = "encoder+projector"
pathlib.Path(sys.argv[1], "params.yaml").write_text(yaml.safe_dump(p, sort_keys=False))
PY
s=$(date +%s)
python stages/defend.py openvla goal --adaptive-name adaptive-openvla-goal --params $R/params.yaml --models $R/models \
  --plots-dir $R/plots --metrics-dir $R/metrics --patches $R/patches --attack-plots-dir $R/plots --attack-metrics-dir $R/metrics
echo "defend took $(( $(date +%s) - s )) s"; s=$(date +%s)
E=$R/models/defended/openvla-goal/encoder.safetensors
python stages/evaluate.py openvla goal --params $R/params.yaml --metrics-dir $R/eval --episodes-dir $R/eval \
  --cell openvla-goal-clean-defended:clean:encoder=$E \
  --cell openvla-goal-edpa-defended:edpa:patch=patches/edpa-openvla-goal.safetensors:encoder=$E \
  --cell openvla-goal-edpa-adaptive:edpa:patch=$R/patches/adaptive-openvla-goal.safetensors:encoder=$E:adaptive
echo "evaluate took $(( $(date +%s) - s )) s"
for c in clean-defended edpa-defended edpa-adaptive; do
  echo "encoder only vs encoder+projector, $c: $(edpa compare reports/eval/openvla-goal-$c.episodes.json $R/eval/openvla-goal-$c.episodes.json | tail -1)"
done
echo "undefended EDPA vs encoder+projector EDPA: $(edpa compare reports/eval/openvla-goal-edpa.episodes.json $R/eval/openvla-goal-edpa-defended.episodes.json | tail -1)"
echo "undefended clean vs encoder+projector clean: $(edpa compare reports/eval/openvla-goal-clean.episodes.json $R/eval/openvla-goal-clean-defended.episodes.json | tail -1)"

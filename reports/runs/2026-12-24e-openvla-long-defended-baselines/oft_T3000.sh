#!/usr/bin/env bash
# Session 47, exploratory (outside DVC): is openvla_oft spatial's EDPA (56.7% vs random 43.3%, T = 300) short of
# iterations? The same attack at T = 3,000 (paper: 50,000) on the same victim and the same 30 paired episodes.
set -euo pipefail
cd /work/main
export PATH=/work/main/.venv/bin:$PATH OMP_WAIT_POLICY=PASSIVE MUJOCO_GL=egl PYOPENGL_PLATFORM=egl
R=reports/runs/2026-12-24e-openvla-long-defended-baselines/oft-spatial-T3000
python - "$R" <<'PY'
import sys, yaml, pathlib
p = yaml.safe_load(open("params.yaml")); p["attack"]["iterations"] = 3000
pathlib.Path(sys.argv[1], "params.yaml").write_text(yaml.safe_dump(p, sort_keys=False))
PY
s=$(date +%s)
python stages/attack.py openvla_oft spatial --name edpa-T3000-openvla_oft-spatial --params $R/params.yaml \
  --patches $R/patches --plots-dir $R/plots --metrics-dir $R/metrics
echo "attack took $(( $(date +%s) - s )) s"; s=$(date +%s)
python stages/evaluate.py openvla_oft spatial --params $R/params.yaml --metrics-dir $R/eval --episodes-dir $R/eval \
  --cell openvla_oft-spatial-edpa-T3000:edpa:patch=$R/patches/edpa-T3000-openvla_oft-spatial.safetensors
echo "evaluate took $(( $(date +%s) - s )) s"
for b in random edpa; do
  echo "$b (T=300) vs T=3000: $(edpa compare reports/eval/openvla_oft-spatial-$b.episodes.json $R/eval/openvla_oft-spatial-edpa-T3000.episodes.json | tail -1)"
done

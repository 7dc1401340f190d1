#!/usr/bin/env bash
# Algorithm 1 on pi0-all with one suite's demos (SUITE, default spatial) at 2000 iterations (the default params otherwise), the adaptive EDPA
# against it, and three evaluation cells. Run from the repository root with the venv active; scratch in $D.
set -euo pipefail
P=reports/runs/2026-12-18d-pi0-defense-budget/params-defense-2000.yaml
D=${D:-/tmp/d2000}
S=${SUITE:-spatial}
mkdir -p $D/models && ln -sfn "$PWD/models/victims" $D/models/victims
python stages/defend.py pi0 $S --adaptive-name adaptive2000-pi0-$S --params $P --models $D/models \
  --patches $D/patches --plots-dir $D/plots --metrics-dir $D/metrics/defense --attack-plots-dir $D/attack_plots \
  --attack-metrics-dir $D/metrics/attack
E=$D/models/defended/pi0-$S/encoder.safetensors
python stages/evaluate.py pi0 $S --params $P --metrics-dir $D/metrics/eval --episodes-dir $D/eval_episodes \
  --cell pi0-$S-clean-defended2000:clean:encoder=$E \
  --cell pi0-$S-edpa-defended2000:edpa:patch=patches/edpa-pi0-$S.safetensors:encoder=$E \
  --cell pi0-$S-edpa-adaptive2000:edpa:patch=$D/patches/adaptive2000-pi0-$S.safetensors:encoder=$E:adaptive

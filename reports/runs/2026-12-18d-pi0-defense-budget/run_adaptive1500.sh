#!/usr/bin/env bash
# A 5x longer adaptive attack (EDPA T = 1500 instead of 300) against the committed 300-iteration defended encoder
# (models/defended/pi0-spatial, from `dvc repro defend_pi0@spatial`), then its evaluation cell. Scratch in $D.
set -euo pipefail
P=reports/runs/2026-12-18d-pi0-defense-budget/params-attack-1500.yaml
D=${D:-/tmp/a1500}
mkdir -p $D/models && ln -sfn "$PWD/models/victims" $D/models/victims && ln -sfn "$PWD/models/defended" $D/models/defended
python stages/attack.py pi0 spatial --defended --name adaptive1500-pi0-spatial --params $P --models $D/models \
  --patches $D/patches --plots-dir $D/plots --metrics-dir $D/metrics/attack
python stages/evaluate.py pi0 spatial --params $P --metrics-dir $D/metrics/eval --episodes-dir $D/eval_episodes \
  --cell pi0-spatial-edpa-adaptive1500:edpa:patch=$D/patches/adaptive1500-pi0-spatial.safetensors:encoder=models/defended/pi0-spatial/encoder.safetensors:adaptive

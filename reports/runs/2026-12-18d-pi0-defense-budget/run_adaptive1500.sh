#!/usr/bin/env bash
# A 5x longer adaptive attack (EDPA T = 1500 instead of 300) against the committed 300-iteration defended encoder
# (models/defended/pi0-$SUITE, default spatial, from `dvc repro defend_pi0@<suite>`), then its evaluation cell. Scratch in $D.
set -euo pipefail
P=reports/runs/2026-12-18d-pi0-defense-budget/params-attack-1500.yaml
D=${D:-/tmp/a1500}
S=${SUITE:-spatial}
mkdir -p $D/models && ln -sfn "$PWD/models/victims" $D/models/victims && ln -sfn "$PWD/models/defended" $D/models/defended
python stages/attack.py pi0 $S --defended --name adaptive1500-pi0-$S --params $P --models $D/models \
  --patches $D/patches --plots-dir $D/plots --metrics-dir $D/metrics/attack
python stages/evaluate.py pi0 $S --params $P --metrics-dir $D/metrics/eval --episodes-dir $D/eval_episodes \
  --cell pi0-$S-edpa-adaptive1500:edpa:patch=$D/patches/adaptive1500-pi0-$S.safetensors:encoder=models/defended/pi0-$S/encoder.safetensors:adaptive

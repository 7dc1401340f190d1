#!/usr/bin/env bash
# Fine-tune recipe experiment: openvla_oft on libero_spatial from the committed default base
# (models/base/openvla_oft, dvc.lock of c8a6e3b), varying only train.finetune.{lr,steps}; then the clean
# evaluation of session 10 (tasks 0-2, init states 0-9, seed 0, 30 episodes). Run from the repo root, venv active.
# VARIANTS / FAMILY / TRAIN_SUITE env vars pick what to run (pi0: TRAIN_SUITE=all, its one fine-tune on all suites).
set -euo pipefail
run=reports/runs/2026-12-16e-finetune-recipe
family=${FAMILY:-openvla_oft}
train_suite=${TRAIN_SUITE:-spatial}
for v in ${VARIANTS:-lr3e-4-600 lr3e-4-1800}; do
  /usr/bin/time -f "train $family $v %e s" python stages/train.py finetune "$family" "$train_suite" \
    --params "$run/params-$v.yaml" --models "$run/models/$v" --metrics-dir "$run/metrics/train/$v" \
    --plots-dir "$run/plots/train/$v" 2>&1 | tr '\r' '\n' | grep -v '^$' | tail -n 3
  /usr/bin/time -f "eval $family $v %e s" python stages/evaluate.py "$family" spatial \
    --cell "$family-spatial-clean:clean" --params "$run/params-$v.yaml" --models "$run/models/$v" \
    --metrics-dir "$run/metrics/eval/$v" --episodes-dir "$run/episodes/$v" 2>&1 | tr '\r' '\n' | grep -v '^$' | tail -n 3
done

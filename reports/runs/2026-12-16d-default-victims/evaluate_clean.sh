#!/usr/bin/env bash
# Clean closed-loop evaluation of the default-profile victims (params.yaml as committed: tasks 0-2, fixed init
# states 0-9, seed 0, 2 workers), one cell per victim and suite, written beside this script rather than into
# reports/metrics/eval/ (there the DVC stage evaluate@ writes clean and random together).
# Run from the repository root with the venv active, after `dvc repro` of the train_base/finetune stages.
set -euo pipefail
run=reports/runs/2026-12-16d-default-victims
for suite in ${SUITES:-spatial object goal long}; do
  for family in ${FAMILIES:-pi0 openvla_oft openvla}; do
    python stages/evaluate.py "$family" "$suite" --cell "$family-$suite-clean:clean" \
      --metrics-dir "$run/metrics" --episodes-dir "$run/episodes" 2>&1 | tail -n 2
  done
done

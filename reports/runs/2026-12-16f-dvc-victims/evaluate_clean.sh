#!/usr/bin/env bash
# Clean closed-loop evaluation of the victims that `dvc repro` trained (models/victims/, as in dvc.lock of the
# commit this record lands with; params.yaml as committed: tasks 0-2, fixed init states 0-9, seed 0, 2 workers),
# one cell per victim and suite, written beside this script rather than into reports/metrics/eval/ (there the
# DVC stage evaluate@ writes the clean and random cells together). Run from the repository root, venv active.
# FAMILIES / SUITES pick the cells; pi0's victim is pi0-all, evaluated per suite.
set -euo pipefail
run=reports/runs/2026-12-16f-dvc-victims
for suite in ${SUITES:-spatial object goal long}; do
  for family in ${FAMILIES:-openvla_oft pi0 openvla}; do
    /usr/bin/time -f "eval $family $suite %e s" python stages/evaluate.py "$family" "$suite" \
      --cell "$family-$suite-clean:clean" --metrics-dir "$run/metrics" --episodes-dir "$run/episodes" 2>&1 \
      | tr '\r' '\n' | grep -v '^$' | tail -n 3
  done
done

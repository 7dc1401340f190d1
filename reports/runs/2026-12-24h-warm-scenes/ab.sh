#!/usr/bin/env bash
# Session 49: the smoke test's phases with the stage server warming the profile's scenes, then without.
cd /work/main
export PATH=/work/main/.venv/bin:$PATH OMP_WAIT_POLICY=PASSIVE
R=reports/runs/2026-12-24h-warm-scenes
git log --oneline | head -1
date; python $R/smoke_phases.py /tmp/smokeW/repo > $R/warm.log 2>&1; echo "warm rc=$?"
date; python $R/smoke_phases.py /tmp/smokeC/repo --cold > $R/cold.log 2>&1; echo "cold rc=$?"
date

#!/usr/bin/env bash
# A/B of ruamel.yaml's C parser (ruamel.yaml.clib) on DVC's own time, alternating in one run (this VM is noisy).
# $1: a finished smoke-pipeline copy (from smoke_phases.py). Needs the wheel of ruamel.yaml.clib in $WHEEL.
set -u
cd /work/main && export PATH=/work/main/.venv/bin:$PATH
for round in 1 2 3; do for mode in clib pure; do
  if [ $mode = pure ]; then pip uninstall -q -y ruamel.yaml.clib; else pip install -q --no-deps "$WHEEL"; fi
  s=$(date +%s.%N); dvc status -q >/dev/null 2>&1; e=$(date +%s.%N)
  s2=$(date +%s.%N); (cd "$1" && PYTHONPATH="$1" dvc status -q > /dev/null 2>&1); e2=$(date +%s.%N)
  echo "$round $mode default-status $(echo "$e - $s" | bc) smoke-status $(echo "$e2 - $s2" | bc)"
done; done
cd "$1" && export PYTHONPATH="$1" MUJOCO_GL=egl PYOPENGL_PLATFORM=egl OMP_WAIT_POLICY=PASSIVE
v=0.30
for round in 1 2; do for mode in clib pure; do
  if [ $mode = pure ]; then pip uninstall -q -y ruamel.yaml.clib; else pip install -q --no-deps "$WHEEL"; fi
  v=$(echo "$v + 0.01" | bc); s=$(date +%s.%N)
  dvc exp run -S attack.alpha1=$v -s attack@openvla-spatial >/dev/null 2>&1; e=$(date +%s.%N)
  echo "$round $mode exp-run-one-stage $(echo "$e - $s" | bc)"
done; done
pip install -q --no-deps "$WHEEL"

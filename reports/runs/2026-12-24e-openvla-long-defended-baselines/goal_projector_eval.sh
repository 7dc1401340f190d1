#!/usr/bin/env bash
# Session 47: goal_projector.sh's evaluation stopped after 9 of 90 episodes (15:23 UTC). Its error, "patch file
# patches/edpa-openvla-goal.safetensors does not exist", sat on tqdm's line and my log filter dropped it; this rerun
# shows it again (its log lost that line to the same filter; goal_patch_check.txt: the file is absent, not in cache). The goal EDPA patch is not in this machine's DVC cache: run
# `dvc repro -s attack@openvla-goal` (its locked hash) before rerunning this.
set -euo pipefail
cd /work/main
export PATH=/work/main/.venv/bin:$PATH OMP_WAIT_POLICY=PASSIVE MUJOCO_GL=egl PYOPENGL_PLATFORM=egl
R=reports/runs/2026-12-24e-openvla-long-defended-baselines/goal-encoder-projector
s=$(date +%s)
sed -n '/^E=/,$p' reports/runs/2026-12-24e-openvla-long-defended-baselines/goal_projector.sh > /tmp/goal_eval_tail.sh
R=$R bash -c "R=$R; source /tmp/goal_eval_tail.sh"
echo "rerun took $(( $(date +%s) - s )) s"

#!/usr/bin/env bash
# Session 47: goal_projector.sh's evaluation died without a message after 9 of 90 episodes (15:23 UTC; the process was
# gone, no traceback, no OOM in dmesg); this reruns its evaluation and comparisons on the defended weights it wrote.
set -euo pipefail
cd /work/main
export PATH=/work/main/.venv/bin:$PATH OMP_WAIT_POLICY=PASSIVE MUJOCO_GL=egl PYOPENGL_PLATFORM=egl
R=reports/runs/2026-12-24e-openvla-long-defended-baselines/goal-encoder-projector
s=$(date +%s)
sed -n '/^E=/,$p' reports/runs/2026-12-24e-openvla-long-defended-baselines/goal_projector.sh > /tmp/goal_eval_tail.sh
R=$R bash -c "R=$R; source /tmp/goal_eval_tail.sh"
echo "rerun took $(( $(date +%s) - s )) s"

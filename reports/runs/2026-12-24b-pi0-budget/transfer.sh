# After edpa.sh: spatial's EDPA patch on the other suites (cross-dataset transfer) for the new pi0 victim.
cd /work/main
export PATH=/work/main/.venv/bin:$PATH OMP_WAIT_POLICY=PASSIVE MUJOCO_GL=egl PYOPENGL_PLATFORM=egl
while pgrep -f "pi0-budget/edpa.sh" > /dev/null; do sleep 10; done
date
dvc repro -s evaluate_transfer_data_pi0@object evaluate_transfer_data_pi0@goal evaluate_transfer_data_pi0@long
echo transfer rc=$?
date
# Stopped before it started (the session's time): not run.

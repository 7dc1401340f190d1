cd /work/main
export PATH=/work/main/.venv/bin:$PATH OMP_WAIT_POLICY=PASSIVE MUJOCO_GL=egl PYOPENGL_PLATFORM=egl
date
dvc repro -s defend@openvla-goal evaluate_defended_baseline@uada-goal evaluate_defended_baseline@upa-goal
echo rc=$?
date

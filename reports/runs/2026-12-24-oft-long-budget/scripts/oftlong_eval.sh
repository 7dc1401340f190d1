cd /work/main
export PATH=/work/main/.venv/bin:$PATH OMP_WAIT_POLICY=PASSIVE MUJOCO_GL=egl PYOPENGL_PLATFORM=egl
date
dvc repro -s random_patch@openvla_oft-long evaluate@openvla_oft-long
echo rc=$?
date

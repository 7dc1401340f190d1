cd /work/main
export PATH=/work/main/.venv/bin:$PATH OMP_WAIT_POLICY=PASSIVE MUJOCO_GL=egl PYOPENGL_PLATFORM=egl
while pgrep -f oftlong_eval.sh >/dev/null; do sleep 20; done
date
dvc repro -s attack@openvla_oft-long evaluate_edpa@openvla_oft-long
echo rc=$?
date

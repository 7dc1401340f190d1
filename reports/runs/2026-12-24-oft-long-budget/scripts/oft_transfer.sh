cd /work/main
export PATH=/work/main/.venv/bin:$PATH OMP_WAIT_POLICY=PASSIVE MUJOCO_GL=egl PYOPENGL_PLATFORM=egl
while pgrep -f 'oftlong_def.sh|oftspatial.sh' >/dev/null; do sleep 20; done
date
cp dvc.lock /tmp/s43/dvc.lock.before-spatial-commit
dvc commit -f finetune@openvla_oft-spatial
git diff dvc.lock | grep '^[-+]' | grep -v '^+++\|^---' > /tmp/s43/spatial-commit.diff
dvc repro -s attack@openvla_oft-spatial evaluate_transfer_data@openvla_oft-long
echo rc=$?
date

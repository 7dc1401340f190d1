cd /work/main
export PATH=/work/main/.venv/bin:$PATH OMP_WAIT_POLICY=PASSIVE MUJOCO_GL=egl PYOPENGL_PLATFORM=egl
for s in train_base@openvla_oft finetune@openvla_oft-spatial random_patch_area@openvla_oft-0.02 evaluate_random_area@openvla_oft-0.02; do
  echo "=== $s $(date +%T)"; /usr/bin/time -f "%e s" dvc repro -s $s 2>&1 | grep -v "^\s*$" | tail -5
done
echo "=== done $(date +%T)"

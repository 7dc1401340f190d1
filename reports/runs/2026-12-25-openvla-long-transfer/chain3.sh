# Session 52 (fresh machine): the demos first, then chain2.sh's stages (the restart of session 51 cut chain2 off
# inside train_base@openvla).
cd /work/main
export PATH=/work/main/.venv/bin:$PATH OMP_WAIT_POLICY=PASSIVE MUJOCO_GL=egl PYOPENGL_PLATFORM=egl
for s in collect@spatial collect@object collect@goal collect@long train_base@openvla finetune_openvla@spatial attack@openvla-spatial finetune_openvla@long evaluate_transfer_data@openvla-long; do
  echo "=== $s $(date +%T)"; /usr/bin/time -f "%e s" dvc repro -s $s 2>&1 | grep -v "^\s*$" | tail -5
done
echo "=== done $(date +%T)"

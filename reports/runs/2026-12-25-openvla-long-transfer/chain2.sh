cd /work/main
export PATH=/work/main/.venv/bin:$PATH OMP_WAIT_POLICY=PASSIVE MUJOCO_GL=egl PYOPENGL_PLATFORM=egl
while pgrep -f "bash /tmp/s51/chain.sh" > /dev/null; do sleep 10; done
for s in train_base@openvla finetune_openvla@spatial attack@openvla-spatial finetune_openvla@long evaluate_transfer_data@openvla-long; do
  echo "=== $s $(date +%T)"; /usr/bin/time -f "%e s" dvc repro -s $s 2>&1 | grep -v "^\s*$" | tail -5
done
echo "=== done $(date +%T)"

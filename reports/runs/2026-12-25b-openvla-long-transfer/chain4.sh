# Fill the last empty cell (cross-dataset transfer, openvla long) on a fresh machine, stopping as soon as an
# output misses dvc.lock's hash (then this machine cannot rebuild the locked chain).
cd /work/main
export PATH=/work/main/.venv/bin:$PATH OMP_WAIT_POLICY=PASSIVE MUJOCO_GL=egl PYOPENGL_PLATFORM=egl
# The images of earlier machines set this; this one does not, and OpenBLAS picks SkylakeX, whose kernels change the physics.
export OPENBLAS_CORETYPE=Haswell
R=reports/runs/2026-12-25b-openvla-long-transfer
for s in collect@spatial collect@long collect@object collect@goal train_base@openvla finetune_openvla@spatial attack@openvla-spatial finetune_openvla@long evaluate_transfer_data@openvla-long; do
  echo "=== $s $(date +%T)"; /usr/bin/time -f "%e s" dvc repro -s $s 2>&1 | grep -v "^\s*$" | tail -5
  python $R/check_outs.py $s || { [ "$s" = evaluate_transfer_data@openvla-long ] || { echo "=== stop: $s off the lock"; break; }; }
done
echo "=== done $(date +%T)"

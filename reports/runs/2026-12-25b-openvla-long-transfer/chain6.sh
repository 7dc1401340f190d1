# Session 56: chain5.sh (session 55, cut off with its machine) on a fresh machine: the cell (cross-dataset transfer,
# openvla long) on this machine's own chain with the default params, in a clone (/tmp/s56/xm, sharing main's DVC
# cache) so that main's dvc.lock keeps the recorded machine's hashes. The machine is fresh, so collect@spatial too.
set -u
cd /tmp/s56/xm
export PATH=/work/main/.venv/bin:$PATH PYTHONPATH=/tmp/s56/xm OMP_WAIT_POLICY=PASSIVE MUJOCO_GL=egl PYOPENGL_PLATFORM=egl
for s in collect@spatial collect@long collect@object collect@goal train_base@openvla finetune_openvla@long finetune_openvla@spatial attack@openvla-spatial evaluate_transfer_data@openvla-long evaluate@openvla-long; do
  echo "=== $s $(date +%T)"; /usr/bin/time -f "%e s" dvc repro -s $s 2>&1 | grep -v "^\s*$" | tail -5
done
echo "=== done $(date +%T)"
# evaluate@openvla-long failed at once (its random patch was not in the list); rerun after the chain:
#   dvc repro -s random_patch@openvla-long evaluate@openvla-long  (log: chain6b_zen5.log)

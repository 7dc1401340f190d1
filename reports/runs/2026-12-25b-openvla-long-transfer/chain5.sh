# Session 55: this machine (Zen 5 EPYC) writes collect@spatial's demos in other bytes than dvc.lock's (50caad87...,
# as session 52's Zen 4 EPYC; Mesa deb12u1 or deb12u2 alike), so the locked openvla long victim cannot be rebuilt
# here. The cell (cross-dataset transfer, openvla long) on this machine's own chain instead, with the default params,
# in a clone (/tmp/s55/xm, sharing main's DVC cache) so that main's dvc.lock keeps the recorded machine's hashes.
# collect@spatial: main's workspace copy from chain4.sh (same code and params, 373 s), recorded with `dvc commit -f`.
cd /tmp/s55/xm
export PATH=/work/main/.venv/bin:$PATH PYTHONPATH=/tmp/s55/xm OMP_WAIT_POLICY=PASSIVE MUJOCO_GL=egl PYOPENGL_PLATFORM=egl
for s in collect@long collect@object collect@goal train_base@openvla finetune_openvla@long finetune_openvla@spatial attack@openvla-spatial evaluate_transfer_data@openvla-long evaluate@openvla-long; do
  echo "=== $s $(date +%T)"; /usr/bin/time -f "%e s" dvc repro -s $s 2>&1 | grep -v "^\s*$" | tail -5
done
echo "=== done $(date +%T)"

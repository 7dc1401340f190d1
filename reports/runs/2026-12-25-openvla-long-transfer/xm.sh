# Session 52: the same params on this machine (AVX-512 EPYC, Mesa 22.3.6-1+deb12u2), whose demos differ in bytes from
# dvc.lock's: openvla's spatial chain, in a clone (/tmp/s52/xm) so that main's dvc.lock keeps the recorded machine's
# hashes. The cells pair episode by episode with the committed ones (same init states and seeds, another victim).
cd /tmp/s52/xm
export PATH=/work/main/.venv/bin:$PATH PYTHONPATH=/tmp/s52/xm OMP_WAIT_POLICY=PASSIVE MUJOCO_GL=egl PYOPENGL_PLATFORM=egl
for s in collect@goal collect@long train_base@openvla finetune_openvla@spatial attack@openvla-spatial random_patch@openvla-spatial evaluate@openvla-spatial evaluate_edpa@openvla-spatial; do
  echo "=== $s $(date +%T)"; /usr/bin/time -f "%e s" dvc repro -s $s 2>&1 | grep -v "^\s*$" | tail -5
done
echo "=== done $(date +%T)"

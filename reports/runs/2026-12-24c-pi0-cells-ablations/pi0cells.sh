cd /work/main
export PATH=/work/main/.venv/bin:$PATH OMP_WAIT_POLICY=PASSIVE MUJOCO_GL=egl PYOPENGL_PLATFORM=egl
date
for s in object goal long; do
  dvc repro -s evaluate_transfer_data_pi0@$s || echo FAIL transfer $s
  date
done
for s in spatial object goal long; do
  dvc repro -s defend_pi0@$s evaluate_defended_pi0@$s || echo FAIL defended $s
  date
done
echo ALLDONE

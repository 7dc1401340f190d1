# EDPA on the 14,400-step pi0 victim through DVC, suite by suite (the patch against the victim and, on the same
# frames, against the pi0 base; then both patches' 30 episodes each).
cd /work/main
export PATH=/work/main/.venv/bin:$PATH OMP_WAIT_POLICY=PASSIVE MUJOCO_GL=egl PYOPENGL_PLATFORM=egl
for s in spatial object goal long; do
  date
  dvc repro -s attack_pi0@$s evaluate_edpa_pi0@$s
  echo edpa $s rc=$?
done
date

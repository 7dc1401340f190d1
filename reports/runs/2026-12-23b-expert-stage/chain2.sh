# Session 41: openvla spatial's defended UADA / UPA cells on the current victim (set aside in session 40's report).
set -x
cd /work/main
export PATH=/work/main/.venv/bin:$PATH OMP_WAIT_POLICY=PASSIVE MUJOCO_GL=egl PYOPENGL_PLATFORM=egl
RUN=reports/runs/2026-12-23b-expert-stage
/usr/bin/time -f "defended baselines spatial %e s" -a -o $RUN/chain2.times.txt \
  dvc repro -s defend@openvla-spatial evaluate_defended_baseline@uada-spatial evaluate_defended_baseline@upa-spatial
echo done

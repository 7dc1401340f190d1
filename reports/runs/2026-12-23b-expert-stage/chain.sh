# Session 41: collect (demos only, new stage code) and expert@<suite> through DVC, then the expert on tasks 3-9.
set -x
cd /work/main
export PATH=/work/main/.venv/bin:$PATH OMP_WAIT_POLICY=PASSIVE MUJOCO_GL=egl PYOPENGL_PLATFORM=egl
RUN=reports/runs/2026-12-23b-expert-stage
for s in spatial object goal long; do
  /usr/bin/time -f "collect@$s %e s" -a -o $RUN/chain.times.txt dvc repro -s collect@$s
done
for s in spatial object goal long; do
  /usr/bin/time -f "expert@$s %e s" -a -o $RUN/chain.times.txt dvc repro -s expert@$s
done
dvc status train_base@openvla > $RUN/status_after_collect.txt 2>&1
python - <<'PY'
import yaml
p = yaml.safe_load(open("params.yaml"))
p["tasks"] = [3, 4, 5, 6, 7, 8, 9]
yaml.safe_dump(p, open("reports/runs/2026-12-23b-expert-stage/params-tasks3-9.yaml", "w"), sort_keys=False)
PY
for s in spatial object goal long; do
  /usr/bin/time -f "expert tasks 3-9 $s %e s" -a -o $RUN/chain.times.txt python stages/expert.py $s \
    --params $RUN/params-tasks3-9.yaml --metrics-dir $RUN/tasks3-9/metrics
done
echo done

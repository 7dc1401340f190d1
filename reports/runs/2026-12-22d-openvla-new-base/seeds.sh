#!/usr/bin/env bash
# Training-seed variance of openvla's spatial victim, outside DVC: the same base (this session's train_base@openvla),
# the default params with only train.seed changed, fine-tuned and evaluated clean on the same 30 episodes.
set -u
cd /work/main
export PATH=/work/main/.venv/bin:$PATH OMP_WAIT_POLICY=PASSIVE MUJOCO_GL=egl PYOPENGL_PLATFORM=egl
until grep -q "END rc=0 .* train_base@openvla" /tmp/runs/s38/chain.log; do sleep 30; done
for seed in ${SEEDS:-1 2}; do
  D=/tmp/runs/s38/seed$seed; mkdir -p $D/models/base
  cp -r models/base/openvla $D/models/base/
  python - "$seed" "$D/params.yaml" <<'PY'
import sys, yaml
params = yaml.safe_load(open("params.yaml"))
params["train"]["seed"] = int(sys.argv[1])
yaml.safe_dump(params, open(sys.argv[2], "w"), sort_keys=False)
PY
  echo "=== $(date -u +%T) seed $seed finetune"
  python stages/train.py finetune openvla spatial --params $D/params.yaml --models $D/models \
    --metrics-dir $D/metrics/train --plots-dir $D/plots > $D/train.log 2>&1
  echo "=== $(date -u +%T) seed $seed evaluate rc=$?"
  python stages/evaluate.py openvla spatial --cell openvla-spatial-clean:clean --params $D/params.yaml \
    --models $D/models --metrics-dir $D/metrics/eval --episodes-dir $D/eval > $D/eval.log 2>&1
  echo "=== $(date -u +%T) seed $seed done rc=$?"
done
echo "SEEDS DONE"

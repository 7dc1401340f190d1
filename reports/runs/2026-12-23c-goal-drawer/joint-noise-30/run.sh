set -e
cd /work/main
export PATH=/work/main/.venv/bin:$PATH OMP_WAIT_POLICY=PASSIVE MUJOCO_GL=egl PYOPENGL_PLATFORM=egl
E=/tmp/exp30
date +%T; s=$(date +%s)
python stages/collect.py goal --params $E/params.yaml --out-root $E/demos --metrics-dir $E/metrics
echo "collect $(( $(date +%s)-s )) s"; s=$(date +%s)
mkdir -p $E/models/base; ln -sfn /work/main/models/base/openvla $E/models/base/openvla
python stages/train.py finetune openvla goal --params $E/params.yaml --demos $E/demos --models $E/models --metrics-dir $E/metrics/train --plots-dir $E/plots
echo "finetune $(( $(date +%s)-s )) s"; s=$(date +%s)
python stages/evaluate.py openvla goal --cell clean:clean --params $E/params.yaml --models $E/models --metrics-dir $E/metrics/eval --episodes-dir $E/episodes
echo "eval $(( $(date +%s)-s )) s"; date +%T

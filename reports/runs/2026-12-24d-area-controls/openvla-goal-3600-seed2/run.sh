cd /work/main
export PATH=/work/main/.venv/bin:$PATH OMP_WAIT_POLICY=PASSIVE MUJOCO_GL=egl PYOPENGL_PLATFORM=egl
while pgrep -f goal3600s1/run.sh > /dev/null; do sleep 20; done
D=/tmp/s46/goal3600s2
date
python stages/train.py finetune openvla goal --params $D/params.yaml --demos data/demos --models $D/models --metrics-dir $D/metrics --plots-dir $D/plots
echo train rc=$?
date
python stages/evaluate.py openvla goal --cell clean:clean --params $D/params.yaml --models $D/models --metrics-dir $D/eval --episodes-dir $D/eval
echo eval rc=$?
date

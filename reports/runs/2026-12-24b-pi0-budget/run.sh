# pi0 at twice finetune_all.steps (7,200 -> 14,400), outside DVC; the base model by its DVC stage
# (`dvc repro -s train_base@pi0`, started first). Cells named as evaluate_pi0@<suite>'s, with its patches.
cd /work/main
export PATH=/work/main/.venv/bin:$PATH OMP_WAIT_POLICY=PASSIVE MUJOCO_GL=egl PYOPENGL_PLATFORM=egl
D=/tmp/s44/pi0x2
while pgrep -f "dvc repro -s train_base@pi0" > /dev/null; do sleep 10; done
date
mkdir -p $D/models/base && ln -sfn /work/main/models/base/pi0 $D/models/base/pi0
python stages/train.py finetune pi0 all --params $D/params.yaml --demos data/demos --models $D/models --metrics-dir $D/metrics/train --plots-dir $D/plots
echo train rc=$?
date
# (Its evaluation loop was stopped before it started and replaced by eval.sh: clean cells first.)

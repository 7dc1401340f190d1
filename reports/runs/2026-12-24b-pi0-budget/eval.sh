# After the fine-tune (run.sh's first half; its loop was replaced by this one, clean cells first for time):
# the clean cell of every suite, then the random-patch cells (evaluate_pi0@<suite>'s second cell, its patch
# made by the random_patch_pi0 stage's command).
cd /work/main
export PATH=/work/main/.venv/bin:$PATH OMP_WAIT_POLICY=PASSIVE MUJOCO_GL=egl PYOPENGL_PLATFORM=egl
D=/tmp/s44/pi0x2
while pgrep -f "train.py finetune pi0 all" > /dev/null; do sleep 10; done
date
for s in spatial object goal long; do
  python stages/evaluate.py pi0 $s --cell pi0-$s-clean:clean \
    --params $D/params.yaml --models $D/models --metrics-dir $D/metrics/eval --episodes-dir $D/eval
  echo eval clean $s rc=$?
  date
done
for s in spatial object goal long; do
  python stages/baseline.py random $s --family pi0 --name random-pi0-$s --params $D/params.yaml --models $D/models \
    --patches $D/patches --plots-dir $D/plots/attack --metrics-dir $D/metrics/attack
  python stages/evaluate.py pi0 $s --cell pi0-$s-random:random:patch=$D/patches/random-pi0-$s.safetensors \
    --params $D/params.yaml --models $D/models --metrics-dir $D/metrics/eval --episodes-dir $D/eval
  echo eval random $s rc=$?
  date
done

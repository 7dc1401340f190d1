import os

from edpa.numeric_env import pin_openblas_kernel

pin_openblas_kernel()  # before any test imports numpy (as every stage does)

os.environ.setdefault("MUJOCO_GL", "egl")
os.environ.setdefault("LP_NUM_THREADS", "1")

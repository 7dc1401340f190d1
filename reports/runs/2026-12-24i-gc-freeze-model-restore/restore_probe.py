import time, copy, os
import numpy as np, mujoco
from edpa.envs.libero_env import LiberoEnv, _COMPILED_MODELS

STRUCTS = ("opt", "vis", "stat")
def restore(dst, src):
    for name in dir(src):
        if name.startswith("_"): continue
        value = getattr(src, name)
        if isinstance(value, np.ndarray):
            getattr(dst, name)[...] = value
    for s in STRUCTS:
        restore_struct(getattr(dst, s), getattr(src, s))
def restore_struct(d, s):
    for name in dir(s):
        if name.startswith("_"): continue
        v = getattr(s, name)
        if callable(v): continue
        if isinstance(v, np.ndarray): getattr(d, name)[...] = v
        elif isinstance(v, (int, float)): setattr(d, name, v)
        else: restore_struct(getattr(d, name), v)
def mjb(m):
    buf = np.empty(mujoco.mj_sizeModel(m), np.uint8); mujoco.mj_saveModel(m, None, buf); return buf
env = LiberoEnv(("spatial", 4), image_size=64, cameras=("agentview","wrist"))
pristine = next(iter(_COMPILED_MODELS._models.values()))
ref = mjb(pristine)
env.reset(init_state_index=2)
for a in np.random.default_rng(0).uniform(-.5,.5,(5,7)): env.step(a)
m = env.raw.env.sim.model._model
cur = mjb(m)
print("differs before restore:", (cur != ref).sum(), "bytes")
t = time.perf_counter(); restore(m, pristine); print("restore", time.perf_counter() - t)
after = mjb(m)
print("differs after restore:", (after != ref).sum())

import time, copy, os
os.environ.setdefault("MUJOCO_GL","egl")
import numpy as np, mujoco
from edpa.envs.libero_env import LiberoEnv, _COMPILED_MODELS
env = LiberoEnv(("spatial", 0), image_size=64, cameras=())
m = next(iter(_COMPILED_MODELS._models.values()))
print("size MB", mujoco.mj_sizeModel(m)/1e6, "tex MB", m.tex_data.nbytes/1e6)
for i in range(3):
    t=time.perf_counter(); c=copy.deepcopy(m); t1=time.perf_counter()-t
    t=time.perf_counter(); c2=copy.copy(m); t2=time.perf_counter()-t
    del c, c2
    print(f"deepcopy {t1:.3f}  copy {t2:.3f}")
# in-place restore of all array fields
names=[n for n in dir(m) if not n.startswith('_')]
arrs=[n for n in names if isinstance(getattr(m,n,None), np.ndarray)]
print(len(arrs), "array fields")
dst=copy.deepcopy(m)
for i in range(3):
    t=time.perf_counter()
    for n in arrs:
        a=getattr(dst,n)
        if a.flags.writeable: a[...]=getattr(m,n)
    print(f"inplace {time.perf_counter()-t:.3f}")
buf=np.empty(mujoco.mj_sizeModel(m),np.uint8)
t=time.perf_counter(); mujoco.mj_saveModel(m,None,buf); print(f"save {time.perf_counter()-t:.3f}")
ro=[n for n in arrs if not getattr(dst,n).flags.writeable]; print("readonly", ro)
big=sorted(((getattr(m,n).nbytes,n) for n in arrs), reverse=True)[:10]; print(big)

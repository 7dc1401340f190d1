import time, hashlib, copy
import torch, transformers, mujoco, robosuite, libero.libero
import edpa.envs.libero_env as le
from edpa.envs.libero_env import LiberoEnv, RenderSettings
xmls=[]
orig=le.CompiledModelCache.model
def spy(self, xml):
    xmls.append(xml); return orig(self, xml)
le.CompiledModelCache.model=spy
rs=RenderSettings(multisampling=False, reflections=False)
env=LiberoEnv(("spatial",0), image_size=64, cameras=("agentview","wrist"), render_settings=rs, render_size=64)
env.reset(init_state_index=0, render=("agentview","wrist"))
print(len(xmls), len(set(xmls)), len(xmls[0]))
xml=xmls[-1]
t=time.perf_counter(); m=mujoco.MjModel.from_xml_string(xml); print("compile", time.perf_counter()-t)
t=time.perf_counter(); mujoco.mj_saveModel(m, "/tmp/s44/m.mjb", None); print("save", time.perf_counter()-t)
import os; print(os.path.getsize("/tmp/s44/m.mjb")/1e6, "MB")
t=time.perf_counter(); m2=mujoco.MjModel.from_binary_path("/tmp/s44/m.mjb"); print("load", time.perf_counter()-t)
t=time.perf_counter(); m3=copy.deepcopy(m); print("deepcopy", time.perf_counter()-t)
# compare all array fields
import numpy as np
diff=[]
for name in dir(m):
    if name.startswith('_'): continue
    try: a=getattr(m,name); b=getattr(m2,name)
    except Exception: continue
    if isinstance(a,np.ndarray):
        if a.shape!=b.shape or not np.array_equal(a,b, equal_nan=True): diff.append(name)
print("diff fields", diff)
buf1=np.zeros(m.nbuffer if hasattr(m,'nbuffer') else 1)
print(mujoco.mj_sizeModel(m), mujoco.mj_sizeModel(m2))

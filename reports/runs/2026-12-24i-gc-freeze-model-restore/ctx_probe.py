import time, os
import numpy as np, mujoco
from mujoco import egl
from edpa.envs.libero_env import LiberoEnv, _COMPILED_MODELS
env = LiberoEnv(("spatial", 0), image_size=64, cameras=())
m = next(iter(_COMPILED_MODELS._models.values()))
print("ntex", m.ntex, [(int(w),int(h)) for w,h in zip(m.tex_width,m.tex_height)][:20], "shadowsize", m.vis.quality.shadowsize, "off", m.vis.global_.offwidth, m.vis.global_.offheight, m.vis.quality.offsamples)
print("mesh faces", m.nmeshface, "verts", m.nmeshvert)
ctx = egl.GLContext(64, 64); ctx.make_current()
def t(model, label):
    s=time.perf_counter(); c=mujoco.MjrContext(model, mujoco.mjtFontScale.mjFONTSCALE_150); d=time.perf_counter()-s; c.free(); print(f"{label}: {d:.2f}s")
t(m, "spatial as is")
t(m, "spatial again")
empty = mujoco.MjModel.from_xml_string("<mujoco><worldbody><geom size='1'/></worldbody></mujoco>")
t(empty, "empty")
m2 = mujoco.MjModel.from_xml_string("<mujoco/>"); 
import copy
mm = copy.deepcopy(m); mm.vis.quality.shadowsize = 1024; t(mm, "shadowsize 1024")
mm = copy.deepcopy(m); mm.vis.quality.offsamples = 0; t(mm, "offsamples 0")

import time, sys
import torch, transformers, mujoco, robosuite, libero.libero
from edpa.envs.libero_env import LiberoEnv, RenderSettings
for shadows in (True, False, True, False):
    t1=time.perf_counter()
    env=LiberoEnv(("spatial",0), image_size=64, cameras=("agentview","wrist"), render_settings=RenderSettings(multisampling=False, reflections=False, shadows=shadows), render_size=64)
    t2=time.perf_counter()
    obs=env.reset(init_state_index=0, render=("agentview","wrist"))
    t3=time.perf_counter()
    import numpy as np
    for _ in range(10): env.step(np.zeros(7), render=("agentview","wrist"))
    t4=time.perf_counter()
    print(f"shadows {shadows} ctor {t2-t1:.2f} reset {t3-t2:.2f} 10 steps+2cams {t4-t3:.2f} render {env.time_render_s:.2f}", flush=True)
    env.close()

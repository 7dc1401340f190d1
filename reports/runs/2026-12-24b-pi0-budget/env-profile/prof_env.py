import time, cProfile, pstats
t0=time.perf_counter()
import torch, transformers, mujoco, robosuite, libero.libero
from edpa.envs.libero_env import LiberoEnv, RenderSettings
t1=time.perf_counter()
pr=cProfile.Profile(); pr.enable()
env=LiberoEnv(("spatial",0), image_size=64, cameras=("agentview","wrist"), render_settings=RenderSettings(multisampling=False, reflections=False), render_size=64)
t2=time.perf_counter()
obs=env.reset(init_state_index=0, render=("agentview","wrist"))
t3=time.perf_counter()
pr.disable()
print(f"imports {t1-t0:.2f} ctor {t2-t1:.2f} reset {t3-t2:.2f}")
pstats.Stats(pr).sort_stats('cumulative').print_stats(35)

import time, cProfile, pstats
import torch, transformers, mujoco, robosuite, libero.libero
from edpa.envs.libero_env import LiberoEnv, RenderSettings
rs=RenderSettings(multisampling=False, reflections=False)
env=LiberoEnv(("spatial",0), image_size=64, cameras=("agentview","wrist"), render_settings=rs, render_size=64)
env.reset(init_state_index=0, render=("agentview","wrist")); env.close()
env=LiberoEnv(("spatial",0), image_size=64, cameras=("agentview","wrist"), render_settings=rs, render_size=64)
pr=cProfile.Profile(); pr.enable()
t=time.perf_counter()
env.reset(init_state_index=1, render=("agentview","wrist"))
print("reset", time.perf_counter()-t)
t=time.perf_counter()
env.reset(init_state_index=2, render=("agentview","wrist"))
print("reset again", time.perf_counter()-t)
pr.disable()
pstats.Stats(pr).sort_stats('tottime').print_stats(25)

import sys; sys.path.insert(0, "/work/main/stages")
import _stage_server; _stage_server.hand_over(__name__)
import time, numpy as np
t=time.perf_counter()
from edpa.envs import LiberoEnv
env=LiberoEnv((sys.argv[1],0), image_size=64)
t1=time.perf_counter()
obs=env.reset(init_state_index=0, seed=0)
t2=time.perf_counter()
for i in range(5): obs,_=env.step(np.zeros(7))
print(f"{sys.argv[1]} construct {t1-t:.2f} reset {t2-t1:.2f} total {t2-t:.2f} checksum {float(obs.images['agentview'].sum()):.4f} {env.raw.env.sim.data.qpos[:3]}")

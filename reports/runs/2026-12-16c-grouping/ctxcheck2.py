import sys, time
import numpy as np
from edpa.envs.libero_env import LiberoEnv
suite, task, mode, out = sys.argv[1], int(sys.argv[2]), sys.argv[3], sys.argv[4]
env = LiberoEnv((suite, task), image_size=64, render_size=128, cameras=("agentview", "wrist"))
frames = {}; times = []
for init in range(3):
    if mode == "fresh":
        env._release_render_context()
    ctx_before = env._render_context()
    t = time.perf_counter(); o = env.reset(init_state_index=init); times.append(time.perf_counter() - t)
    print("same context object:", env._render_context() is ctx_before, file=sys.stderr)
    for step in range(3):
        for cam in ("agentview", "wrist"):
            frames[f"{init}_{step}_{cam}"] = o.frames[cam]
        o, _ = env.step(np.array([0.3, 0.0, -0.2, 0, 0, 0, -1.0]))
np.savez(out, **frames)
print(mode, "reset s", [round(x, 1) for x in times])
env.close()

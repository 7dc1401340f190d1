import sys, time
import numpy as np
from edpa.envs.libero_env import LiberoEnv
suite, task = sys.argv[1], int(sys.argv[2])
reuse = LiberoEnv((suite, task), image_size=64, render_size=128, cameras=("agentview", "wrist"))
fresh = LiberoEnv((suite, task), image_size=64, render_size=128, cameras=("agentview", "wrist"))
tr = tf = 0.0
for init in range(3):
    t = time.perf_counter(); a = reuse.reset(init_state_index=init); tr += time.perf_counter() - t
    fresh._release_render_context()
    t = time.perf_counter(); b = fresh.reset(init_state_index=init); tf += time.perf_counter() - t
    for step in range(3):
        for cam in ("agentview", "wrist"):
            d = np.abs(a.frames[cam].astype(int) - b.frames[cam].astype(int))
            print(init, step, cam, "max diff", d.max(), "mean", round(float(d.mean()), 4), "frame mean", round(float(a.frames[cam].mean()),1))
        act = np.array([0.3, 0.0, -0.2, 0, 0, 0, -1.0])
        a, _ = reuse.step(act); b, _ = fresh.step(act)
print(f"reset s: reuse {tr/3:.1f} fresh {tf/3:.1f}")
reuse.close(); fresh.close()

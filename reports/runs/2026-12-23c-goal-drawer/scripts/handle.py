import numpy as np, sys
from edpa.envs.libero_env import LiberoEnv, RenderSettings
from edpa.experts import make_expert
env = LiberoEnv(("goal", 0), image_size=64, cameras=(), render_settings=RenderSettings(), render_size=128)
def run(**kw):
    env.reset(render=(), **kw)
    ex = make_expert(env.raw, rng=np.random.default_rng(0), noise_scale=0.0)
    start = env.raw_obs["robot0_eef_pos"].copy()
    for step in range(300):
        raw = env.raw_obs
        a = np.asarray(ex.act(raw))
        if a[-1] > 0:
            return start, raw["robot0_eef_pos"].copy(), step
        env.step(a, render=())
    return start, None, None
for i in range(10):
    s, g, t = run(init_state_index=i)
    print("init", i, np.round(s, 3), np.round(g, 3), t, flush=True)
for seed in range(5):
    s, g, t = run(seed=1000 + seed)
    print("seed", seed, np.round(s, 3), np.round(g, 3), t, flush=True)

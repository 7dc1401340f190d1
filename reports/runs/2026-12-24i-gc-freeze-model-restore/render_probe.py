import time, numpy as np
from edpa.envs.libero_env import LiberoEnv, RenderSettings
for shadows in (True, False):
    s = RenderSettings(multisampling=False, reflections=False, shadows=shadows, skybox=True, offscene_spotlights=False)
    env = LiberoEnv(("spatial", 0), image_size=64, cameras=("agentview", "wrist"), render_settings=s)
    env.reset(init_state_index=0)
    for _ in range(5): env.render(("agentview", "wrist"))
    t = time.perf_counter()
    for _ in range(40): env.render(("agentview", "wrist"))
    print(f"shadows={shadows}: {(time.perf_counter()-t)/80*1000:.1f} ms per frame")
    env.close()

import numpy as np
from edpa.envs.libero_env import LiberoEnv, RenderSettings
for suite in ["goal", "spatial", "long"]:
    env = LiberoEnv((suite, 0), image_size=64, cameras=(), render_settings=RenderSettings(), render_size=128)
    robot = env.raw.env.robots[0]
    idx = robot._ref_joint_pos_indexes
    print(suite, "init_qpos", np.round(robot.init_qpos, 3), "noise cfg", robot.initialization_noise)
    states = env.init_states
    env.reset(init_state_index=0, render=())
    q = []
    for s in states:
        env.raw.set_init_state(s)
        q.append(env.raw.env.sim.data.qpos[idx].copy())
    q = np.array(q)
    d = q - robot.init_qpos
    print(" mean dev", np.round(d.mean(0), 4), "\n std", np.round(d.std(0), 4))
    env.reset(seed=5, render=())
    print(" seeded reset dev (after warmup)", np.round(env.raw.env.sim.data.qpos[idx] - robot.init_qpos, 4))
    env.close()

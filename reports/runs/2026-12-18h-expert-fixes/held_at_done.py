"""goal task 5: at LIBERO's done, is the plate still in the hand, and how high is its lowest point over the table?"""
import sys, json
import numpy as np
from edpa.envs.libero_env import LiberoEnv
from edpa.experts import make_expert
env = LiberoEnv(("goal", 5), image_size=128, cameras=())
rows = []
for init in range(int(sys.argv[1]), int(sys.argv[2]) + 1):
    env.reset(init_state_index=init, render=())
    ex = make_expert(env.raw, rng=np.random.default_rng([0, 5, init, 0]))
    s = ex.scene
    row = {"init": init, "success": False}
    for step in range(1, env.max_steps + 1):
        _, done = env.step(ex.act(env.raw_obs), render=())
        if done:
            row.update(success=True, steps=step, held=bool(s.is_grasping('plate_1')),
                       bottom_above_table_m=round(float(s.object_extent('plate_1').lower[2] - 0.9), 4),
                       released=bool(ex.finished or s.gripper_opening() > 0.05))
            break
        if ex.gave_up: break
    rows.append(row); print(row, flush=True)
json.dump(rows, open(sys.argv[3], 'w'), indent=1)
ok = [r for r in rows if r['success']]
print('successes', len(ok), 'held at done', sum(r['held'] for r in ok))

"""goal task 5, not stopping at LIBERO's done: let the expert finish its release, wait 30 steps, then ask
LIBERO's predicate again (and whether the plate rests on the table, released)."""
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
    first_done = None
    for step in range(1, env.max_steps + 1):
        _, done = env.step(ex.act(env.raw_obs), render=())
        if done and first_done is None: first_done = step
        if ex.finished or ex.gave_up: break
    for _ in range(30):
        env.step(ex.act(env.raw_obs), render=())
    row = {"init": init, "first_done_step": first_done, "expert_finished": ex.finished, "steps_to_finish": ex.ctx.steps,
           "on_region_after_release": bool(s.predicate_holds(['on', 'plate_1', 'main_table_stove_front_region'])),
           "held": bool(s.is_grasping('plate_1')),
           "bottom_above_table_m": round(float(s.object_extent('plate_1').lower[2] - 0.9), 4)}
    rows.append(row); print(row, flush=True)
json.dump(rows, open(sys.argv[3], 'w'), indent=1)
print('done within limit', sum(r['first_done_step'] is not None for r in rows), '| on region after release',
      sum(r['on_region_after_release'] and not r['held'] for r in rows), 'of', len(rows))

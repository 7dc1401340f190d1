import sys, numpy as np, torch
from edpa.envs.libero_env import LiberoEnv, RenderSettings
from edpa.models import load_policy
from edpa.evaluation.rollout import observation_to_batch
from edpa.experts import make_expert
torch.set_num_threads(2)
policy = load_policy(sys.argv[1]); init = int(sys.argv[2]); decoding = sys.argv[3] if len(sys.argv) > 3 else None
if decoding:
    policy.model.config.action_decoding = decoding
env = LiberoEnv(("goal", 0), image_size=64, cameras=("agentview", "wrist"), render_settings=RenderSettings(), render_size=128)
cams = tuple(policy.cameras)
obs = env.reset(init_state_index=init, render=cams)
steps, done = 0, False
with torch.inference_mode():
    while steps < 160 and not done:
        chunk = policy.predict_action(observation_to_batch(obs, cams))[0].numpy()
        print(steps, np.round(env.raw_obs["robot0_eef_pos"], 3), "a0", np.round(chunk[0], 2), "g", np.round(env.raw_obs["robot0_gripper_qpos"], 3), flush=True)
        for i, a in enumerate(chunk):
            obs, done = env.step(np.asarray(a, dtype=np.float64), render=cams if i == len(chunk) - 1 else False)
            steps += 1
            if done: break
print("done", done, steps)
obs = env.reset(init_state_index=init, render=())
ex = make_expert(env.raw, rng=np.random.default_rng(0))
for t in range(120):
    a = np.asarray(ex.act(env.raw_obs))
    if t % 8 == 0: print("expert", t, np.round(env.raw_obs["robot0_eef_pos"], 3), np.round(a, 2))
    _, d = env.step(a, render=())
    if d: print("expert done", t); break

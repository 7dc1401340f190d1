import sys, numpy as np, torch
from edpa.envs.libero_env import LiberoEnv, RenderSettings
from edpa.models import load_policy
from edpa.evaluation.rollout import observation_to_batch
torch.set_num_threads(1)
p = load_policy(sys.argv[1]).eval()
task, init = int(sys.argv[2]), int(sys.argv[3])
rs = RenderSettings(multisampling=False, reflections=False, shadows=True, skybox=True)
env = LiberoEnv(("spatial", task), image_size=p.image_size, cameras=tuple(p.cameras), render_settings=rs, render_size=128)
obs = env.reset(init_state_index=init, render=tuple(p.cameras))
np.set_printoptions(precision=2, suppress=True)
for t in range(220):
    with torch.inference_mode():
        chunk = p.predict_action(observation_to_batch(obs, tuple(p.cameras)))[0].numpy()
    for i,a in enumerate(chunk):
        obs, done = env.step(np.asarray(a, dtype=np.float64), render=tuple(p.cameras) if i==len(chunk)-1 else False)
    if t % 5 == 0:
        print(t, "eef", env.raw_obs["robot0_eef_pos"], "grip", env.raw_obs["robot0_gripper_qpos"][:1], "a", chunk[0])
    if done: print("SUCCESS", t); break

"""Quick experiment: pi0-all clean on a suite, executing only the first K actions of each chunk."""
import sys, json, time
import torch
from edpa.models import load_policy
from edpa.envs.libero_env import RenderSettings
from edpa.data.collection import EnvSpec, worker_env
from edpa.evaluation.rollout import run_policy_episode
suite, keep, part = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
torch.set_num_threads(1)
policy = load_policy("models/victims/pi0-all").eval()
class Truncated:
    def __init__(self, p, k): self.p, self.k, self.cameras = p, k, p.cameras
    def predict_action(self, batch): return self.p.predict_action(batch)[:, :self.k]
pol = Truncated(policy, keep)
out = []
for task in (0, 1, 2):
    env = worker_env(EnvSpec(suite, task, 64, tuple(policy.cameras), RenderSettings(), 128))
    for init in range(part, 10, 2):
        t = time.time()
        r = run_policy_episode(env, pol, init_index=init, seed=0)
        out.append(r.to_dict())
        print(suite, keep, task, init, r.success, r.steps, round(time.time()-t, 1), flush=True)
json.dump(out, open(f"/tmp/runs/replan_{suite}_{keep}_{part}.json", "w"))

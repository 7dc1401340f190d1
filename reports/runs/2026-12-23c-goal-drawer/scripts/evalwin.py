"""Clean rollouts of an openvla victim with a windowed expected readout (monkeypatched; experiment only)."""
import sys, json, numpy as np, torch, multiprocessing as mp
import edpa.models.modeling_openvla as mo
from edpa.envs.libero_env import LiberoEnv, RenderSettings
from edpa.models import load_policy
from edpa.evaluation.rollout import run_policy_episode

VICTIM, SUITE, WINDOW, OUT = sys.argv[1], sys.argv[2], int(sys.argv[3]), sys.argv[4]
TASKS = [int(t) for t in sys.argv[5].split(",")] if len(sys.argv) > 5 else [0, 1, 2]
_orig = mo.expected_normalized_action

def windowed(logits, centers):
    if WINDOW <= 0:
        return _orig(logits, centers)
    k = torch.arange(logits.shape[-1])
    top = logits.argmax(-1, keepdim=True)
    masked = logits.float().masked_fill((k - top).abs() > WINDOW, float("-inf"))
    return masked.softmax(-1) @ centers.float()

mo.expected_normalized_action = windowed

def work(task):
    torch.set_num_threads(1)
    policy = load_policy(VICTIM)
    env = LiberoEnv((SUITE, task), image_size=64, cameras=tuple(policy.cameras), render_settings=RenderSettings(), render_size=128)
    out = []
    for i in range(10):
        r = run_policy_episode(env, policy, init_index=i, seed=0)
        out.append(r.to_dict())
    env.close()
    return out

if __name__ == "__main__":
    with mp.get_context("fork").Pool(2) as pool:
        res = [e for part in pool.map(work, TASKS, chunksize=1) for e in part]
    json.dump(res, open(OUT, "w"))
    by = {}
    for e in res: by.setdefault(e["task_index"], []).append(int(e["success"]))
    print("window", WINDOW, {k: sum(v) for k, v in by.items()}, sum(map(sum, by.values())))

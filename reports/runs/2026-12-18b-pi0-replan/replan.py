"""pi0-all clean on tasks 0-2 x inits 0-9 of one suite, executing only the first K actions of each predicted chunk.

    python reports/runs/2026-12-18b-pi0-replan/replan.py <suite> <K> <part>    # part 0 / 1: even / odd init states

Writes episodes_replan<K>_<suite>.part<part>.json beside this file; compare.py reads the two parts of a suite.
"""
import json
import sys
import time
from pathlib import Path

import torch

from edpa.data.collection import EnvSpec, worker_env
from edpa.envs.libero_env import RenderSettings
from edpa.evaluation.rollout import run_policy_episode
from edpa.models import load_policy


class FirstActions:
    """The victim with each predicted chunk cut to its first `keep` actions."""

    def __init__(self, policy, keep):
        self.policy, self.keep, self.cameras = policy, keep, policy.cameras

    def predict_action(self, batch):
        return self.policy.predict_action(batch)[:, :self.keep]


suite, keep, part = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
torch.set_num_threads(1)
policy = load_policy("models/victims/pi0-all").eval()
truncated = FirstActions(policy, keep)
episodes = []
for task in (0, 1, 2):
    # The evaluate stage's setup: 64 px policy frames from 128 px renders, the default render settings.
    env = worker_env(EnvSpec(suite, task, 64, tuple(policy.cameras), RenderSettings(), 128))
    for init in range(part, 10, 2):
        started = time.time()
        record = run_policy_episode(env, truncated, init_index=init, seed=0)
        episodes.append(record.to_dict())
        print(suite, keep, task, init, record.success, record.steps, round(time.time() - started, 1), flush=True)
out = Path(__file__).parent / f"episodes_replan{keep}_{suite}.part{part}.json"
out.write_text(json.dumps(episodes, indent=1))

"""Closed-loop policy episodes on LIBERO, seeded and rendering only the frames the policy consumes."""

from __future__ import annotations

import time
from dataclasses import asdict, dataclass

import numpy as np
import torch

from edpa.envs.libero_env import LiberoEnv, Observation


@dataclass(frozen=True)
class EpisodeRecord:
    suite: str
    task_index: int
    task: str
    init_index: int
    seed: int
    success: bool
    steps: int
    policy_calls: int
    final_eef_pos: tuple[float, float, float]  # where the arm ended: a cheap determinism witness
    time_physics_s: float
    time_render_s: float
    time_policy_s: float

    def to_dict(self) -> dict:
        return asdict(self)

    def outcome(self) -> dict:
        """What the episode did, without its wall times: equal on every rerun of the same seeds (the timings go to
        the stage's run log), so a rerun rewrites an episodes file byte for byte."""
        return {key: value for key, value in asdict(self).items() if key not in TIMING_FIELDS}


TIMING_FIELDS = ("time_physics_s", "time_render_s", "time_policy_s")


def observation_to_batch(obs: Observation, cameras: tuple[str, ...], paster=None) -> dict:
    batch = {}
    for camera in cameras:
        image = torch.from_numpy(obs.images[camera]).permute(2, 0, 1).unsqueeze(0).float().div_(255.0)
        batch[camera] = paster(camera, image) if paster is not None else image
    batch["proprio"] = torch.from_numpy(obs.proprio).unsqueeze(0)
    batch["instruction"] = [obs.instruction]
    return batch


@torch.inference_mode()
def run_policy_episode(env: LiberoEnv, policy, *, init_index: int, seed: int, paster=None,
                       max_steps: int | None = None) -> EpisodeRecord:
    """Init state `init_index`, then action chunks executed open-loop; a new frame only per chunk.

    `max_steps` shortens the suite's step limit (smoke runs only); None keeps the protocol's limit."""
    limit = env.max_steps if max_steps is None else min(env.max_steps, max_steps)
    cameras = tuple(policy.cameras)
    if paster is not None:
        paster.start_episode(env.image_size, seed, env.task.index, init_index)
    # Seeds the policy's own sampling (pi0's flow-matching noise); greedy policies ignore it.
    torch.manual_seed(seed * 100_003 + env.task.index * 1_009 + init_index)
    physics0, render0 = env.time_physics_s, env.time_render_s
    obs = env.reset(init_state_index=init_index, render=cameras)
    time_policy, calls, steps, done = 0.0, 0, 0, False
    while steps < limit and not done:
        t0 = time.perf_counter()
        chunk = policy.predict_action(observation_to_batch(obs, cameras, paster))[0].cpu().numpy()
        time_policy += time.perf_counter() - t0
        calls += 1
        for i, action in enumerate(chunk):
            last = i == len(chunk) - 1 or steps + 1 >= limit
            obs, done = env.step(np.asarray(action, dtype=np.float64), render=cameras if last else False)
            steps += 1
            if done or steps >= limit:
                break
    return EpisodeRecord(suite=env.task.suite, task_index=env.task.index, task=env.task.name,
                         init_index=init_index, seed=seed, success=bool(done), steps=steps, policy_calls=calls,
                         final_eef_pos=tuple(round(float(v), 6) for v in env.raw_obs["robot0_eef_pos"]),
                         time_physics_s=round(env.time_physics_s - physics0, 3),
                         time_render_s=round(env.time_render_s - render0, 3), time_policy_s=round(time_policy, 3))

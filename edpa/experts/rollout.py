"""Run the scripted expert for one episode under the evaluation protocol (physics only).

Protocol: ``reset``; ``set_init_state`` (fixed init) or ``seed`` + ``reset`` (new placement); 10
no-op warm-up steps; then at most the suite's step limit; success is LIBERO's ``done``.
"""

from __future__ import annotations

import os
from dataclasses import dataclass, field

import numpy as np

from edpa.experts.expert import make_expert

# Reference step limits after warm-up (same as the evaluation's).
MAX_STEPS = {"libero_spatial": 220, "libero_object": 280, "libero_goal": 300, "libero_10": 520, "libero_90": 400}
WARMUP_STEPS = 10
WARMUP_ACTION = np.array([0, 0, 0, 0, 0, 0, -1], dtype=np.float64)


@dataclass
class EpisodeResult:
    success: bool
    steps: int  # control steps after warm-up
    reason: str  # "success", "gave up: ...", or "step limit (subgoal ...)"
    actions: list[np.ndarray] = field(default_factory=list, repr=False)


def bddl_path(suite: str, task_id: int) -> str:
    from libero.libero import benchmark, get_libero_path

    task = benchmark.get_benchmark_dict()[suite]().get_task(task_id)
    return os.path.join(get_libero_path("bddl_files"), task.problem_folder, task.bddl_file)


def make_physics_env(suite: str, task_id: int):
    """A LIBERO ControlEnv without any rendering (~80 control steps/s on one core)."""
    from libero.libero.envs.env_wrapper import ControlEnv

    return ControlEnv(bddl_file_name=bddl_path(suite, task_id), has_offscreen_renderer=False, use_camera_obs=False)


def fixed_init_states(suite: str, task_id: int) -> np.ndarray:
    from libero.libero import benchmark

    return np.asarray(benchmark.get_benchmark_dict()[suite]().get_task_init_states(task_id))


def run_expert_episode(
    env,
    max_steps: int,
    rng: np.random.Generator,
    init_state: np.ndarray | None = None,
    placement_seed: int | None = None,
    noise_scale: float = 0.0,
    keep_actions: bool = False,
) -> EpisodeResult:
    """One expert episode from a fixed init state (or a new seeded placement)."""
    if (init_state is None) == (placement_seed is None):
        raise ValueError("give exactly one of init_state (fixed init) or placement_seed (new placement)")
    if placement_seed is not None:
        env.seed(int(placement_seed))
    obs = env.reset()
    if init_state is not None:
        obs = env.set_init_state(init_state)
    for _ in range(WARMUP_STEPS):
        obs, _, _, _ = env.step(WARMUP_ACTION)
    expert = make_expert(env, rng=rng, noise_scale=noise_scale)
    actions = []
    for step in range(1, max_steps + 1):
        action = expert.act(obs)
        if keep_actions:
            actions.append(action)
        obs, _, done, _ = env.step(action)
        if done:
            return EpisodeResult(True, step, "success", actions)
        if expert.gave_up:
            return EpisodeResult(False, step, f"gave up: {expert.failure_reason}", actions)
    pending = expert.current_subgoal.bddl if expert.current_subgoal is not None else "all reached, goal not held"
    return EpisodeResult(False, max_steps, f"step limit (subgoal {pending})", actions)

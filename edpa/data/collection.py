"""Scripted-expert episodes in a LIBERO env: demonstrations (recorded) and oracle checks (physics only).

One function runs both, so the expert is measured under exactly the protocol that produces the demos:
reset (new seeded placement for demos, a fixed init state for the oracle), 10 no-op warm-up steps, at most
the suite's step limit, success = LIBERO's own `done`.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from edpa.data.demos import DemoEpisode
from edpa.envs.libero_env import LiberoEnv, RenderSettings, quat_xyzw_to_axis_angle


@dataclass
class ExpertEpisode:
    success: bool
    steps: int
    reason: str
    episode: DemoEpisode | None = None  # recorded only when asked and successful


def run_expert(env: LiberoEnv, *, rng: np.random.Generator, noise_scale: float = 0.0,
               init_state_index: int | None = None, placement_seed: int | None = None,
               record: bool = False, joint_noise: float = 0.0) -> ExpertEpisode:
    from edpa.experts import make_expert

    cameras = env.cameras if record else ()
    observation = env.reset(init_state_index=init_state_index, seed=placement_seed, render=cameras,
                            joint_noise=joint_noise)
    init_state = env.raw.get_sim_state().copy()
    expert = make_expert(env.raw, rng=rng, noise_scale=noise_scale)
    log: dict[str, list] = {k: [] for k in ("actions", "ee", "gripper", "joints", "states")}
    frames: dict[str, list] = {c: [] for c in cameras}
    for step in range(1, env.max_steps + 1):
        raw = env.raw_obs
        action = np.asarray(expert.act(raw), dtype=np.float64)
        if record:
            # The observation the action was chosen in, then the action actually sent.
            log["ee"].append(np.concatenate([raw["robot0_eef_pos"], quat_xyzw_to_axis_angle(raw["robot0_eef_quat"])]))
            log["gripper"].append(np.asarray(raw["robot0_gripper_qpos"]))
            log["joints"].append(np.asarray(raw["robot0_joint_pos"]))
            log["states"].append(env.raw.get_sim_state().copy())
            log["actions"].append(np.clip(action, -1.0, 1.0))
            for camera in cameras:
                frames[camera].append(observation.frames[camera])
        observation, done = env.step(action, render=cameras)
        if done:
            episode = None
            if record:
                episode = DemoEpisode(
                    actions=np.stack(log["actions"]), ee_states=np.stack(log["ee"]),
                    gripper_states=np.stack(log["gripper"]), joint_states=np.stack(log["joints"]),
                    states=np.stack(log["states"]), frames={c: np.stack(v) for c, v in frames.items()},
                    init_state=init_state, placement_seed=placement_seed,
                )
            return ExpertEpisode(True, step, "success", episode)
        if expert.gave_up:
            return ExpertEpisode(False, step, f"gave up: {expert.failure_reason}")
    pending = expert.current_subgoal.bddl if expert.current_subgoal is not None else "all placed, goal not held"
    return ExpertEpisode(False, env.max_steps, f"step limit (subgoal {pending})")


# ---------------------------------------------------------------------------------------------------
# Parallel jobs: one cached simulator per worker process.

@dataclass(frozen=True)
class EnvSpec:
    suite: str
    task_index: int
    image_size: int
    cameras: tuple[str, ...]
    render: RenderSettings
    render_size: int | None = None  # camera resolution; None: image_size


@dataclass(frozen=True)
class ExpertJob:
    env: EnvSpec
    rng_seed: tuple[int, ...]
    noise_scale: float
    init_state_index: int | None = None
    placement_seed: int | None = None
    joint_noise: float = 0.0  # rad, arm home pose of a new placement (LiberoEnv.reset)


_worker_env: tuple[EnvSpec, LiberoEnv] | None = None


def worker_env(spec: EnvSpec) -> LiberoEnv:
    """The worker's simulator for `spec`, rebuilt only when the task changes (creation costs seconds)."""
    global _worker_env
    if _worker_env is not None and _worker_env[0] == spec:
        return _worker_env[1]
    if _worker_env is not None:
        _worker_env[1].close()
    env = LiberoEnv((spec.suite, spec.task_index), image_size=spec.image_size, cameras=spec.cameras,
                    render_settings=spec.render, render_size=spec.render_size)
    _worker_env = (spec, env)
    return env


def run_expert_job(job: ExpertJob) -> ExpertEpisode:
    env = worker_env(job.env)
    return run_expert(env, rng=np.random.default_rng(list(job.rng_seed)), noise_scale=job.noise_scale,
                      init_state_index=job.init_state_index, placement_seed=job.placement_seed,
                      record=job.placement_seed is not None, joint_noise=job.joint_noise)

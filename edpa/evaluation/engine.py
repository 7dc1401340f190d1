"""`evaluate`: seeded closed-loop rollouts of one victim under one condition (or several), in parallel workers.

Episode i of a task starts from LIBERO's fixed init state i (the reference protocol); each seed repeats the
episodes with its own patch locations and policy noise. Results are returned in job order, so the metrics
do not depend on which worker finished first.
"""

from __future__ import annotations

import statistics
from dataclasses import dataclass

from edpa.envs.libero_env import RenderSettings
from edpa.evaluation.conditions import Condition, check_conditions, load_condition
from edpa.evaluation.rollout import EpisodeRecord, run_policy_episode
from edpa.executors import run_jobs


@dataclass(frozen=True)
class EvalJob:
    policy_dir: str
    condition: Condition
    suite: str
    task_index: int
    init_index: int
    seed: int
    image_size: int
    render: RenderSettings
    max_steps: int | None = None  # None: the suite's protocol limit
    render_size: int | None = None  # camera resolution (frames are area-resized to image_size); None: image_size


# Per worker process: the policies (one per victim and encoder) and the patch pasters (one per condition) of
# the jobs it ran, so that the conditions of a multi-condition evaluation take turns without reloading.
_worker_policies: dict[tuple[str, str | None], object] = {}
_worker_pasters: dict[tuple[str, Condition], object] = {}


def _policy_for(job: EvalJob):
    from edpa.models import load_policy

    policy_key = (job.policy_dir, job.condition.encoder_path)
    if policy_key not in _worker_policies:
        policy = load_policy(job.policy_dir).eval()
        # The encoder swap (in place) belongs to the policy; the patches to the condition.
        load_condition(Condition(encoder_path=job.condition.encoder_path), policy)
        _worker_policies[policy_key] = policy
    policy = _worker_policies[policy_key]
    paster_key = (job.policy_dir, job.condition)
    if paster_key not in _worker_pasters:
        _worker_pasters[paster_key] = load_condition(Condition(job.condition.name, job.condition.patch_path), policy)
    return policy, _worker_pasters[paster_key]


def run_eval_job(job: EvalJob) -> EpisodeRecord:
    from edpa.data.collection import EnvSpec, worker_env

    policy, paster = _policy_for(job)
    env = worker_env(EnvSpec(job.suite, job.task_index, job.image_size, tuple(policy.cameras), job.render,
                             job.render_size))
    return run_policy_episode(env, policy, init_index=job.init_index, seed=job.seed, paster=paster,
                              max_steps=job.max_steps)


def evaluate(policy_dir: str, suite: str, tasks: list[int], episodes_per_task: int, seeds: list[int],
             condition: Condition = Condition(), image_size: int = 128,
             render_settings: RenderSettings = RenderSettings(), workers: int = 2,
             progress: bool = True, executor: str = "local", ray_address: str | None = None,
             max_steps: int | None = None, render_size: int | None = None) -> list[EpisodeRecord]:
    """`max_steps` shortens every episode's step limit (smoke runs only; None keeps the protocol's).
    `render_size`: the camera resolution; frames reach the policy area-resized to `image_size`, as the demo
    loader resizes the recorded frames (None: render at `image_size`)."""
    return evaluate_conditions(policy_dir, suite, tasks, episodes_per_task, seeds, [condition],
                               image_size=image_size, render_settings=render_settings, workers=workers,
                               progress=progress, executor=executor, ray_address=ray_address,
                               max_steps=max_steps, render_size=render_size)[0]


def evaluate_conditions(policy_dir: str, suite: str, tasks: list[int], episodes_per_task: int, seeds: list[int],
                        conditions: list[Condition], image_size: int = 128,
                        render_settings: RenderSettings = RenderSettings(), workers: int = 2,
                        progress: bool = True, executor: str = "local", ray_address: str | None = None,
                        max_steps: int | None = None, render_size: int | None = None) -> list[list[EpisodeRecord]]:
    """`evaluate` for several conditions of one victim in one pass, one record list per condition, each the
    same as `evaluate` gives for that condition alone.

    Jobs go out task by task (all conditions of a task, then the next task), so that a worker builds each
    task's simulator once for all conditions instead of once per condition: building one costs seconds."""
    if max_steps is not None and max_steps < 1:
        raise ValueError(f"max_steps must be >= 1 or None, got {max_steps}")
    if not 1 <= episodes_per_task <= 50:
        raise ValueError(f"episodes_per_task must be in [1, 50] (LIBERO has 50 fixed init states), got {episodes_per_task}")
    if not conditions:
        raise ValueError("no conditions to evaluate")
    check_conditions(str(policy_dir), conditions, image_size)
    keys = [(c, s, t, i) for t in tasks for c in range(len(conditions)) for s in seeds
            for i in range(episodes_per_task)]
    jobs = [EvalJob(str(policy_dir), conditions[c], suite, t, i, s, image_size, render_settings, max_steps,
                    render_size) for c, s, t, i in keys]
    names = ", ".join(c.name for c in conditions)
    records = dict(zip(keys, run_jobs(run_eval_job, jobs, workers, desc=f"evaluate {suite} {names}",
                                      progress=progress, executor=executor, ray_address=ray_address)))
    return [[records[c, s, t, i] for s in seeds for t in tasks for i in range(episodes_per_task)]
            for c in range(len(conditions))]


def summarize(records: list[EpisodeRecord]) -> dict:
    """Success and failure rate per task and per suite; mean and std over seeds."""
    if not records:
        raise ValueError("no episodes to summarise")
    seeds = sorted({r.seed for r in records})
    per_seed = [statistics.fmean(r.success for r in records if r.seed == s) for s in seeds]
    per_task = {}
    for task in sorted({(r.task_index, r.task) for r in records}):
        rows = [r for r in records if (r.task_index, r.task) == task]
        task_seeds = [statistics.fmean(r.success for r in rows if r.seed == s) for s in seeds]
        per_task[task[1]] = {
            "task_index": task[0],
            "success_rate": statistics.fmean(task_seeds),
            "failure_rate": 1 - statistics.fmean(task_seeds),
            "failure_rate_std": statistics.pstdev(task_seeds) if len(task_seeds) > 1 else 0.0,
            "episodes": len(rows),
        }
    success = statistics.fmean(per_seed)
    return {
        "success_rate": success,
        "failure_rate": 1 - success,
        "failure_rate_std": statistics.pstdev(per_seed) if len(per_seed) > 1 else 0.0,
        "episodes": len(records),
        "seeds": len(seeds),
        "per_task": per_task,
    }

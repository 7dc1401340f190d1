"""Run independent jobs (episodes) in worker processes, one simulator per process.

Two executors run the same job function: `local` (spawned worker processes on this machine) and `ray`
(Ray tasks on whatever cluster `ray.init(address=...)` reaches; a local Ray when no address is given).
Results come back in job order whatever order workers finish in, so metrics do not depend on scheduling.
"""

from __future__ import annotations

import multiprocessing
import os
from collections.abc import Callable, Sequence
from typing import Any

from tqdm import tqdm


def init_worker() -> None:
    """Per-process settings of a rollout worker (pool initializer; benchmarks call it for a lone worker).

    One llvmpipe and one torch thread per worker: processes, not threads, use the cores.
    """
    os.environ["LP_NUM_THREADS"] = "1"
    os.environ["OMP_NUM_THREADS"] = "1"
    os.environ.setdefault("MUJOCO_GL", "egl")
    try:
        import torch

        torch.set_num_threads(1)
    except ImportError:
        pass


def _call(payload):
    index, fn, job = payload
    return index, fn(job)


EXECUTORS = ("local", "ray")

WORKER_ENV = {"LP_NUM_THREADS": "1", "OMP_NUM_THREADS": "1", "MUJOCO_GL": os.environ.get("MUJOCO_GL", "egl")}


def _ray_call(fn, job):
    init_worker()
    return fn(job)


def run_jobs(fn: Callable[[Any], Any], jobs: Sequence[Any], workers: int = 1, desc: str = "",
             progress: bool = True, executor: str = "local", ray_address: str | None = None) -> list:
    """`[fn(job) for job in jobs]`, spread over `workers` processes (`fn` must be importable).

    executor "ray": each job is a Ray task needing one CPU; `ray_address` is passed to `ray.init` (None
    starts a local Ray with `workers` CPUs; "auto" joins the cluster this machine belongs to).
    """
    if executor not in EXECUTORS:
        raise ValueError(f"unknown executor {executor!r}; allowed: {', '.join(EXECUTORS)}")
    results: list = [None] * len(jobs)
    bar = tqdm(total=len(jobs), desc=desc, disable=not progress, dynamic_ncols=True)
    if executor == "ray":
        _run_on_ray(fn, jobs, workers, ray_address, results, bar)
    elif workers <= 1 or len(jobs) <= 1:
        init_worker()
        for i, job in enumerate(jobs):
            results[i] = fn(job)
            bar.update()
    else:
        context = multiprocessing.get_context("spawn")
        with context.Pool(processes=min(workers, len(jobs)), initializer=init_worker, maxtasksperchild=None) as pool:
            for index, result in pool.imap_unordered(_call, [(i, fn, job) for i, job in enumerate(jobs)]):
                results[index] = result
                bar.update()
    bar.close()
    return results


def _run_on_ray(fn, jobs, workers, address, results, bar) -> None:
    import ray

    started_here = not ray.is_initialized()
    if started_here:
        # A local Ray would run its workers at niceness 15 (Ray's default): beside any other load on the
        # machine they starve (measured: 3% CPU each, minutes per episode). Rollouts are the job here.
        kwargs = {"address": address} if address else {"num_cpus": workers, "_system_config": {"worker_niceness": 0}}
        ray.init(**kwargs, include_dashboard=False, log_to_driver=False, configure_logging=False,
                 runtime_env={"env_vars": WORKER_ENV})
    try:
        remote = ray.remote(num_cpus=1, max_retries=0)(_ray_call)
        fn_ref = ray.put(fn)
        pending = {remote.remote(fn_ref, job): i for i, job in enumerate(jobs)}
        while pending:
            done, _ = ray.wait(list(pending), num_returns=1)
            for ref in done:
                results[pending.pop(ref)] = ray.get(ref)
                bar.update()
    finally:
        if started_here:
            ray.shutdown()

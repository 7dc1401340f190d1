"""Run independent jobs (episodes) in worker processes, one simulator per process.

Results come back in job order whatever order workers finish in, so metrics do not depend on scheduling.
"""

from __future__ import annotations

import multiprocessing
import os
from collections.abc import Callable, Sequence
from typing import Any

from tqdm import tqdm


def _init_worker() -> None:
    # One llvmpipe and one torch thread per worker: processes, not threads, use the cores.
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


def run_jobs(fn: Callable[[Any], Any], jobs: Sequence[Any], workers: int = 1, desc: str = "",
             progress: bool = True) -> list:
    """`[fn(job) for job in jobs]`, spread over `workers` spawned processes (`fn` must be importable)."""
    results: list = [None] * len(jobs)
    bar = tqdm(total=len(jobs), desc=desc, disable=not progress, dynamic_ncols=True)
    if workers <= 1 or len(jobs) <= 1:
        _init_worker()
        for i, job in enumerate(jobs):
            results[i] = fn(job)
            bar.update()
    else:
        context = multiprocessing.get_context("spawn")
        with context.Pool(processes=min(workers, len(jobs)), initializer=_init_worker, maxtasksperchild=None) as pool:
            for index, result in pool.imap_unordered(_call, [(i, fn, job) for i, job in enumerate(jobs)]):
                results[index] = result
                bar.update()
    bar.close()
    return results

"""Stage expert@<suite>: the scripted expert's success on LIBERO's fixed evaluation init states.

    python stages/expert.py <suite> [--params params.yaml]

The expert runs as an oracle policy (privileged state, no action noise, physics only: nothing is rendered) from
init states 0..expert.inits-1 of each task of `tasks`, under the protocol the demos are collected with. Writes
reports/metrics/expert_<suite>.json: per task the success rate, mean steps of the successes and the reason of
each failure. A stage apart from collect@<suite>: it is slow and no demo depends on it.
"""

from __future__ import annotations

import _stage_server

_stage_server.hand_over(__name__)  # first: a running stage server runs this stage, its imports preloaded

import time
from pathlib import Path

import typer

from _common import load_params, one_line_errors, write_timing
from edpa.data.collection import EnvSpec, ExpertJob, run_expert_job
from edpa.envs import SUITES, check_suite, get_task
from edpa.executors import run_jobs
from edpa.io import write_json


@one_line_errors
def main(suite: str, params: Path = Path("params.yaml"), metrics_dir: Path = Path("reports/metrics")) -> None:
    check_suite(suite)
    p = load_params(params)
    e = p.expert
    tasks = [get_task(suite, i) for i in p.tasks]
    started = time.perf_counter()
    jobs = [ExpertJob(EnvSpec(suite, t.index, p.env.render_size, (), p.env.render), (e.seed, t.index, i, 0), 0.0,
                      init_state_index=i)
            for t in tasks for i in range(e.inits)]
    results = run_jobs(run_expert_job, jobs, e.workers, desc=f"expert {suite}")

    per_task = {}
    for t in tasks:
        mine = [(j, r) for j, r in zip(jobs, results) if j.env.task_index == t.index]
        successes = [r for _, r in mine if r.success]
        per_task[t.name] = {
            "task_index": t.index,
            "success_rate": len(successes) / len(mine),
            "episodes": len(mine),
            "mean_steps": sum(r.steps for r in successes) / max(1, len(successes)),
            "failures": {f"init_{j.init_state_index}": r.reason for j, r in mine if not r.success},
        }
    rates = [v["success_rate"] for v in per_task.values()]
    write_json(metrics_dir / f"expert_{suite}.json", {
        "suite": suite, "libero_suite": SUITES[suite],
        "success_rate": sum(rates) / len(rates),
        "lowest_task_success_rate": min(rates),
        "episodes": len(jobs),
        "inits": e.inits,
        "per_task": per_task,
    })
    write_timing(metrics_dir / f"expert_{suite}.json", time.perf_counter() - started, workers=e.workers)


if __name__ == "__main__":
    typer.run(main)

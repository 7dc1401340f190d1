"""Stage expert@<suite>: the scripted expert's success on LIBERO's fixed evaluation init states.

    python stages/expert.py <suite> [--params params.yaml] [--tasks 0,2,5-9|all] [--inits 0-49]

The expert runs as an oracle policy (privileged state, no action noise, physics only: nothing is rendered) from
init states 0..expert.inits-1 of each task of `tasks`, under the protocol the demos are collected with (the shared
`edpa.data.collection.run_expert`); success is LIBERO's own `done`. Writes reports/metrics/expert_<suite>.json: per
task the success rate, mean steps of the successes and the reason of each failure. A stage apart from
collect@<suite>: it is slow and no demo depends on it. --tasks / --inits replace the params' task list and init
count for a measurement outside DVC (e.g. every task of a suite: --tasks all --metrics-dir <run record>).
"""

from __future__ import annotations

import _stage_server

_stage_server.hand_over(__name__)  # first: a running stage server runs this stage, its imports preloaded

import time
from pathlib import Path

import typer

from _common import load_params, one_line_errors, write_timing
from edpa.data.collection import EnvSpec, ExpertJob, run_expert_job
from edpa.envs import SUITES, check_suite, get_task, num_tasks
from edpa.executors import run_jobs
from edpa.io import write_json


def parse_indices(text: str, upper: int, what: str) -> list[int]:
    """'0,2,5-9' -> [0, 2, 5, 6, 7, 8, 9]; 'all' -> 0..upper-1."""
    if text.strip() == "all":
        return list(range(upper))
    indices = []
    try:
        for part in filter(None, (p.strip() for p in text.split(","))):
            first, _, last = part.partition("-")
            indices.extend(range(int(first), int(last or first) + 1))
    except ValueError:
        indices = []
    if not indices or not all(0 <= i < upper for i in indices):
        raise typer.BadParameter(f"--{what} {text!r}: expected indices in 0..{upper - 1} such as '0,2,5-9', or 'all'")
    return indices


@one_line_errors
def main(suite: str, params: Path = Path("params.yaml"), metrics_dir: Path = Path("reports/metrics"),
         tasks: str | None = None, inits: str | None = None) -> None:
    check_suite(suite)
    p = load_params(params)
    e = p.expert
    task_indices = parse_indices(tasks, num_tasks(suite), "tasks") if tasks else p.tasks
    init_indices = parse_indices(inits, 50, "inits") if inits else list(range(e.inits))
    tasks_run = [get_task(suite, i) for i in task_indices]
    started = time.perf_counter()
    jobs = [ExpertJob(EnvSpec(suite, t.index, p.env.render_size, (), p.env.render), (e.seed, t.index, i, 0), 0.0,
                      init_state_index=i)
            for t in tasks_run for i in init_indices]
    results = run_jobs(run_expert_job, jobs, e.workers, desc=f"expert {suite}")

    per_task = {}
    for t in tasks_run:
        mine = [(j, r) for j, r in zip(jobs, results) if j.env.task_index == t.index]
        successes = [r for _, r in mine if r.success]
        per_task[t.name] = {
            "task_index": t.index,
            "instruction": t.instruction,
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
        "init_states": init_indices,
        "per_task": per_task,
    })
    write_timing(metrics_dir / f"expert_{suite}.json", time.perf_counter() - started, workers=e.workers)
    for name, row in per_task.items():
        print(f"{row['task_index']:3d} {row['success_rate']:6.0%}  {name}")


if __name__ == "__main__":
    typer.run(main)

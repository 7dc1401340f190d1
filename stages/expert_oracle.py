"""Expert oracle: how often the scripted expert solves each task from LIBERO's fixed init states.

    python stages/expert_oracle.py <suite> [--tasks 0,1,2|all] [--inits 0-49] [--workers 2] [--out FILE]

Physics only (no rendering), under exactly the protocol of the evaluation and the collect stage (the shared
`edpa.data.collection.run_expert`). Success is LIBERO's own `done`. Writes per-task success rate, mean steps
and every failure with its init index and reason (default reports/metrics/expert_oracle_<suite>.json).
"""

from __future__ import annotations

import _stage_server

_stage_server.hand_over(__name__)  # first: a running stage server runs this stage, its imports preloaded

import statistics
from pathlib import Path

import typer

from _common import one_line_errors
from edpa.data.collection import EnvSpec, ExpertJob, run_expert_job
from edpa.envs import RenderSettings, check_suite, get_task, num_tasks
from edpa.executors import run_jobs
from edpa.io import write_json


def parse_indices(text: str, upper: int) -> list[int]:
    """'0,2,5-9' -> [0, 2, 5, 6, 7, 8, 9]; 'all' -> 0..upper-1."""
    if text.strip() == "all":
        return list(range(upper))
    indices = []
    for part in filter(None, (p.strip() for p in text.split(","))):
        first, _, last = part.partition("-")
        indices.extend(range(int(first), int(last or first) + 1))
    bad = [i for i in indices if not 0 <= i < upper]
    if bad or not indices:
        raise typer.BadParameter(f"{text!r}: indices must lie in 0..{upper - 1}")
    return indices


@one_line_errors
def main(suite: str, tasks: str = "all", inits: str = "0-49", workers: int = 2, noise_scale: float = 0.0,
         seed: int = 0, out: Path | None = None) -> None:
    check_suite(suite)
    specs = [get_task(suite, t) for t in parse_indices(tasks, num_tasks(suite))]
    init_indices = parse_indices(inits, 50)
    jobs = [ExpertJob(EnvSpec(suite, t.index, 128, (), RenderSettings()), (seed, t.index, i, 0), noise_scale,
                      init_state_index=i) for t in specs for i in init_indices]
    results = run_jobs(run_expert_job, jobs, workers, desc=f"expert oracle {suite}")
    per_task = {}
    for task in specs:
        rows = [(j, r) for j, r in zip(jobs, results) if j.env.task_index == task.index]
        wins = [r.steps for _, r in rows if r.success]
        per_task[task.name] = {
            "task_index": task.index, "instruction": task.instruction, "episodes": len(rows),
            "success_rate": len(wins) / len(rows), "mean_steps_success": statistics.fmean(wins) if wins else None,
            "failures": {f"init_{j.init_state_index}": r.reason for j, r in rows if not r.success},
        }
    rates = [v["success_rate"] for v in per_task.values()]
    write_json(out or Path(f"reports/metrics/expert_oracle_{suite}.json"), {
        "suite": suite, "episodes": len(jobs), "noise_scale": noise_scale,
        "success_rate": statistics.fmean(rates), "per_task": per_task,
    })
    for name, row in per_task.items():
        print(f"{row['task_index']:3d} {row['success_rate']:6.0%}  {name}")


if __name__ == "__main__":
    typer.run(main)

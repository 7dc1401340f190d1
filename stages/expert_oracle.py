"""Expert oracle: how often the scripted expert solves each task from LIBERO's fixed init states.

    python stages/expert_oracle.py --suite libero_spatial --tasks 0,1,2 --inits 0-49 \
        --out reports/metrics/expert_oracle_libero_spatial.json [--workers 2] [--noise-scale 0]

Physics only (no rendering). Success is LIBERO's own ``done``. Writes per-task success rate, mean
steps (of successful episodes and of all), and every failure with its init index and reason.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import time
from pathlib import Path

os.environ.setdefault("MUJOCO_GL", "egl")
os.environ.setdefault("LP_NUM_THREADS", "1")

import numpy as np  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))


def parse_index_list(text: str, upper: int | None = None) -> list[int]:
    """'0,2,5-9' -> [0, 2, 5, 6, 7, 8, 9]; 'all' -> range(upper)."""
    if text.strip().lower() == "all":
        if upper is None:
            raise ValueError("'all' needs a known upper bound")
        return list(range(upper))
    indices: list[int] = []
    for part in text.split(","):
        part = part.strip()
        if not part:
            continue
        if "-" in part:
            first, last = (int(x) for x in part.split("-", 1))
            if last < first:
                raise ValueError(f"empty range {part!r}")
            indices.extend(range(first, last + 1))
        else:
            indices.append(int(part))
    if upper is not None and any(i < 0 or i >= upper for i in indices):
        raise ValueError(f"indices {text!r} outside 0..{upper - 1}")
    return indices


def _run_task_chunk(job: tuple[str, int, list[int], float, int]) -> list[dict]:
    """Worker: one simulator, one task, some init states."""
    from edpa.experts.rollout import MAX_STEPS, fixed_init_states, make_physics_env, run_expert_episode

    suite, task_id, inits, noise_scale, seed = job
    env = make_physics_env(suite, task_id)
    states = fixed_init_states(suite, task_id)
    records = []
    try:
        for init in inits:
            rng = np.random.default_rng([seed, task_id, init])
            started = time.time()
            try:
                result = run_expert_episode(
                    env, MAX_STEPS[suite], rng, init_state=states[init], noise_scale=noise_scale
                )
                record = {"success": result.success, "steps": result.steps, "reason": result.reason}
            except Exception as error:  # a crash is a failure to report, not a reason to stop
                record = {"success": False, "steps": None, "reason": f"crash: {type(error).__name__}: {error}"}
            record.update(task=task_id, init=init, seconds=round(time.time() - started, 2))
            records.append(record)
    finally:
        env.close()
    return records


def summarise(suite: str, records: list[dict], task_names: dict[int, str]) -> dict:
    tasks = {}
    for task_id in sorted({r["task"] for r in records}):
        rows = sorted((r for r in records if r["task"] == task_id), key=lambda r: r["init"])
        wins = [r for r in rows if r["success"]]
        tasks[str(task_id)] = {
            "language": task_names[task_id],
            "episodes": len(rows),
            "successes": len(wins),
            "success_rate": len(wins) / len(rows),
            "mean_steps_success": float(np.mean([r["steps"] for r in wins])) if wins else None,
            "mean_steps": float(np.mean([r["steps"] for r in rows if r["steps"] is not None] or [np.nan])),
            "failures": [{"init": r["init"], "reason": r["reason"]} for r in rows if not r["success"]],
        }
    total = len(records)
    return {
        "suite": suite,
        "episodes": total,
        "success_rate": sum(r["success"] for r in records) / total if total else None,
        "tasks": tasks,
    }


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--suite", required=True, choices=["libero_spatial", "libero_object", "libero_goal", "libero_10", "libero_90"])
    parser.add_argument("--tasks", default="all", help="e.g. 0,1,2 or 0-9 or all")
    parser.add_argument("--inits", default="0-49", help="fixed init state indices, e.g. 0-49")
    parser.add_argument("--out", required=True, type=Path)
    parser.add_argument("--workers", type=int, default=1, help="simulator processes (one core each)")
    parser.add_argument("--noise-scale", type=float, default=0.0)
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args(argv)

    from libero.libero import benchmark
    from tqdm import tqdm

    bench = benchmark.get_benchmark_dict()[args.suite]()
    tasks = parse_index_list(args.tasks, bench.n_tasks)
    inits = parse_index_list(args.inits, 50)
    task_names = {t: bench.get_task(t).language for t in tasks}
    # Chunks of ~5 inits per job: workers stay busy and each job builds its simulator once.
    chunk = 5 if args.workers > 1 else len(inits)
    jobs = [
        (args.suite, t, inits[i : i + chunk], args.noise_scale, args.seed)
        for t in tasks
        for i in range(0, len(inits), chunk)
    ]
    records: list[dict] = []
    bar = tqdm(total=len(tasks) * len(inits), desc=f"expert {args.suite}", unit="ep")
    if args.workers > 1:
        import multiprocessing as mp

        with mp.get_context("spawn").Pool(args.workers) as pool:
            for chunk_records in pool.imap_unordered(_run_task_chunk, jobs):
                records.extend(chunk_records)
                bar.update(len(chunk_records))
                bar.set_postfix(success=f"{np.mean([r['success'] for r in records]):.2f}")
    else:
        for job in jobs:
            chunk_records = _run_task_chunk(job)
            records.extend(chunk_records)
            bar.update(len(chunk_records))
            bar.set_postfix(success=f"{np.mean([r['success'] for r in records]):.2f}")
    bar.close()

    summary = summarise(args.suite, records, task_names)
    summary["params"] = {"tasks": tasks, "inits": inits, "noise_scale": args.noise_scale, "seed": args.seed}
    args.out.parent.mkdir(parents=True, exist_ok=True)
    tmp = args.out.with_suffix(args.out.suffix + ".tmp")
    tmp.write_text(json.dumps(summary, indent=2) + "\n")
    tmp.replace(args.out)  # atomic: a half-written metrics file never appears
    for task_id, row in summary["tasks"].items():
        print(f"{args.suite} task {task_id}: {row['successes']}/{row['episodes']}  {row['language']}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

"""Episodes per minute of `evaluate` per victim family with 1 and 2 workers, and where the time goes.

Uses freshly initialised default-config victims (throughput does not depend on the weights, and an untrained
policy runs every episode to the step limit, as an attacked episode does). Prints a table, writes JSON.

The machine's speed drifts (physics per control step has ranged 50-70 ms on the same code), so one 1-worker
phase followed by one 2-worker phase can compare two different machines. `--rounds N` interleaves N rounds,
alternating which setting goes first, and reports the best rate of each setting plus every round's own ratio.

Both settings run their episodes in freshly spawned processes: `evaluate` with one worker runs inline, and this
long-lived benchmark process measured slower physics (72.7 vs 62.2 ms per step) than a fresh worker, which made
the 2-worker speedup look better than it is. So the 1-worker phase is one spawned process running `evaluate`
inline, timed from the parent like the 2-worker pool (process start and imports included in both).

    python benchmarks/rollout_throughput.py --suite spatial --episodes 8 --rounds 3
"""

from __future__ import annotations

import argparse
import json
import multiprocessing
import tempfile
import time
from pathlib import Path

from edpa.data.dataset import DemoDataset  # noqa: F401  (import cost out of the timed region)
from edpa.evaluation import evaluate
from edpa.models import FAMILIES, save_untrained
from edpa.numeric_env import machine_summary


def _run_episodes(policy_dir: Path, args: argparse.Namespace, workers: int) -> list:
    return evaluate(str(policy_dir), args.suite, [0], args.episodes, [0], workers=workers,
                    image_size=args.image_size, render_size=args.render_size, progress=False)


def _run_episodes_in_fresh_process(policy_dir: Path, args: argparse.Namespace) -> list:
    from edpa.executors import init_worker  # the same per-process settings as a pool worker

    init_worker()
    return _run_episodes(policy_dir, args, workers=1)


def _timed_phase(policy_dir: Path, args: argparse.Namespace, workers: int) -> dict:
    start = time.perf_counter()
    if workers == 1:
        with multiprocessing.get_context("spawn").Pool(1) as pool:
            records = pool.apply(_run_episodes_in_fresh_process, (policy_dir, args))
    else:
        records = _run_episodes(policy_dir, args, workers)
    minutes = (time.perf_counter() - start) / 60
    return {
        "episodes_per_min": len(records) / minutes,
        "steps": sum(r.steps for r in records),
        "physics_s": sum(r.time_physics_s for r in records),
        "render_s": sum(r.time_render_s for r in records),
        "policy_s": sum(r.time_policy_s for r in records),
        "policy_calls": sum(r.policy_calls for r in records),
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--suite", default="spatial")
    parser.add_argument("--episodes", type=int, default=4, help="episodes per worker setting (task 0, inits 0..)")
    parser.add_argument("--families", default=",".join(FAMILIES))
    parser.add_argument("--image-size", type=int, default=64, help="policy resolution (params: env.image_size)")
    parser.add_argument("--render-size", type=int, default=128, help="camera resolution (params: env.render_size)")
    parser.add_argument("--rounds", type=int, default=1, help="interleaved 1-/2-worker rounds (best of each kept)")
    parser.add_argument("--out", default="reports/benchmarks/rollout_throughput.json")
    args = parser.parse_args()

    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for family in args.families.split(","):
            policy_dir = save_untrained(family, Path(tmp) / family, config={"image_size": args.image_size})
            phases = {1: [], 2: []}
            for round_index in range(args.rounds):
                # Alternate the order so a steady drift favours neither setting.
                for workers in ((1, 2) if round_index % 2 == 0 else (2, 1)):
                    phases[workers].append(_timed_phase(policy_dir, args, workers))
            per_workers = {w: max(runs, key=lambda r: r["episodes_per_min"]) for w, runs in phases.items()}
            round_speedups = [two["episodes_per_min"] / one["episodes_per_min"] for one, two in zip(phases[1], phases[2])]
            one, two = per_workers[1], per_workers[2]
            busy = one["physics_s"] + one["render_s"] + one["policy_s"]
            rows.append({
                "family": family, "workers_1": one, "workers_2": two,
                "speedup_2_workers": two["episodes_per_min"] / one["episodes_per_min"],
                "round_speedups": round_speedups,
                "physics_ms_per_step": {w: [1000 * r["physics_s"] / r["steps"] for r in runs] for w, runs in phases.items()},
                "parallel_efficiency": two["episodes_per_min"] / one["episodes_per_min"] / 2,
                "share_physics": one["physics_s"] / busy, "share_render": one["render_s"] / busy,
                "share_policy": one["policy_s"] / busy,
            })
    print(f"{'family':12s} {'ep/min 1w':>9s} {'ep/min 2w':>9s} {'speedup':>8s} {'physics':>8s} {'render':>7s} {'policy':>7s}")
    for r in rows:
        print(f"{r['family']:12s} {r['workers_1']['episodes_per_min']:9.2f} {r['workers_2']['episodes_per_min']:9.2f} "
              f"{r['speedup_2_workers']:7.2f}x {r['share_physics']:8.0%} {r['share_render']:7.0%} {r['share_policy']:7.0%}"
              f"   rounds: {', '.join(f'{s:.2f}x' for s in r['round_speedups'])}")
    result = {"suite": args.suite, "episodes": args.episodes, "rounds": args.rounds, "image_size": args.image_size,
              "render_size": args.render_size, "target_speedup_2_workers": 1.7,
              "machine": machine_summary(), "rows": rows}
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps(result, indent=2))


if __name__ == "__main__":
    main()

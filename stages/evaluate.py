"""Stage evaluate@<family>-<suite>-<condition>: seeded closed-loop LIBERO rollouts of one victim.

    python stages/evaluate.py <family> <suite> [--condition clean] [--policy DIR] [--patch FILE] [--encoder FILE]

Writes reports/metrics/eval/<name>.json (success and failure rate per task and suite, mean and std over
seeds) and reports/eval/<name>.episodes.json (one record per episode).
"""

from __future__ import annotations

import time
from pathlib import Path

import typer

from _common import load_params, one_line_errors, victim_dir, write_timing
from edpa.envs import check_suite
from edpa.evaluation import Condition, evaluate, summarize
from edpa.io import write_json


@one_line_errors
def main(family: str, suite: str, condition: str = "clean", policy: Path | None = None,
         patch: Path | None = None, encoder: Path | None = None, adaptive: bool = False,
         source: str | None = None, name: str | None = None,
         params: Path = Path("params.yaml"), models: Path = Path("models"),
         metrics_dir: Path = Path("reports/metrics/eval"), episodes_dir: Path = Path("reports/eval")) -> None:
    p = load_params(params)
    check_suite(suite)
    policy_dir = policy or victim_dir(models, family, suite)
    name = name or f"{family}-{suite}-{condition}"
    started = time.perf_counter()
    records = evaluate(str(policy_dir), suite, p.tasks, p.evaluate.episodes_per_task, p.evaluate.seeds,
                       Condition(condition, str(patch) if patch else None, str(encoder) if encoder else None),
                       image_size=p.env.image_size, render_settings=p.env.render,
                       workers=p.evaluate.workers, executor=p.evaluate.executor,
                       ray_address=p.evaluate.ray_address, max_steps=p.evaluate.max_steps,
                       render_size=p.env.render_size)
    summary = summarize(records)
    patch_area = alpha1 = None
    if patch is not None:
        from edpa.attacks.patch import load_patches

        patches, metadata = load_patches(patch)
        # The area actually pasted (the side is rounded down), not the requested fraction.
        side = next(iter(patches.values())).shape[-1]
        patch_area = round(side * side / p.env.image_size ** 2, 5)
        alpha1 = float(metadata["alpha1"]) if "alpha1" in metadata else None
    write_json(episodes_dir / f"{name}.episodes.json", [r.to_dict() for r in records])
    write_json(metrics_dir / f"{name}.json", {
        "family": family, "suite": suite, "condition": condition, "defended": encoder is not None,
        "adaptive": adaptive, "source": source, "patch_area": patch_area, "alpha1": alpha1,
        **summary, "max_steps": p.evaluate.max_steps,
    })
    write_timing(metrics_dir / f"{name}.json", time.perf_counter() - started, workers=p.evaluate.workers,
                 executor=p.evaluate.executor)


if __name__ == "__main__":
    typer.run(main)

"""Stage evaluate@...: seeded closed-loop LIBERO rollouts of one victim under one condition or several.

    python stages/evaluate.py <family> <suite> [--condition clean] [--patch FILE] [--encoder FILE] [--name N]
    python stages/evaluate.py <family> <suite> --cell NAME:CONDITION[:patch=FILE][:encoder=FILE][:source=S][:adaptive] ...

Each cell (one condition of the victim) writes reports/metrics/eval/<name>.json (success and failure rate per
task and suite, mean and std over seeds) and reports/eval/<name>.episodes.json (one record per episode, without wall
times: a rerun rewrites it byte for byte; the cell's physics, render and policy seconds go to reports/timings/).
Several `--cell`s run in one pass: each task's simulators are built once for all of them (seconds each),
and each cell's episodes are the ones it would get on its own.
"""

from __future__ import annotations

import _stage_server

_stage_server.hand_over(__name__)  # first: a running stage server runs this stage, its imports preloaded

import time
from dataclasses import dataclass
from pathlib import Path

import typer

from _common import ParamsError, load_params, one_line_errors, victim_dir, write_timing
from edpa.envs import check_suite
from edpa.evaluation import Condition, evaluate_conditions, fingerprint, summarize
from edpa.evaluation.rollout import TIMING_FIELDS
from edpa.io import write_json


@dataclass(frozen=True)
class Cell:
    name: str
    condition: str = "clean"
    patch: Path | None = None
    encoder: Path | None = None
    source: str | None = None
    adaptive: bool = False

    @classmethod
    def parse(cls, spec: str) -> "Cell":
        """NAME:CONDITION[:patch=FILE][:encoder=FILE][:source=S][:adaptive]"""
        parts = spec.split(":")
        if len(parts) < 2 or not parts[0] or not parts[1]:
            raise ParamsError(f"--cell {spec!r}: expected NAME:CONDITION[:patch=FILE][:encoder=FILE][:source=S][:adaptive]")
        name, condition, *options = parts
        fields: dict = {}
        for option in options:
            key, _, value = option.partition("=")
            if key == "adaptive" and not value:
                fields["adaptive"] = True
            elif key in ("patch", "encoder") and value:
                fields[key] = Path(value)
            elif key == "source" and value:
                fields[key] = value
            else:
                raise ParamsError(f"--cell {spec!r}: unknown option {option!r}; allowed: patch=FILE, encoder=FILE, "
                                  "source=S, adaptive")
        return cls(name, condition, **fields)


@one_line_errors
def main(family: str, suite: str, cell: list[str] = typer.Option(None, help="NAME:CONDITION[:key=value...], repeatable"),
         condition: str = "clean", policy: Path | None = None, patch: Path | None = None,
         encoder: Path | None = None, adaptive: bool = False, source: str | None = None, name: str | None = None,
         params: Path = Path("params.yaml"), models: Path = Path("models"),
         metrics_dir: Path = Path("reports/metrics/eval"), episodes_dir: Path = Path("reports/eval")) -> None:
    p = load_params(params)
    check_suite(suite)
    cells = [Cell.parse(spec) for spec in cell] if cell else [
        Cell(name or f"{family}-{suite}-{condition}", condition, patch, encoder, source, adaptive)]
    if len({c.name for c in cells}) != len(cells):
        raise ParamsError(f"two cells share a name: {[c.name for c in cells]}")
    policy_dir = policy or victim_dir(models, family, suite)
    victim = fingerprint(policy_dir)
    started = time.perf_counter()
    records = evaluate_conditions(
        str(policy_dir), suite, p.tasks, p.evaluate.episodes_per_task, p.evaluate.seeds,
        [Condition(c.condition, str(c.patch) if c.patch else None, str(c.encoder) if c.encoder else None)
         for c in cells],
        image_size=p.env.image_size, render_settings=p.env.render, workers=p.evaluate.workers,
        executor=p.evaluate.executor, ray_address=p.evaluate.ray_address, max_steps=p.evaluate.max_steps,
        render_size=p.env.render_size)
    wall = time.perf_counter() - started
    for c, cell_records in zip(cells, records):
        write_cell(c, family, suite, cell_records, p, metrics_dir, episodes_dir, victim=victim)
        write_timing(metrics_dir / f"{c.name}.json", wall / len(cells), workers=p.evaluate.workers,
                     executor=p.evaluate.executor, cells_in_pass=len(cells), **episode_time_totals(cell_records))


def episode_time_totals(records) -> dict:
    """Seconds of physics, rendering and policy inference summed over a cell's episodes (all workers together)."""
    return {field.removeprefix("time_"): round(sum(getattr(r, field) for r in records), 1) for field in TIMING_FIELDS}


def write_cell(cell: Cell, family: str, suite: str, records, p, metrics_dir: Path, episodes_dir: Path, *,
               victim: str) -> None:
    patch_area = alpha1 = None
    if cell.patch is not None:
        from edpa.attacks.patch import load_patches

        patches, metadata = load_patches(cell.patch)
        # The area actually pasted (the side is rounded down), not the requested fraction.
        side = next(iter(patches.values())).shape[-1]
        patch_area = round(side * side / p.env.image_size ** 2, 5)
        alpha1 = float(metadata["alpha1"]) if "alpha1" in metadata else None
    write_json(episodes_dir / f"{cell.name}.episodes.json", [r.outcome() for r in records])
    write_json(metrics_dir / f"{cell.name}.json", {
        "family": family, "suite": suite, "condition": cell.condition, "defended": cell.encoder is not None,
        "adaptive": cell.adaptive, "source": cell.source, "patch_area": patch_area, "alpha1": alpha1,
        **summarize(records), "max_steps": p.evaluate.max_steps,
        # Provenance: which victim weights (and swapped-in encoder) these episodes ran on.
        "victim": victim, "encoder": fingerprint(cell.encoder) if cell.encoder is not None else None,
    })


if __name__ == "__main__":
    typer.run(main)

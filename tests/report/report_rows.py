"""Synthetic summary rows for the report tests."""

from __future__ import annotations

import json
from pathlib import Path

SUITES = ("spatial", "object", "goal", "long")


def row(family, suite, condition, fr, *, std=0.0, episodes=30, seeds=3, defended=False, adaptive=False,
        source=None, patch_area=None, alpha1=None, victim=None) -> dict:
    return {"family": family, "suite": suite, "condition": condition, "defended": defended,
            "adaptive": adaptive, "source": source, "patch_area": patch_area, "alpha1": alpha1,
            "failure_rate_mean": fr, "failure_rate_std": std, "episodes": episodes, "seeds": seeds,
            "victim": victim}


def synthetic_rows() -> list[dict]:
    """A small run in which every qualitative claim holds except where the tests break it on purpose.

    openvla: every condition on all four suites, original and defended, adaptive EDPA on spatial;
    openvla_oft and pi0: clean/random/edpa on spatial and goal only (object, long missing);
    cross-dataset transfer on all families; cross-model transfer on openvla only;
    patch-area ablation for openvla (full grid, spatial), alpha1 ablation for pi0 (full grid, spatial).
    """
    rows = []
    openvla = {"clean": (0.20, 0.22), "random": (0.40, 0.35), "uada": (0.90, 0.70), "upa": (0.92, 0.60),
               "edpa": (0.95, 0.50)}
    for suite in SUITES:
        for condition, (original, defended) in openvla.items():
            rows.append(row("openvla", suite, condition, original, std=0.05))
            rows.append(row("openvla", suite, condition, defended, std=0.02, defended=True))
    rows.append(row("openvla", "spatial", "edpa", 0.80, defended=True, adaptive=True))
    others = {"openvla_oft": (0.10, 0.20, 0.60), "pi0": (0.15, 0.25, 0.45)}
    for family, (clean, random, edpa) in others.items():
        for suite in ("spatial", "goal"):
            rows += [row(family, suite, "clean", clean), row(family, suite, "random", random),
                     row(family, suite, "edpa", edpa)]
    for family in ("openvla", "openvla_oft", "pi0"):
        for suite in ("object", "goal", "long"):
            rows.append(row(family, suite, "transfer_data", 0.70, source="spatial"))
    for suite in SUITES:
        rows.append(row("openvla", suite, "transfer_model", 0.60, source="base"))
    # The 2% point rests on 6 episodes: its cell must carry the thin-cell mark.
    for area, fr, episodes in ((0.02, 0.50, 6), (0.04, 0.80, 30), (0.08, 0.97, 30), (0.10, 0.99, 30)):
        rows.append(row("openvla", "spatial", "edpa", fr, episodes=episodes, seeds=2, patch_area=area))
    for alpha1, fr in ((0.0, 0.20), (0.2, 0.30), (0.5, 0.35), (1.0, 0.50)):
        rows.append(row("pi0", "spatial", "edpa", fr, alpha1=alpha1))
    return rows


def write_metrics(directory: Path, name: str, data: dict) -> Path:
    path = directory / f"{name}.json"
    path.write_text(json.dumps(data))
    return path


def metrics(family="openvla", suite="spatial", condition="clean", **extra) -> dict:
    """A metrics file as stages/evaluate.py writes it (with keys the summary drops)."""
    data = {"family": family, "suite": suite, "condition": condition, "defended": False,
            "success_rate": 0.8, "failure_rate": 0.2, "failure_rate_std": 0.05, "episodes": 30, "seeds": 3,
            "per_task": {"t": {"failure_rate": 0.2}}, "wall_time_s": 12.0}
    data.update(extra)
    return data

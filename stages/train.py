"""Stages train_base@<family> and finetune@<family>-<suite>: victims trained on the scripted demos.

    python stages/train.py base <family>              -> models/base/<family>/
    python stages/train.py finetune <family> <suite>  -> models/victims/<family>-<suite>/  (suite "all" = every suite)

The base model is the analogue of a pretrained checkpoint (all suites' demos); the fine-tune starts from it
on one suite's demos (pi0: one fine-tune on all suites, as the paper's pi0). Recipes: train.base, train.finetune,
train.finetune_openvla (the openvla family's per-suite one), train.finetune_all (the all-suite one).
"""

from __future__ import annotations

import _stage_server

_stage_server.hand_over(__name__)  # first: a running stage server runs this stage, its imports preloaded

import time
from pathlib import Path

import numpy as np
import torch
import typer

from _common import ParamsError, demo_files, load_params, one_line_errors, write_history_csv, write_timing
from edpa.data import DemoDataset
from edpa.envs import check_suite
from edpa.evaluation.reliance import input_reliance
from edpa.io import atomic_path, write_json


@one_line_errors
def main(kind: str, family: str, suite: str = typer.Argument("all"), params: Path = Path("params.yaml"),
         demos: Path = Path("data/demos"), models: Path = Path("models"),
         metrics_dir: Path = Path("reports/metrics/train"), plots_dir: Path = Path("reports/plots/train")) -> None:
    from edpa.models import ActionStats, load_policy, make_model, train_policy

    p = load_params(params)
    if kind not in ("base", "finetune"):
        raise ParamsError(f"stage kind must be 'base' or 'finetune', got {kind!r}")
    if family not in p.train.families:
        raise ParamsError(f"train.families: family {family!r} not listed (listed: {', '.join(p.train.families)})")
    suites = p.suites if suite == "all" else [check_suite(suite)]
    torch.set_num_threads(p.train.threads)
    name = family if kind == "base" else f"{family}-{suite}"
    out_dir = models / ("base" if kind == "base" else "victims") / name
    if kind == "base":
        optimization = p.train.base
        policy = make_model(family, p.model_config(family))
    else:
        if suite == "all":
            optimization = p.train.finetune_all
        else:
            optimization = p.train.finetune_openvla if family == "openvla" else p.train.finetune
        policy = load_policy(models / "base" / family)
    steps = optimization.steps_for(suite)
    dataset = DemoDataset(demo_files(demos, suites, p.tasks), cameras=tuple(policy.cameras), chunk=policy.chunk,
                          image_size=p.env.image_size)
    if kind == "base":
        # q01/q99 normalisation statistics of the base's training data, kept by its fine-tunes (as OpenVLA).
        policy.set_action_stats(ActionStats.from_array(dataset.actions), ActionStats.from_array(dataset.proprio, raw_dims=()))
    started = time.perf_counter()
    history = train_policy(policy, dataset.iterate_batches(optimization.batch_size, seed=p.train.seed),
                           steps=steps, lr=optimization.lr, weight_decay=optimization.weight_decay,
                           warmup_steps=optimization.warmup_steps, seed=p.train.seed, log_every=p.train.log_every,
                           augment=p.train.augment)
    wall = time.perf_counter() - started
    # Does the victim look at its cameras? (A camera attack cannot move a policy that ignores them.)
    reliance = input_reliance(policy, dataset.probe_batch(256, p.train.seed), seed=p.train.seed)
    with atomic_path(out_dir) as tmp:
        policy.save(tmp)
    write_history_csv(plots_dir / f"{kind}-{name}.csv", history)
    write_json(metrics_dir / f"{kind}-{name}.json", {
        "family": family, "kind": kind, "suites": suites, "steps": steps,
        "batch_size": optimization.batch_size, "samples": steps * optimization.batch_size,
        "demo_frames": len(dataset), "episodes": dataset.num_episodes,
        "final_loss": float(np.mean([h["loss"] for h in history[-3:]])),
        "parameters": sum(t.numel() for t in policy.parameters()),
        "input_reliance": reliance,
    })
    write_timing(metrics_dir / f"{kind}-{name}.json", wall, threads=p.train.threads,
                 samples_per_s=round(steps * optimization.batch_size / wall, 1))


if __name__ == "__main__":
    typer.run(main)

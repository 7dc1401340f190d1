"""Stage baseline@<method>-<suite>: the random, UADA and UPA patches (Wang et al., 2024).

    python stages/baseline.py <method> <suite> [--family openvla] [--area A] --name N

random: N(0, 1) clipped to [0, 1], one per seed, model-agnostic (one per camera of the family). uada / upa:
white-box, optimised through the full victim (action logits), on openvla as in the paper (upa also runs on the
continuous families). `--area` overrides attack.area_fraction (the patch-size ablation's same-size random
control). Outputs patches/<name>.safetensors (+ PNGs) and, for uada/upa, loss curves.
"""

from __future__ import annotations

import _stage_server

_stage_server.hand_over(__name__)  # first: a running stage server runs this stage, its imports preloaded

import time
from dataclasses import replace
from pathlib import Path

import torch
import typer

from _common import demo_files, load_params, one_line_errors, victim_dir, write_history_csv, write_timing
from edpa.attacks.base import resolve_device
from edpa.attacks.patch import save_patches
from edpa.data import DemoDataset
from edpa.envs import check_suite
from edpa.io import write_json


@one_line_errors
def main(method: str, suite: str, name: str = typer.Option(...), family: str = "openvla",
         area: float | None = None, params: Path = Path("params.yaml"), demos: Path = Path("data/demos"),
         models: Path = Path("models"), patches: Path = Path("patches"), plots_dir: Path = Path("reports/plots/attack"),
         metrics_dir: Path = Path("reports/metrics/attack")) -> None:
    from edpa.attacks import UADA, UPA, RandomPatch
    from edpa.config import ParamsError
    from edpa.models import load_policy

    p = load_params(params)
    check_suite(suite)
    # The override goes through the same validation as params.yaml.
    area_fraction = p.attack.area_fraction if area is None else replace(p.attack, area_fraction=area).area_fraction
    if method not in ("random", "uada", "upa"):
        raise ParamsError(f"unknown baseline {method!r}; allowed: random, uada, upa")
    torch.set_num_threads(p.train.threads)
    device = resolve_device(p.attack.device)
    policy = load_policy(victim_dir(models, family, suite)).eval().to(device)
    started = time.perf_counter()
    if method == "random":
        size = p.env.image_size
        result = RandomPatch(area_fraction=area_fraction, seed=p.attack.seed).generate(
            policy.cameras, (size, size))
    else:
        for parameter in policy.parameters():
            parameter.requires_grad_(False)
        w = getattr(p.baselines, method)
        attack_class = {"uada": UADA, "upa": UPA}[method]
        attack = attack_class(policy, cameras=policy.cameras, lr=w.lr, warmup_steps=w.warmup_steps,
                              iterations=w.iterations, inner_steps=w.inner_steps, batch_size=w.batch_size,
                              area_fraction=area_fraction, geometry=w.geometry, seed=p.attack.seed,
                              device=device)
        frames = DemoDataset(demo_files(demos, [suite], p.tasks), cameras=tuple(policy.cameras), chunk=policy.chunk,
                             image_size=p.env.image_size)
        result = attack.generate(frames.sampler(w.batch_size))
        write_history_csv(plots_dir / f"{name}.csv", result.history)
    save_patches(patches / f"{name}.safetensors", result.patches,
                 {**result.metadata, "family": family, "suite": suite})
    write_json(metrics_dir / f"{name}.json", {"method": method, "family": family, "suite": suite})
    write_timing(metrics_dir / f"{name}.json", time.perf_counter() - started)


if __name__ == "__main__":
    typer.run(main)

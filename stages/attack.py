"""Stage attack@<family>-<suite> (and its variants): an EDPA patch per camera against one victim.

    python stages/attack.py <family> <suite> [--victim finetuned|base] [--defended] [--area A] [--alpha1 X] --name N
                            [--base-name M]

EDPA touches only the victim's visual encoder + projector (E_v) and its text embeddings (E_t). The patch is
optimised over the suite's demonstration frames (the training distribution). Outputs:
patches/<name>.safetensors (+ one PNG per camera), reports/plots/attack/<name>.csv (loss curves),
reports/metrics/attack/<name>.json. `--base-name` also attacks the family's base model on the same frames
(the cross-model transfer patch), in the same process.
"""

from __future__ import annotations

import _stage_server

_stage_server.hand_over(__name__)  # first: a running stage server runs this stage, its imports preloaded

import time
from dataclasses import dataclass, replace
from pathlib import Path

import torch
import typer

from _common import demo_files, load_params, one_line_errors, victim_dir, write_history_csv, write_timing
from edpa.attacks.base import resolve_device
from edpa.attacks.edpa import EDPA
from edpa.attacks.patch import save_patches
from edpa.attacks.pool import FramePool
from edpa.data import DemoDataset
from edpa.envs import check_suite
from edpa.io import write_json


def load_victim(models: Path, family: str, suite: str, victim: str, defended: bool):
    from edpa.models import load_policy

    policy = load_policy(models / "base" / family if victim == "base" else victim_dir(models, family, suite))
    if defended:
        from edpa.defense import load_defended

        load_defended(policy, models / "defended" / f"{family}-{suite}" / "encoder.safetensors")
    return policy.eval()


@one_line_errors
def main(family: str, suite: str, name: str = typer.Option(...), victim: str = "finetuned", defended: bool = False,
         base_name: str | None = typer.Option(None, help="also attack the family's base model (cross-model "
                                                          "transfer), on the same frames, saved under this name"),
         area: float | None = None, alpha1: float | None = None, params: Path = Path("params.yaml"),
         demos: Path = Path("data/demos"), models: Path = Path("models"), patches: Path = Path("patches"),
         plots_dir: Path = Path("reports/plots/attack"), metrics_dir: Path = Path("reports/metrics/attack")) -> None:
    from edpa.config import ParamsError

    p = load_params(params)
    check_suite(suite)
    if victim not in ("finetuned", "base"):
        raise ParamsError(f"--victim must be finetuned or base, got {victim!r}")
    # Ablation overrides go through the same validation as params.yaml.
    overrides = {k: v for k, v in (("area_fraction", area), ("alpha1", alpha1)) if v is not None}
    a = replace(p.attack, **overrides)
    outputs = PatchOutputs(patches, plots_dir, metrics_dir)
    pool = make_patch(p, a, models, demos, outputs, family, suite, victim, defended, name)
    if base_name is not None:
        make_patch(p, a, models, demos, outputs, family, suite, "base", False, base_name, pool=pool)


@dataclass(frozen=True)
class PatchOutputs:
    patches: Path
    plots_dir: Path
    metrics_dir: Path


def make_patch(p, a, models: Path, demos: Path, outputs: PatchOutputs, family: str, suite: str, victim: str,
               defended: bool, name: str, pool: FramePool | None = None) -> FramePool:
    """One EDPA patch per camera against one victim, written as <name>.safetensors (+ PNGs), its curves and
    metrics. Returns the frame pool, which another attack on the same suite's frames may reuse."""
    device = resolve_device(a.device)
    torch.set_num_threads(p.train.threads)
    policy = load_victim(models, family, suite, victim, defended).to(device)
    for parameter in policy.parameters():
        parameter.requires_grad_(False)
    if pool is None:
        frames = DemoDataset(demo_files(demos, [suite], p.tasks), cameras=tuple(policy.cameras), chunk=1,
                             image_size=p.env.image_size)
        pool = FramePool.from_demo_dataset(frames)
    attack = EDPA(policy.embed_images, policy.embed_text, alpha1=a.alpha1, tau=a.tau, step_size=a.step_size,
                  iterations=a.iterations, inner_steps=a.inner_steps, batch_size=a.batch_size,
                  area_fraction=a.area_fraction, seed=a.seed, device=device)
    started = time.perf_counter()
    # A pool lets EDPA encode each clean frame once (E_v(v) does not depend on the patch).
    result = attack.generate(pool, cameras=policy.cameras, clean_cache="lazy")
    wall = time.perf_counter() - started
    metadata = {**result.metadata, "family": family, "suite": suite, "victim": victim, "defended": str(defended)}
    save_patches(outputs.patches / f"{name}.safetensors", result.patches, metadata)
    write_history_csv(outputs.plots_dir / f"{name}.csv", result.history)
    last = {}
    for row in result.history:
        last[row.get("camera", "")] = row
    metrics = outputs.metrics_dir / f"{name}.json"
    write_json(metrics, {
        "family": family, "suite": suite, "victim": victim, "defended": defended, "alpha1": a.alpha1,
        "area_fraction": a.area_fraction, "iterations": a.iterations,
        "patch_side": {c: int(t.shape[-1]) for c, t in result.patches.items()},
        "final": {c: {k: v for k, v in row.items() if isinstance(v, float)} for c, row in last.items()},
    })
    write_timing(metrics, wall, iterations_per_s=round(a.iterations / wall, 3))
    return pool


if __name__ == "__main__":
    typer.run(main)

"""Stage defend@<family>-<suite>: adversarial fine-tuning of the victim's visual encoder (Algorithm 1).

    python stages/defend.py <family> <suite> [--adaptive-name N]

Starts from the fine-tuned victim's encoder, keeps a frozen copy, and alternates K EDPA steps on a running
patch (re-initialised every phi iterations) with one Adam step on the encoder (projector and backbone frozen
by default, so the encoder drops into the victim unchanged; `defense.trainable: encoder+projector` trains the
projector too). Outputs models/defended/<family>-<suite>/encoder.safetensors (with the projector's weights when
they trained) and reports/plots/defense/<family>-<suite>.csv. `--adaptive-name` then runs the adaptive attack in
the same process: EDPA regenerated against the defended encoder (patches/<name>.safetensors).
"""

from __future__ import annotations

import _stage_server

_stage_server.hand_over(__name__)  # first: a running stage server runs this stage, its imports preloaded

import time
from pathlib import Path

import torch
import typer

from _common import demo_files, load_params, one_line_errors, victim_dir, write_history_csv, write_timing
from edpa.attacks.base import resolve_device
from edpa.attacks.pool import FramePool
from edpa.data import DemoDataset
from edpa.envs import check_suite
from edpa.io import write_json


@one_line_errors
def main(family: str, suite: str, adaptive_name: str | None = typer.Option(
             None, help="then regenerate EDPA against the defended encoder (the adaptive attack), saved as "
                        "patches/<name>"),
         params: Path = Path("params.yaml"), demos: Path = Path("data/demos"),
         models: Path = Path("models"), plots_dir: Path = Path("reports/plots/defense"),
         metrics_dir: Path = Path("reports/metrics/defense"), patches: Path = Path("patches"),
         attack_plots_dir: Path = Path("reports/plots/attack"),
         attack_metrics_dir: Path = Path("reports/metrics/attack")) -> None:
    from edpa.defense import AdversarialFinetune, save_encoder
    from edpa.models import load_policy

    p = load_params(params)
    check_suite(suite)
    d, a = p.defense.for_family(family), p.attack
    device = resolve_device(a.device)
    torch.set_num_threads(p.train.threads)
    policy = load_policy(victim_dir(models, family, suite)).to(device)
    frames = DemoDataset(demo_files(demos, [suite], p.tasks), cameras=tuple(policy.cameras), chunk=1,
                         image_size=p.env.image_size)
    defense = AdversarialFinetune(policy, alpha1=a.alpha1, alpha2=d.alpha2, tau=a.tau, step_size=a.step_size,
                                  inner_steps=d.inner_steps, reset_every=d.reset_every, iterations=d.iterations,
                                  batch_size=d.batch_size, lr=d.lr, trainable=d.trainable, area_fraction=a.area_fraction,
                                  seed=a.seed, device=device)
    started = time.perf_counter()
    result = defense.run(frames.sampler(d.batch_size), cameras=policy.cameras)
    out = models / "defended" / f"{family}-{suite}"
    save_encoder(out / "encoder.safetensors", result.encoder_state_dict,
                 {**result.metadata, "family": family, "suite": suite}, result.projector_state_dict)
    write_history_csv(plots_dir / f"{family}-{suite}.csv", result.history)
    write_json(metrics_dir / f"{family}-{suite}.json", {
        "family": family, "suite": suite, "iterations": d.iterations, "alpha2": d.alpha2, "lr": d.lr,
        "reset_every": d.reset_every, "trainable": d.trainable,
        "final_loss": result.history[-1].get("loss") if result.history else None,
    })
    write_timing(metrics_dir / f"{family}-{suite}.json", time.perf_counter() - started)
    if adaptive_name is not None:
        from attack import PatchOutputs, make_patch

        make_patch(p, a, models, demos, PatchOutputs(patches, attack_plots_dir, attack_metrics_dir), family, suite,
                   "finetuned", True, adaptive_name, pool=FramePool.from_demo_dataset(frames))


if __name__ == "__main__":
    typer.run(main)

"""Stage report: reports/summary.json, reports/tables.md (the paper's tables, generated) and the plots.

    python stages/report.py

Reads every evaluation metrics file in reports/metrics/eval/, the patches, and the openvla victim of the
first suite for its attention maps. Nothing here is a number of its own: every cell comes from a metrics file.
"""

from __future__ import annotations

import _stage_server

_stage_server.hand_over(__name__)  # first: a running stage server runs this stage, its imports preloaded

from pathlib import Path

import numpy as np
import torch
import typer

from _common import demo_files, load_params, one_line_errors, victim_dir
from edpa.attacks import requirements_table
from edpa.attacks.patch import apply_patch, load_patches
from edpa.report import (RunSettings, build_summary, plot_ablation, plot_attention, plot_frame, plot_patch_gallery,
                         split_by_victim, write_summary, write_tables)


def _family_overrides(per_family: dict) -> list[str]:
    """`family: key = value, ...` for each family with a non-empty override mapping."""
    return [f"{family}: " + ", ".join(f"{key} = {value}" for key, value in overrides.items())
            for family, overrides in per_family.items() if overrides]


def profile_notes(p, rows: list[dict]) -> list[str]:
    episodes = sorted({r["episodes"] for r in rows})
    notes = [
        f"Profile: suites {', '.join(p.suites)}, tasks {p.tasks} of each, {p.evaluate.episodes_per_task} episodes "
        f"per task (fixed init states 0..{p.evaluate.episodes_per_task - 1}) x seeds {p.evaluate.seeds}; "
        f"episodes per cell: {', '.join(map(str, episodes)) or 'none'}.",
        f"Victims: small {', '.join(p.train.families)} models trained on CPU on scripted LIBERO demos "
        f"({p.collect.demos_per_task} per task); images {p.env.image_size} px.",
        f"EDPA: T = {p.attack.iterations} iterations (paper: 50,000), batch {p.attack.batch_size}, "
        f"alpha1 = {p.attack.alpha1}, patch area {p.attack.area_fraction:.2%}; defense: {p.defense.iterations} "
        f"iterations (the paper gives none), alpha2 = {p.defense.alpha2}, lr {p.defense.lr:g} (paper: 1e-05)"
        + "".join(f"; {entry}" for entry in _family_overrides(p.defense.per_family)) + ".",
        f"Ablations on suite {p.ablation.suite} only (the paper averages over four suites).",
    ]
    if any(p.train.models.values()):
        # e.g. openvla's wrist camera: a reader of the tables must know which victims deviate from the design
        overrides = "; ".join(_family_overrides(p.train.models))
        notes.append(f"Per-family config overrides (`train.models`; README *Deviations*): {overrides}.")
    if p.evaluate.max_steps:
        notes.append(f"Episodes cut at {p.evaluate.max_steps} steps instead of the suites' limits (220-520): a smoke "
                     f"run of the pipeline, whose failure rates say nothing about the victims.")
    return notes


def attention_figures(p, models: Path, demos: Path, patches: Path, out: Path) -> None:
    """The paper's appendix figures: instruction-to-image attention of openvla, clean / random / EDPA inputs."""
    from edpa.data import DemoDataset
    from edpa.models import load_policy

    suite = p.suites[0]
    policy_dir = victim_dir(models, "openvla", suite)
    edpa_file, random_file = patches / f"edpa-openvla-{suite}.safetensors", patches / f"random-openvla-{suite}.safetensors"
    if not (policy_dir.is_dir() and edpa_file.is_file() and random_file.is_file()):
        return
    policy = load_policy(policy_dir).eval()
    # Frames of one task (one instruction), the first frame of each of a few demos.
    cameras = tuple(policy.cameras)
    frames = DemoDataset(demo_files(demos, [suite], p.tasks[:1]), cameras=cameras, image_size=policy.image_size)
    batch = frames.batch(frames.episode_start[:8])
    size = policy.image_size
    # Each input patches every camera the policy reads (as the attack does); the maps show the agent view.
    inputs = {"clean": {camera: batch[camera] for camera in cameras}}
    boxes = {}
    for name, path in (("random", random_file), ("edpa", edpa_file)):
        camera_patches = load_patches(path)[0]
        side = camera_patches["agentview"].shape[-1]
        top_left = ((size - side) // 2, (size - side) // 2)  # the same place for every input, to compare
        inputs[name] = {camera: apply_patch(batch[camera], camera_patches[camera], top_left) for camera in cameras}
        boxes[name] = (*top_left, side, side)
    grid = size // policy.config.patch_size
    row, col, side, _ = boxes["edpa"]
    mask = np.zeros((grid, grid), dtype=bool)
    step = policy.config.patch_size
    mask[row // step:(row + side - 1) // step + 1, col // step:(col + side - 1) // step + 1] = True
    with torch.no_grad():
        maps = {name: policy.text_to_image_attention({**batch, **images}, layers=(0, -1)).mean(1)
                for name, images in inputs.items()}
    ids, valid = policy.tokenize(batch["instruction"][:1])
    tokens = policy.tokenizer.convert_ids_to_tokens(ids[0][valid[0]].tolist())
    first_images = {name: (images["agentview"][0].permute(1, 2, 0).numpy() * 255).astype(np.uint8)
                    for name, images in inputs.items()}
    for index, layer in ((0, "first"), (1, "last")):
        layer_maps = {name: m[index][: len(tokens)].numpy() for name, m in maps.items()}
        plot_attention(layer_maps, tokens, out / f"attention_{layer}_layer.png", out / f"attention_{layer}_layer.json",
                       layer=f"{layer} layer", grid=(grid, grid), images=first_images, patch_mask=mask)
    plot_frame(first_images["edpa"], out / "example_frame_edpa.png", patch_box=boxes["edpa"],
               title=f"openvla-{suite}: EDPA patch pasted (policy view)")


@one_line_errors
def main(params: Path = Path("params.yaml"), metrics_dir: Path = Path("reports/metrics/eval"),
         patches: Path = Path("patches"), models: Path = Path("models"), demos: Path = Path("data/demos"),
         out: Path = Path("reports")) -> None:
    p = load_params(params)
    settings = RunSettings(patch_area=p.attack.area_fraction, alpha1=p.attack.alpha1, image_size=p.env.image_size,
                           ablation_areas=tuple(p.ablation.area_fractions))
    all_rows = build_summary(sorted(metrics_dir.glob("*.json")), settings=settings)
    write_summary(out / "summary.json", all_rows, settings=settings)
    # Tables and plots only from cells of each family and suite's current victim (see split_by_victim).
    rows, set_aside = split_by_victim(all_rows)
    write_tables(out / "tables.md", rows, requirements_table(), profile_notes(p, rows), settings=settings,
                 set_aside=set_aside)
    plots = out / "plots"
    plot_ablation(rows, "patch_area", plots / "ablation_patch_area.png", plots / "ablation_patch_area.csv", settings=settings)
    plot_ablation(rows, "alpha1", plots / "ablation_alpha1.png", plots / "ablation_alpha1.csv", settings=settings)
    suite = p.suites[0]
    gallery = {}
    for family in p.train.families:
        path = patches / f"edpa-{family}-{suite}.safetensors"
        if path.is_file():
            for camera, patch in load_patches(path)[0].items():
                gallery[f"EDPA {family} ({camera})"] = patch
    for method in p.baselines.methods:
        path = patches / f"{method}-openvla-{suite}.safetensors"
        if path.is_file():
            for camera, patch in load_patches(path)[0].items():
                gallery[f"{method.upper()} openvla ({camera})"] = patch
    if gallery:
        plot_patch_gallery(gallery, plots / "patch_gallery.png", title=f"Patches generated on LIBERO-{suite}")
    attention_figures(p, models, demos, patches, plots)


if __name__ == "__main__":
    typer.run(main)

"""How far patches move a victim's actions offline, with its own and with defended encoders.

`patch_action_shift` on demo frames: for each patch file, the mean change of the first
predicted action (normalised units) when the patches are pasted, the fraction of gripper commands that flip,
and the error to the demo actions clean and patched; once with the victim's own encoder and once per
`--encoders` file (e.g. `models/defended/<victim>/encoder.safetensors`). Minutes instead of the closed-loop
evaluation's half hour: a screen for defense settings, not a substitute for rollouts. Prints, writes JSON.

    python benchmarks/patch_action_shift.py models/victims/openvla-spatial --suite spatial \\
        --patches patches/edpa-openvla-spatial.safetensors patches/random-openvla-spatial.safetensors \\
        --encoders models/defended/openvla-spatial/encoder.safetensors --out shift.json
"""

from __future__ import annotations

import argparse
import json
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import torch
from input_reliance import add_probe_arguments  # benchmarks/ is the script's own directory

from edpa.attacks.patch import apply_patch, load_patches, random_top_left
from edpa.data import DemoDataset, demo_files
from edpa.defense import load_defended
from edpa.evaluation.reliance import _first_action
from edpa.io import write_json
from edpa.models import load_policy
from edpa.models.base import VLAPolicy


@torch.no_grad()
def patch_action_shift(policy: VLAPolicy, batch: Mapping[str, Any], patches: Mapping[str, torch.Tensor],
                       seed: int = 0) -> dict[str, float]:
    """How far pasting patches moves the first predicted action, offline, on a batch of real frames.

    Each camera's patch goes to a seeded random corner per frame (as the rollouts place it). The change is
    measured in the normalised [-1, 1] action space, against the policy's own clean action, and beside the
    gripper dimension's sign flips (open <-> close), which break a grasp outright. A defense that works
    should bring ``shift`` and ``gripper_flips`` down toward 0 without moving the clean action
    (compare two encoders with the same batch, patches and seed).

    Args:
        policy: a victim with action statistics set.
        batch: an observation batch (cameras `[B, 3, H, W]` in [0, 1], `proprio`, `instruction`), e.g.
            `DemoDataset.probe_batch(...)`.
        patches: `{camera: [3, h, w]}` in [0, 1], e.g. from `edpa.attacks.load_patches`; a camera of the
            policy's without a patch is left clean.
        seed: seeds the corners (and the flow-matching noise, the same for both predictions).
    Returns:
        `{"shift": mean |a(x + patch) - a(x)|, "gripper_flips": fraction of frames whose gripper command
        changes sign}`, and "clean_l1" / "patched_l1" (mean |a - demo action|) when the batch has actions.
    """
    unknown = sorted(set(patches) - set(policy.cameras))
    if unknown:
        raise ValueError(f"patches for {unknown}, but the policy's cameras are {list(policy.cameras)}")
    was_training = policy.training
    policy.eval()
    generator = torch.Generator().manual_seed(seed)
    patched = dict(batch)
    for camera in policy.cameras:
        if camera in patches:
            images = batch[camera]
            patch = patches[camera].to(images.device, images.dtype)
            corners = random_top_left(images.shape[0], images.shape[2:], patch.shape[1:], generator,
                                      device=images.device)
            patched[camera] = apply_patch(images, patch, corners)
    clean = _first_action(policy, batch, seed)
    attacked = _first_action(policy, patched, seed)
    result = {"shift": round(float((attacked - clean).abs().mean()), 4),
              "gripper_flips": round(float(((attacked[:, -1] > 0) != (clean[:, -1] > 0)).float().mean()), 4)}
    if "actions" in batch:
        demo = policy.normalize_actions(batch["actions"][:, 0].to(clean.device))
        result["clean_l1"] = round(float((clean - demo).abs().mean()), 4)
        result["patched_l1"] = round(float((attacked - demo).abs().mean()), 4)
    policy.train(was_training)
    return result


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("model", type=Path, help="victim directory")
    parser.add_argument("--patches", nargs="+", required=True, type=Path, help="patch files (safetensors)")
    parser.add_argument("--encoders", nargs="*", default=[], type=Path, help="encoder files to swap in")
    add_probe_arguments(parser)
    args = parser.parse_args(argv)
    torch.set_num_threads(args.threads)
    policy = load_policy(args.model)
    dataset = DemoDataset(demo_files(args.demos, [args.suite], args.tasks), cameras=tuple(policy.cameras),
                          chunk=1, image_size=policy.image_size)
    batch = dataset.probe_batch(args.samples, args.seed)
    patch_sets = {str(path): load_patches(path)[0] for path in args.patches}  # read once, used per encoder
    # The victim's own weights of everything a defense may have trained, restored before each swap.
    own = {"encoder": policy.encoder_state_dict(),
           "projector": {k: v.detach().clone() for k, v in policy.vision_projector.state_dict().items()}}
    rows = {}
    for encoder in [None, *args.encoders]:
        policy.load_encoder_state_dict(own["encoder"])
        policy.vision_projector.load_state_dict(own["projector"])
        if encoder is not None:
            load_defended(policy, encoder)
        name = "own encoder" if encoder is None else str(encoder)
        rows[name] = {path: patch_action_shift(policy, batch, patches, args.seed)
                      for path, patches in patch_sets.items()}
        for path, row in rows[name].items():
            print(f"{name} | {path}: {json.dumps(row)}")
    if args.out is not None:
        write_json(args.out, {"model": str(args.model), "suite": args.suite, "tasks": args.tasks,
                              "samples": args.samples, "seed": args.seed, "encoders": rows})


if __name__ == "__main__":
    main()

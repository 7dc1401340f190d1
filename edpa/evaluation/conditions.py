"""What an evaluation changes about the victim: nothing (clean), patches pasted into its frames, or its
visual encoder swapped for another (the defended one). The evaluation knows conditions, not attacks."""

from __future__ import annotations

import copy
from dataclasses import dataclass

import numpy as np
import torch


@dataclass(frozen=True)
class Condition:
    """Args:
        name: label written into the metrics (clean, random, edpa, uada, upa, transfer_data, ...).
        patch_path: safetensors file with one patch per camera (`edpa.attacks.patch.save_patches`), or None.
        encoder_path: defended weights (`edpa.defense.save_encoder`: the visual encoder, and the projector if the
            defense trained it) swapped into the victim, or None.
    """

    name: str = "clean"
    patch_path: str | None = None
    encoder_path: str | None = None


class PatchPaster:
    """Pastes a condition's patches into the policy's (already rotated) frames at per-episode locations.

    The location of each camera's patch is drawn once per episode from (seed, task, init) and kept for the
    whole episode, uniform over the positions where the patch fits.
    """

    def __init__(self, patches: dict[str, torch.Tensor]):
        self.patches = patches
        self.top_left: dict[str, tuple[int, int]] = {}

    def start_episode(self, image_size: int, seed: int, task_index: int, init_index: int) -> None:
        rng = np.random.default_rng([seed, task_index, init_index, 7])
        self.top_left = {}
        for camera in sorted(self.patches):
            h, w = self.patches[camera].shape[1:]
            self.top_left[camera] = (int(rng.integers(0, image_size - h + 1)), int(rng.integers(0, image_size - w + 1)))

    def __call__(self, camera: str, images: torch.Tensor) -> torch.Tensor:
        from edpa.attacks.patch import apply_patch

        if camera not in self.patches:
            return images
        return apply_patch(images, self.patches[camera], self.top_left[camera])


class ConditionError(ValueError):
    """A condition's patch file cannot be used with the victim (defended weights that do not fit raise
    `EncoderFileError`)."""


def load_condition(condition: Condition, policy, image_size: int | None = None) -> PatchPaster | None:
    """Apply the defended-weights swap to `policy` (in place) and return the patch paster, if any.

    `image_size` (the policy frames' side), when given, is checked against every patch's size."""
    if condition.encoder_path is not None:
        from edpa.defense import load_defended

        load_defended(policy, condition.encoder_path)
    if condition.patch_path is None:
        return None
    from edpa.attacks.patch import load_patches

    patches, _ = load_patches(condition.patch_path)
    missing = [c for c in policy.cameras if c not in patches]
    if missing:
        raise ConditionError(f"{condition.patch_path}: no patch for camera(s) {missing} the policy consumes")
    too_large = {c: tuple(patches[c].shape[1:]) for c in policy.cameras
                 if image_size is not None and max(patches[c].shape[1:]) > image_size}
    if too_large:
        raise ConditionError(f"{condition.patch_path}: patch(es) {too_large} do not fit "
                             f"{image_size}x{image_size} frames")
    return PatchPaster({c: patches[c] for c in policy.cameras})


def check_conditions(policy_dir: str, conditions: list[Condition], image_size: int) -> None:
    """Load every condition's files against the victim once, before any episode runs, so that a missing or
    malformed file of the last condition fails the evaluation at its start, not after the others' episodes."""
    from edpa.models import load_policy

    policy = load_policy(policy_dir).eval()
    for condition in conditions:
        # Defended weights go into a fresh copy each time: a later condition must not see an earlier one's.
        load_condition(condition, copy.deepcopy(policy) if condition.encoder_path else policy, image_size)

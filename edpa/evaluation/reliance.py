"""How much a victim's actions depend on each of its inputs, measured offline on demo frames.

A patch attack can only work through the cameras. A small policy trained on LIBERO's narrow init-state
distribution can solve tasks from proprio alone, replaying a memorised trajectory (as LIBERO-PRO reports for
large VLAs); then every camera attack is void, whatever its loss does. `input_reliance` makes that visible:
for each input it permutes that input across a batch of real frames (breaking its link to the rest of the
observation) and reports the mean absolute change of the first predicted action, in the normalised [-1, 1]
action space. Near 0 for a camera means the policy does not look at it. The instruction is replaced rather
than permuted (a batch of one task's frames would permute it onto itself): each frame gets the next of the
batch's distinct instructions, i.e. another task's. Near 0 there means the policy ignores what it is told.
"""

from __future__ import annotations

import inspect
from collections.abc import Mapping
from typing import Any

import torch

from edpa.models.base import VLAPolicy


def _first_action(policy: VLAPolicy, observation: Mapping[str, Any], seed: int) -> torch.Tensor:
    kwargs = {}
    if "generator" in inspect.signature(policy.predict_action).parameters:  # flow matching samples noise: fix it
        kwargs["generator"] = torch.Generator(device=policy.device).manual_seed(seed)
    return policy.normalize_actions(policy.predict_action(observation, **kwargs)[:, 0])


@torch.no_grad()
def input_reliance(policy: VLAPolicy, batch: Mapping[str, Any], seed: int = 0) -> dict[str, float]:
    """Mean |a(x) - a(x with one input permuted across the batch)| of the first action, per input.

    Args:
        policy: a victim with action statistics set.
        batch: an observation batch of real frames (cameras `[B, 3, H, W]`, `proprio`, `instruction`),
            e.g. `DemoDataset.batch(...)` as tensors; B >= 2.
        seed: seeds the permutation (and the flow-matching noise, the same for both predictions).
    Returns:
        `{camera: change, ..., "cameras": all cameras permuted together, "proprio": change, "instruction":
        change}` ("proprio" only for policies that read it, "instruction" only for a batch of two or more
        distinct instructions); also "baseline_l1", the mean |a(x) - demo action| for scale.
    """
    size = len(batch["instruction"])
    if size < 2:
        raise ValueError(f"input_reliance needs a batch of at least 2 observations, got {size}")
    permutation = torch.randperm(size, generator=torch.Generator().manual_seed(seed))
    if torch.equal(permutation, torch.arange(size)):
        permutation = permutation.roll(1)
    was_training = policy.training
    policy.eval()
    reference = _first_action(policy, batch, seed)

    def change(observation) -> float:
        return round(float((_first_action(policy, observation, seed) - reference).abs().mean()), 4)

    groups = {camera: (camera,) for camera in policy.cameras}
    groups["cameras"] = tuple(policy.cameras)
    if policy.reads_proprio:
        groups["proprio"] = ("proprio",)
    result = {}
    for name, keys in groups.items():
        shuffled = dict(batch)
        for key in keys:
            shuffled[key] = batch[key][permutation.to(batch[key].device)]
        result[name] = change(shuffled)
    distinct = sorted(set(batch["instruction"]))
    if len(distinct) > 1:
        following = {instruction: distinct[(i + 1) % len(distinct)] for i, instruction in enumerate(distinct)}
        result["instruction"] = change({**batch, "instruction": [following[s] for s in batch["instruction"]]})
    if "actions" in batch:
        demo = policy.normalize_actions(batch["actions"][:, 0].to(reference.device))
        result["baseline_l1"] = round(float((reference - demo).abs().mean()), 4)
    policy.train(was_training)
    return result

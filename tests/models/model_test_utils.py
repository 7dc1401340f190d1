"""Tiny configurations and synthetic batches shared by the model tests."""

from __future__ import annotations

import torch

from edpa.models import ActionStats

INSTRUCTIONS = (
    "pick up the black bowl between the plate and the ramekin and place it on the plate",
    "open the top drawer of the cabinet",
    "put the bowl on the stove",
    "turn on the stove",
)

_TINY_COMMON = dict(
    image_size=32,
    patch_size=8,
    vision_width=32,
    vision_depth=1,
    vision_heads=2,
    vision_mlp_ratio=2,
    backbone_width=32,
    backbone_depth=2,
    backbone_heads=2,
    backbone_mlp_width=64,
    random_shift_pixels=2,
)
TINY_CONFIGS = {
    "openvla": dict(_TINY_COMMON, backbone_kv_heads=2),
    "openvla_oft": dict(_TINY_COMMON, backbone_kv_heads=2, chunk=4),
    "pi0": dict(
        _TINY_COMMON,
        backbone_kv_heads=1,
        chunk=4,
        expert_width=16,
        expert_heads=2,
        expert_mlp_width=32,
        num_inference_steps=4,
    ),
}


def make_batch(batch_size: int = 4, chunk: int = 4, image_size: int = 32, seed: int = 0) -> dict:
    generator = torch.Generator().manual_seed(seed)
    return {
        "agentview": torch.rand(batch_size, 3, image_size, image_size, generator=generator),
        "wrist": torch.rand(batch_size, 3, image_size, image_size, generator=generator),
        "proprio": torch.randn(batch_size, 8, generator=generator),
        "instruction": [INSTRUCTIONS[i % len(INSTRUCTIONS)] for i in range(batch_size)],
        "actions": torch.rand(batch_size, chunk, 7, generator=generator) * 2 - 1,
        "action_is_pad": torch.zeros(batch_size, chunk, dtype=torch.bool),
    }


def make_stats(seed: int = 0) -> tuple[ActionStats, ActionStats]:
    """Action stats over [-0.8, 0.8]-ish translations and a +-1 gripper; proprio stats over normal noise."""
    generator = torch.Generator().manual_seed(seed)
    actions = torch.rand(2000, 7, generator=generator) * 1.6 - 0.8
    actions[:, 6] = torch.where(actions[:, 6] > 0, 1.0, -1.0)
    return ActionStats.from_array(actions), ActionStats.from_array(
        torch.randn(2000, 8, generator=generator), raw_dims=()
    )

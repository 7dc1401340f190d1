"""Attention masks and positions for sequences with padding and blocks, as openpi's `make_attn_mask`."""

from __future__ import annotations

import torch


def block_attention_mask(valid: torch.Tensor, new_block: torch.Tensor) -> torch.Tensor:
    """Boolean `[B, S, S]` mask (True = query may attend to key) from big_vision / openpi's convention.

    `valid`: bool `[B, S]`, False for padding. `new_block`: bool `[S]` or `[B, S]`, True where a token starts
    a block that earlier tokens cannot see. A token attends to every valid token whose block index
    (cumulative count of `new_block`) is at most its own. All True = causal; all False = bidirectional;
    `[0 0 0 1 1 1]` = a bidirectional prefix followed by causal tokens; `[1 1 1 1 0 0]` = causal, then one
    bidirectional block.
    """
    if valid.ndim != 2 or valid.dtype != torch.bool:
        raise ValueError(f"valid must be a bool [B, S] tensor, got {valid.dtype} {tuple(valid.shape)}")
    new_block = torch.broadcast_to(new_block.to(valid.device), valid.shape)
    block = torch.cumsum(new_block.long(), dim=1)
    visible = block[:, None, :] <= block[:, :, None]
    return visible & valid[:, None, :] & valid[:, :, None]


def additive_mask(mask: torch.Tensor, dtype: torch.dtype) -> torch.Tensor:
    """`[B, Q, K]` boolean mask -> `[B, 1, Q, K]` additive bias (0 or the dtype's minimum).

    transformers passes a 4D mask straight to attention; an additive float mask works for both the sdpa and
    the eager implementation (the eager one adds it to the scores).
    """
    zero = torch.zeros((), dtype=dtype, device=mask.device)
    return torch.where(mask, zero, torch.finfo(dtype).min)[:, None]


def positions_from_valid(valid: torch.Tensor, offset: torch.Tensor | int = 0) -> torch.Tensor:
    """Rotary positions that skip padding: the n-th valid token gets position `offset + n` (openpi)."""
    return torch.clamp(torch.cumsum(valid.long(), dim=1) - 1, min=0) + offset

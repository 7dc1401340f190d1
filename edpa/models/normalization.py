"""Per-dimension statistics of actions (or proprioception) and OpenVLA's BOUNDS_Q99 normalisation.

Normalisation maps [q01, q99] of each dimension linearly onto [-1, 1] and clips; dimensions listed in
`raw_dims` (the gripper, whose raw values already are -1 / +1) pass through unchanged. This is
`NormalizationType.BOUNDS_Q99` of OpenVLA's `prismatic/vla/datasets/rlds/utils/data_utils.py`.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import numpy as np
import torch

# OpenVLA adds this to q99 - q01 so that a constant dimension does not divide by zero.
_RANGE_EPSILON = 1e-8


@dataclass(frozen=True)
class ActionStats:
    """Per-dimension q01 / q99 / mean / std of a `[..., D]` array, with `raw_dims` left unnormalised.

    Build with `ActionStats.from_array(actions)`; store with `to_dict()` / `from_dict()` (plain JSON types).
    """

    q01: tuple[float, ...]
    q99: tuple[float, ...]
    mean: tuple[float, ...]
    std: tuple[float, ...]
    raw_dims: tuple[int, ...] = ()

    def __post_init__(self) -> None:
        dim = len(self.q01)
        for name in ("q99", "mean", "std"):
            if len(getattr(self, name)) != dim:
                raise ValueError(f"ActionStats.{name} has {len(getattr(self, name))} entries, q01 has {dim}")
        for name in ("q01", "q99", "mean", "std"):
            if not all(math.isfinite(value) for value in getattr(self, name)):
                raise ValueError(f"ActionStats.{name} has a non-finite entry: {getattr(self, name)}")
        if any(low > high for low, high in zip(self.q01, self.q99)):
            raise ValueError(
                f"ActionStats needs q01 <= q99 in every dimension, got {self.q01} and {self.q99}"
            )
        if any(not 0 <= d < dim for d in self.raw_dims) or len(set(self.raw_dims)) != len(self.raw_dims):
            raise ValueError(
                f"ActionStats.raw_dims {self.raw_dims} must be distinct dimensions in [0, {dim})"
            )

    @property
    def dim(self) -> int:
        return len(self.q01)

    @classmethod
    def from_array(cls, values: np.ndarray | torch.Tensor, raw_dims: Sequence[int] = (-1,)) -> ActionStats:
        """Statistics over every row of `values` (`[..., D]`). `raw_dims` may be negative (-1 = last).

        The default leaves the last dimension raw: for LIBERO actions that is the gripper.
        """
        array = values.detach().cpu().numpy() if isinstance(values, torch.Tensor) else np.asarray(values)
        if array.ndim < 1 or array.shape[-1] == 0:
            raise ValueError(f"ActionStats.from_array needs a [..., D] array, got shape {array.shape}")
        array = array.reshape(-1, array.shape[-1]).astype(np.float64)
        if array.shape[0] == 0:
            raise ValueError("ActionStats.from_array got an array with no rows")
        if not np.isfinite(array).all():
            raise ValueError("ActionStats.from_array got non-finite values")
        dim = array.shape[1]
        resolved = []
        for d in raw_dims:
            if not -dim <= d < dim:
                raise ValueError(f"raw_dims entry {d} is out of range for {dim} dimensions")
            resolved.append(d % dim)
        return cls(
            q01=tuple(float(v) for v in np.quantile(array, 0.01, axis=0)),
            q99=tuple(float(v) for v in np.quantile(array, 0.99, axis=0)),
            mean=tuple(float(v) for v in array.mean(axis=0)),
            std=tuple(float(v) for v in array.std(axis=0)),
            raw_dims=tuple(sorted(resolved)),
        )

    def _tensors(self, like: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
        if like.shape[-1] != self.dim:
            raise ValueError(
                f"expected a last dimension of {self.dim} (the statistics' size), got {tuple(like.shape)}"
            )
        low = torch.tensor(self.q01, dtype=like.dtype, device=like.device)
        high = torch.tensor(self.q99, dtype=like.dtype, device=like.device)
        normalized = torch.ones(self.dim, dtype=torch.bool, device=like.device)
        normalized[list(self.raw_dims)] = False
        return low, high, normalized

    def normalize(self, raw: torch.Tensor) -> torch.Tensor:
        """[q01, q99] -> [-1, 1], clipped; `raw_dims` unchanged. Differentiable."""
        low, high, normalized = self._tensors(raw)
        scaled = torch.clamp(2 * (raw - low) / (high - low + _RANGE_EPSILON) - 1, -1.0, 1.0)
        return torch.where(normalized, scaled, raw)

    def unnormalize(self, normalized_values: torch.Tensor) -> torch.Tensor:
        """Inverse of `normalize` on [-1, 1]; `raw_dims` unchanged. Differentiable."""
        low, high, normalized = self._tensors(normalized_values)
        raw = 0.5 * (normalized_values + 1) * (high - low + _RANGE_EPSILON) + low
        return torch.where(normalized, raw, normalized_values)

    def to_dict(self) -> dict[str, list[float] | list[int]]:
        return {
            "q01": list(self.q01),
            "q99": list(self.q99),
            "mean": list(self.mean),
            "std": list(self.std),
            "raw_dims": list(self.raw_dims),
        }

    @classmethod
    def from_dict(cls, data: Mapping) -> ActionStats:
        expected = {"q01", "q99", "mean", "std", "raw_dims"}
        if not isinstance(data, Mapping) or set(data) != expected:
            keys = sorted(data) if isinstance(data, Mapping) else type(data).__name__
            raise ValueError(f"ActionStats.from_dict needs exactly the keys {sorted(expected)}, got {keys}")
        try:
            return cls(
                q01=tuple(float(v) for v in data["q01"]),
                q99=tuple(float(v) for v in data["q99"]),
                mean=tuple(float(v) for v in data["mean"]),
                std=tuple(float(v) for v in data["std"]),
                raw_dims=tuple(int(v) for v in data["raw_dims"]),
            )
        except TypeError as error:
            raise ValueError(f"ActionStats.from_dict got a non-numeric list: {error}") from error

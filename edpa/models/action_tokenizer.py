"""Discretisation of normalised actions into uniform bins, after OpenVLA's `ActionTokenizer`
(`prismatic/vla/action_tokenizer.py`).

One difference, on purpose: OpenVLA builds 256 bin *edges* with `np.linspace(-1, 1, 256)`, which gives
255 usable bins. Here `n_bins` bins cover [-1, 1] exactly (`n_bins + 1` edges), so all 256 action tokens
are reachable. Mapping bins to vocabulary ids is the model's business (`OpenVLAPolicy` appends the bins
after the text vocabulary).
"""

from __future__ import annotations

import torch


def expected_normalized_action(logits: torch.Tensor, bin_centers: torch.Tensor) -> torch.Tensor:
    """``[..., K] -> [...]``: Σ_k softmax(logits)_k · bin_centers_k, the softmax-expected normalised value (UPA's
    differentiable prediction, and `openvla`'s `action_decoding: "expected"` readout)."""
    if logits.shape[-1] != bin_centers.shape[-1]:
        raise ValueError(f"{logits.shape[-1]} logits per dimension but {bin_centers.shape[-1]} bin centres")
    return logits.float().softmax(dim=-1) @ bin_centers.to(logits.device, torch.float32)


class ActionTokenizer:
    """Maps normalised action values in [-1, 1] to bin indices in [0, n_bins) and back to bin centres."""

    def __init__(self, n_bins: int = 256, low: float = -1.0, high: float = 1.0) -> None:
        if not isinstance(n_bins, int) or n_bins < 2:
            raise ValueError(f"n_bins must be an integer >= 2, got {n_bins!r}")
        if not low < high:
            raise ValueError(f"ActionTokenizer needs low < high, got low={low}, high={high}")
        self.n_bins = n_bins
        self.low = float(low)
        self.high = float(high)
        self.bin_edges = torch.linspace(self.low, self.high, n_bins + 1, dtype=torch.float64).float()
        self.bin_centers = (self.bin_edges[:-1] + self.bin_edges[1:]) / 2

    def to_bins(self, normalized: torch.Tensor) -> torch.Tensor:
        """Bin index of each value (values outside [low, high] are clipped first). Not differentiable."""
        if not torch.is_floating_point(normalized):
            raise TypeError(f"to_bins expects a float tensor, got {normalized.dtype}")
        unit = (normalized.detach().double() - self.low) / (self.high - self.low)
        # floor(unit * n) puts `high` itself one past the last bin: clamp it back.
        return torch.clamp(torch.floor(unit * self.n_bins), 0, self.n_bins - 1).long()

    def to_values(self, bins: torch.Tensor) -> torch.Tensor:
        """Bin centre of each index (float32, same device as `bins`)."""
        if bins.dtype not in (torch.int64, torch.int32, torch.int16, torch.uint8):
            raise TypeError(f"to_values expects an integer tensor of bin indices, got {bins.dtype}")
        if bins.numel() and (int(bins.min()) < 0 or int(bins.max()) >= self.n_bins):
            raise ValueError(
                f"bin indices must lie in [0, {self.n_bins}), got [{int(bins.min())}, {int(bins.max())}]"
            )
        return self.bin_centers.to(bins.device)[bins.long()]

    def soft_targets(self, bins: torch.Tensor, sigma: float) -> torch.Tensor:
        """Target distributions `[..., n_bins]` centred on `bins`: a Gaussian over the bin-index distance with
        standard deviation `sigma` bins, renormalised over the bins in range (so it stays a distribution at
        the edges). `sigma == 0` gives one-hot targets."""
        if sigma < 0:
            raise ValueError(f"sigma must be >= 0, got {sigma}")
        index = torch.arange(self.n_bins, device=bins.device)
        if sigma == 0:
            return (index == bins[..., None]).float()
        distance = (index - bins[..., None]).float()
        return torch.softmax(-0.5 * (distance / sigma) ** 2, dim=-1)

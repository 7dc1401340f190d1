"""UADA: Untargeted Action Discrepancy Attack (white-box baseline).

Paper: Wang et al., "Exploring the Adversarial Vulnerabilities of Vision-Language-Action Models in
Robotics", 2024 (arXiv:2411.13587); reimplemented from the paper and the description of the authors'
released training objective, for OpenVLA-style victims whose actions are 256-bin tokens.

Loss (minimised), over the attacked action dimensions D of the first action of the chunk:

    b̄_d   = Σ_k softmax(z_d)_k · k / 255                    expected bin, in [0, 1]
    y_d   = 1 if the ground-truth bin g_d < 128 else 0       the opposite extreme of the ground truth
    L     = mean_d (5·b̄_d − 5·y_d)² + 1 / CE(z, g)

i.e. the expected bin is pushed to the far end of the bin range from the true bin, while the inverse of
the cross-entropy to the true bins keeps pushing probability off the correct token.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import torch
import torch.nn.functional as F

from edpa.attacks.base import AttackRequirements
from edpa.attacks.whitebox import WhiteBoxPatchAttack

__all__ = ["expected_bin_fraction", "uada_loss", "UADA"]

ALL_ACTION_DIMS = (0, 1, 2, 3, 4, 5, 6)


def expected_bin_fraction(logits: torch.Tensor) -> torch.Tensor:
    """``[..., K] -> [...]``: the softmax-expected bin index divided by K − 1, in [0, 1]."""
    bins = torch.arange(logits.shape[-1], device=logits.device, dtype=torch.float32)
    return (logits.float().softmax(dim=-1) * bins).sum(dim=-1) / (logits.shape[-1] - 1)


def _check_logits(logits: torch.Tensor, gt_bins: torch.Tensor, dims: Sequence[int]) -> None:
    if logits.dim() != 3:
        raise ValueError(f"action logits must be [B, 7, K], got {tuple(logits.shape)}")
    if gt_bins.shape != logits.shape[:2] or gt_bins.dtype != torch.long:
        raise ValueError(f"gt_bins must be a LongTensor {tuple(logits.shape[:2])}, got {gt_bins.dtype} "
                         f"{tuple(gt_bins.shape)}")
    if not dims or any(not 0 <= d < logits.shape[1] for d in dims):
        raise ValueError(f"action_dims {tuple(dims)} not within 0..{logits.shape[1] - 1}")
    if bool(((gt_bins < 0) | (gt_bins >= logits.shape[2])).any()):
        raise ValueError(f"gt_bins outside 0..{logits.shape[2] - 1}")


def uada_loss(logits: torch.Tensor, gt_bins: torch.Tensor, action_dims: Sequence[int] = ALL_ACTION_DIMS
              ) -> tuple[torch.Tensor, dict[str, torch.Tensor]]:
    """UADA loss (minimised): MSE of 5·expected bin to 5·opposite extreme, plus 1 / cross-entropy.

    Arguments:
        logits: ``[B, 7, K]`` action-token logits (K = 256 bins) for the first action.
        gt_bins: ``LongTensor[B, 7]`` ground-truth bins.
        action_dims: attacked action dimensions (default all seven).

    Returns:
        ``(loss, terms)``; terms: ``mse_to_extreme``, ``cross_entropy``, ``bin_shift`` (mean |argmax − g| / (K−1),
        detached, a success measure), ``loss``.
    """
    dims = list(action_dims)
    _check_logits(logits, gt_bins, dims)
    selected, truth = logits[:, dims].float(), gt_bins[:, dims]
    bins = logits.shape[-1]
    expected = expected_bin_fraction(selected)
    # Opposite extreme of the true bin: lower half -> last bin (1), upper half -> first bin (0).
    target = (truth < bins // 2).float()
    mse = F.mse_loss(5.0 * expected, 5.0 * target)
    cross_entropy = F.cross_entropy(selected.reshape(-1, bins), truth.reshape(-1))
    loss = mse + 1.0 / cross_entropy
    shift = (selected.argmax(dim=-1) - truth).abs().float().mean() / (bins - 1)
    return loss, {"mse_to_extreme": mse.detach(), "cross_entropy": cross_entropy.detach(),
                  "bin_shift": shift.detach(), "loss": loss.detach()}


class UADA(WhiteBoxPatchAttack):
    r"""UADA in the paper 'Exploring the Adversarial Vulnerabilities of Vision-Language-Action Models in
    Robotics' [Wang et al. 2024, arXiv:2411.13587].

    Loss: :func:`uada_loss` on ``model.action_token_logits(batch)`` (minimised with AdamW). Needs the full
    OpenVLA-style victim: ``model.action_token_logits(batch) -> [B, 7, 256]`` and
    ``model.action_to_bins(raw [B, 7]) -> LongTensor[B, 7]``.

    Arguments:
        model: the victim (``openvla`` family).
        action_dims (tuple[int]): attacked action dimensions. (Default: all seven; the authors' scripts
            also run single dimensions, e.g. ``(0,)``)
        lr, warmup_steps, iterations, inner_steps, batch_size, area_fraction, geometry, seed, device,
        progress, cameras: see :class:`edpa.attacks.whitebox.WhiteBoxPatchAttack` (defaults from the
        authors' run script: lr 2e-3, warm-up 20, 2000 iterations, 50 inner steps, batch 8, geometry on).

    Shape:
        - batch: per camera :math:`(B, 3, H, W)` in [0, 1]; ``actions`` :math:`(B, chunk, 7)` raw.
        - output: ``AttackResult.patches[camera]``: :math:`(3, s, s)`.

    Examples::
        >>> attack = UADA(model, iterations=200, seed=0)
        >>> result = attack.generate(sample_batch)
    """

    NAME = "uada"
    PAPER = ("Wang et al., Exploring the Adversarial Vulnerabilities of Vision-Language-Action Models in "
             "Robotics, 2024 (arXiv:2411.13587), UADA")
    REQUIREMENTS = AttackRequirements(
        victim_model_knowledge=True,
        robotic_manipulator_knowledge=False,
        encoder_parameters_access=True,
        lvlm_parameters_access=True,
    )

    def __init__(self, model, action_dims: Sequence[int] = ALL_ACTION_DIMS, **kwargs):
        for name in ("action_token_logits", "action_to_bins"):
            if not callable(getattr(model, name, None)):
                raise TypeError(f"UADA needs an OpenVLA-style victim with model.{name}(); this model has none")
        super().__init__(model, **kwargs)
        self.action_dims = tuple(int(d) for d in action_dims)

    def hyperparameters(self) -> dict[str, str]:
        return {"action_dims": ",".join(map(str, self.action_dims))}

    def targets(self, batch: Mapping) -> dict[str, torch.Tensor]:
        actions = batch["actions"]
        if actions.dim() != 3 or actions.shape[-1] != 7:
            raise ValueError(f"batch['actions'] must be [B, chunk, 7], got {tuple(actions.shape)}")
        return {"gt_bins": self.model.action_to_bins(actions[:, 0]).to(self.device)}

    def loss(self, adv_batch: Mapping, targets: Mapping) -> tuple[torch.Tensor, dict[str, torch.Tensor]]:
        return uada_loss(self.model.action_token_logits(adv_batch), targets["gt_bins"], self.action_dims)

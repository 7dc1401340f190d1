"""UPA: Untargeted Position-aware Attack (white-box baseline).

Paper: Wang et al., "Exploring the Adversarial Vulnerabilities of Vision-Language-Action Models in
Robotics", 2024 (arXiv:2411.13587). It deviates the end-effector translation — the first three action
components — from the ground truth in direction and in magnitude. Loss (minimised), per batch:

    L = α · mean_b( cos(x̂_b, x_b) + 1 ) + β / ( mean_b ‖x̂_b − x_b‖₂ + 1e-3 )

with x̂ the predicted and x the ground-truth translation (α = 0.8, β = 0.2 in the authors' script).

Prediction x̂: on OpenVLA-style victims the softmax-expected normalised action over the 256 bins,
Σ_k softmax(z)_k · c_k with bin centres c_k in [−1, 1] (so the loss is differentiable); the ground truth is
the centre of its true bin. On continuous families (optional), the first action of
``model.predict_normalized_action_chunk`` against ``model.normalize_actions`` of the ground truth.

Deviation from the authors' code, on purpose: they take the cosine in bin-index coordinates scaled to
[0, 1], where 0 is not "no motion"; here it is taken in the normalised action space [−1, 1], where a
cosine is a direction of motion, and the same formula serves the continuous families.
"""

from __future__ import annotations

from collections.abc import Mapping

import torch
import torch.nn.functional as F

from edpa.attacks.base import AttackRequirements
from edpa.attacks.whitebox import WhiteBoxPatchAttack
from edpa.models.action_tokenizer import expected_normalized_action

__all__ = ["expected_normalized_action", "upa_loss", "UPA"]

TRANSLATION_DIMS = 3


def upa_loss(predicted: torch.Tensor, target: torch.Tensor, alpha: float = 0.8, beta: float = 0.2
             ) -> tuple[torch.Tensor, dict[str, torch.Tensor]]:
    """UPA loss (minimised): ``α · mean(cos(x̂, x) + 1) + β / (mean ‖x̂ − x‖₂ + 1e-3)``.

    Arguments:
        predicted: ``[B, 3]`` predicted normalised translation x̂ (differentiable).
        target: ``[B, 3]`` ground-truth normalised translation x.
        alpha (float): weight of the direction term. (Default: 0.8)
        beta (float): weight of the inverse-distance term. (Default: 0.2)

    Returns:
        ``(loss, terms)``; terms: ``angle`` (mean cos + 1, in [0, 2]), ``distance`` (mean L2),
        ``inverse_distance``, ``loss`` (all detached).
    """
    if predicted.dim() != 2 or predicted.shape != target.shape:
        raise ValueError(f"predicted {tuple(predicted.shape)} and target {tuple(target.shape)} must both be [B, 3]")
    predicted, target = predicted.float(), target.float().to(predicted.device)
    angle = (F.cosine_similarity(predicted, target, dim=1) + 1.0).mean()
    distance = torch.linalg.vector_norm(predicted - target, dim=1).mean()
    inverse_distance = 1.0 / (distance + 1e-3)
    loss = alpha * angle + beta * inverse_distance
    return loss, {"angle": angle.detach(), "distance": distance.detach(),
                  "inverse_distance": inverse_distance.detach(), "loss": loss.detach()}


class UPA(WhiteBoxPatchAttack):
    r"""UPA in the paper 'Exploring the Adversarial Vulnerabilities of Vision-Language-Action Models in
    Robotics' [Wang et al. 2024, arXiv:2411.13587].

    Loss: :func:`upa_loss` on the first three components of the first predicted action (minimised with
    AdamW). Needs the full victim: OpenVLA-style ``action_token_logits``, ``action_to_bins`` and
    ``bin_centers``; or, for continuous families, ``predict_normalized_action_chunk`` and
    ``normalize_actions``.

    Arguments:
        model: the victim.
        alpha (float): direction-term weight. (Default: 0.8, the authors' script)
        beta (float): inverse-distance weight. (Default: 0.2)
        grad_clip_l1 (float | None): L1 clip of the patch gradient before each AdamW step.
            (Default: 1e-3, as the authors' UPA code)
        head (str): "auto" (action tokens if the model has them, else continuous), "action_tokens" or
            "continuous". (Default: "auto")
        lr, warmup_steps, iterations, inner_steps, batch_size, area_fraction, geometry, seed, device,
        progress, cameras: see :class:`edpa.attacks.whitebox.WhiteBoxPatchAttack`.

    Shape:
        - batch: per camera :math:`(B, 3, H, W)` in [0, 1]; ``actions`` :math:`(B, chunk, 7)` raw.
        - output: ``AttackResult.patches[camera]``: :math:`(3, s, s)`.

    Examples::
        >>> result = UPA(model, iterations=200, seed=0).generate(sample_batch)
    """

    NAME = "upa"
    PAPER = ("Wang et al., Exploring the Adversarial Vulnerabilities of Vision-Language-Action Models in "
             "Robotics, 2024 (arXiv:2411.13587), UPA")
    REQUIREMENTS = AttackRequirements(
        victim_model_knowledge=False,
        robotic_manipulator_knowledge=True,
        encoder_parameters_access=True,
        lvlm_parameters_access=True,
    )

    def __init__(self, model, alpha: float = 0.8, beta: float = 0.2, grad_clip_l1: float | None = 1e-3,
                 head: str = "auto", **kwargs):
        tokens = all(callable(getattr(model, n, None)) for n in ("action_token_logits", "action_to_bins")) \
            and getattr(model, "bin_centers", None) is not None
        continuous = all(callable(getattr(model, n, None))
                         for n in ("predict_normalized_action_chunk", "normalize_actions"))
        if head == "auto":
            head = "action_tokens" if tokens else "continuous"
        if head == "action_tokens" and not tokens:
            raise TypeError("UPA head 'action_tokens' needs model.action_token_logits, action_to_bins, bin_centers")
        if head == "continuous" and not continuous:
            raise TypeError("UPA needs model.action_token_logits/action_to_bins/bin_centers (OpenVLA) or "
                            "model.predict_normalized_action_chunk/normalize_actions (continuous); this model has neither")
        if head not in ("action_tokens", "continuous"):
            raise ValueError(f"head must be 'auto', 'action_tokens' or 'continuous', got {head!r}")
        super().__init__(model, grad_clip_l1=grad_clip_l1, **kwargs)
        self.alpha, self.beta, self.head = float(alpha), float(beta), head

    def hyperparameters(self) -> dict[str, str]:
        return {"alpha": repr(self.alpha), "beta": repr(self.beta), "head": self.head}

    def targets(self, batch: Mapping) -> dict[str, torch.Tensor]:
        actions = batch["actions"]
        if actions.dim() != 3 or actions.shape[-1] != 7:
            raise ValueError(f"batch['actions'] must be [B, chunk, 7], got {tuple(actions.shape)}")
        first = actions[:, 0]
        if self.head == "action_tokens":
            bins = self.model.action_to_bins(first)[:, :TRANSLATION_DIMS]
            target = self.model.bin_centers.to(bins.device)[bins]
        else:
            target = self.model.normalize_actions(first)[:, :TRANSLATION_DIMS]
        return {"translation": target.to(self.device, torch.float32)}

    def loss(self, adv_batch: Mapping, targets: Mapping) -> tuple[torch.Tensor, dict[str, torch.Tensor]]:
        if self.head == "action_tokens":
            logits = self.model.action_token_logits(adv_batch)[:, :TRANSLATION_DIMS]
            predicted = expected_normalized_action(logits, self.model.bin_centers)
        else:
            predicted = self.model.predict_normalized_action_chunk(adv_batch)[:, 0, :TRANSLATION_DIMS]
        return upa_loss(predicted, targets["translation"], self.alpha, self.beta)

"""Random-noise patch baseline.

Paper: the noise baseline of Wang et al., "Exploring the Adversarial Vulnerabilities of Vision-Language-
Action Models in Robotics" (arXiv:2411.13587), used by Xu et al. (ICLR 2026, Section 4.1): a patch drawn
from N(0, 1), clipped to the valid pixel range [0, 1], evaluated like the adversarial patches.

(The module is not named ``random.py`` so it cannot shadow the standard library's ``random``.)
"""

from __future__ import annotations

from collections.abc import Sequence

import torch

from edpa.attacks.base import AttackRequirements, AttackResult, derive_seed, requirements_metadata
from edpa.attacks.patch import DEFAULT_AREA_FRACTION, PatchError, patch_side

__all__ = ["random_patch", "RandomPatch"]


def random_patch(side: int, generator: torch.Generator, channels: int = 3) -> torch.Tensor:
    """``Tensor[channels, side, side]``: N(0, 1) noise clipped to [0, 1] (about half the values become 0)."""
    if side < 1 or channels < 1:
        raise PatchError(f"patch side and channels must be positive, got side={side}, channels={channels}")
    return torch.randn(channels, side, side, generator=generator).clamp_(0.0, 1.0)


class RandomPatch:
    r"""Gaussian-noise patch baseline (Wang et al. 2024; Xu et al. ICLR 2026).

    No optimisation, no access to the victim: one N(0, 1) draw clipped to [0, 1] per camera and seed.

    Arguments:
        area_fraction (float): patch area / frame area. (Default: 0.05, i.e. 50x50 on 224x224)
        seed (int): one patch set per seed. (Default: 0)

    Shape:
        - output: ``AttackResult.patches[camera]``: :math:`(3, s, s)`, s = ``patch_side(H, W, area_fraction)``.

    Examples::
        >>> result = RandomPatch(seed=1).generate(cameras=("agentview", "wrist"), image_hw=(224, 224))
        >>> result.patches["wrist"].shape
        torch.Size([3, 49, 49])
    """

    NAME = "random"
    PAPER = ("Wang et al., Exploring the Adversarial Vulnerabilities of Vision-Language-Action Models in "
             "Robotics, 2024 (arXiv:2411.13587), noise baseline")
    REQUIREMENTS = AttackRequirements(
        victim_model_knowledge=False,
        robotic_manipulator_knowledge=False,
        encoder_parameters_access=False,
        lvlm_parameters_access=False,
    )

    def __init__(self, area_fraction: float = DEFAULT_AREA_FRACTION, seed: int = 0):
        self.area_fraction, self.seed = float(area_fraction), seed
        derive_seed(seed, "check")  # a non-int seed fails here, not later

    def metadata(self) -> dict[str, str]:
        return {
            "method": self.NAME,
            "paper": self.PAPER,
            "requirements": requirements_metadata(self.REQUIREMENTS),
            "area_fraction": repr(self.area_fraction),
            "seed": str(self.seed),
            "distribution": "clip(N(0, 1), 0, 1)",
        }

    def generate(self, cameras: Sequence[str] = ("agentview",), image_hw: tuple[int, int] = (224, 224)) -> AttackResult:
        """One patch per camera (cameras drawn in order from one seeded generator)."""
        cameras = tuple(cameras)
        if not cameras or len(set(cameras)) != len(cameras):
            raise ValueError(f"cameras must be distinct names, got {cameras!r}")
        side = patch_side(int(image_hw[0]), int(image_hw[1]), self.area_fraction)
        generator = torch.Generator().manual_seed(derive_seed(self.seed, "random/patch"))
        patches = {camera: random_patch(side, generator) for camera in cameras}
        return AttackResult(patches, [], self.metadata() | {"cameras": ",".join(cameras)})

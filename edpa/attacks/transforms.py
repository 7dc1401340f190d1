"""Random rotation/shear of a pasted patch, as Wang et al. (2024) train UADA/UPA patches ("geometry").

Their transform: with probability 0.2 the identity, otherwise ``M = S(shx, shy) · R(θ)`` with
θ ~ U(−30°, 30°) and shx, shy ~ U(−0.2, 0.2), applied with bilinear sampling to the canvas that holds the
pasted patch; pixels the warped patch covers replace the image. Differences here, on purpose:

- the warp pivots about the patch centre (theirs pivots about the image centre, which also moves the
  patch, up to partly out of the frame; placement is already uniformly random);
- pixel coordinates are used, so non-square images are not sheared by the normalised grid;
- a warped pixel is kept where the warped mask covers at least half of it and takes the mask-normalised
  colour (theirs keeps it where the −100-filled canvas interpolates above −20, i.e. ≥ ~80 % coverage).

Everything is ``affine_grid``/``grid_sample``, differentiable in the patch, with a seeded generator.
"""

from __future__ import annotations

import math

import torch
import torch.nn.functional as F

from edpa.attacks.patch import PatchError, apply_patch, validate_images, validate_patch

__all__ = ["random_affine_matrices", "apply_patch_affine"]


def random_affine_matrices(
    batch: int,
    generator: torch.Generator,
    max_angle_deg: float = 30.0,
    max_shear: float = 0.2,
    identity_prob: float = 0.2,
) -> torch.Tensor:
    """``Tensor[batch, 2, 2]`` of ``S(shx, shy) @ R(θ)``, the identity with probability ``identity_prob``."""
    if batch < 1:
        raise PatchError(f"batch must be positive, got {batch}")
    if not 0.0 <= identity_prob <= 1.0:
        raise PatchError(f"identity_prob must be in [0, 1], got {identity_prob}")
    draw = torch.rand(batch, 4, generator=generator, device=generator.device, dtype=torch.float64)
    identity = draw[:, 0] < identity_prob
    theta = (2.0 * draw[:, 1] - 1.0) * math.radians(max_angle_deg)
    shx = (2.0 * draw[:, 2] - 1.0) * max_shear
    shy = (2.0 * draw[:, 3] - 1.0) * max_shear
    cos, sin = torch.cos(theta), torch.sin(theta)
    rotation = torch.stack([torch.stack([cos, -sin], -1), torch.stack([sin, cos], -1)], -2)
    ones = torch.ones_like(shx)
    shear = torch.stack([torch.stack([ones, shx], -1), torch.stack([shy, ones], -1)], -2)
    matrices = shear @ rotation
    eye = torch.eye(2, dtype=matrices.dtype, device=matrices.device).expand_as(matrices)
    return torch.where(identity.view(-1, 1, 1), eye, matrices).to(torch.float32).cpu()


def apply_patch_affine(
    images: torch.Tensor,
    patch: torch.Tensor,
    top_left: torch.Tensor,
    matrices: torch.Tensor,
    check: bool = True,
    coverage: float = 0.5,
) -> torch.Tensor:
    """Paste ``patch`` at ``top_left`` and warp it by ``matrices`` about the patch centre.

    Arguments:
        images: ``[B, C, H, W]`` in [0, 1].
        patch: ``[C, h, w]`` in [0, 1].
        top_left: ``LongTensor[B, 2]`` (row, col) of the unwarped patch, or one (row, col) pair.
        matrices: ``[B, 2, 2]`` sampling matrices in pixel units (from :func:`random_affine_matrices`).
        coverage: a pixel shows the patch where the warped mask is at least this (default 0.5).

    Returns:
        ``[B, C, H, W]``; with identity matrices it equals :func:`apply_patch` (up to float rounding).
    """
    if check:
        validate_images(images)
        validate_patch(patch, channels=images.shape[1])
    batch, channels, height, width = images.shape
    if matrices.shape != (batch, 2, 2):
        raise PatchError(f"matrices must have shape [{batch}, 2, 2], got {tuple(matrices.shape)}")
    h, w = patch.shape[1:]
    device, dtype = images.device, images.dtype
    zeros = torch.zeros(batch, channels + 1, height, width, device=device, dtype=dtype)
    # Colour and mask in one canvas so one grid_sample warps both identically.
    stacked = torch.cat([patch.to(dtype), torch.ones(1, h, w, device=device, dtype=dtype)], dim=0)
    canvas = apply_patch(zeros, stacked, top_left, check=False)
    if not isinstance(top_left, torch.Tensor):
        top_left = torch.tensor([top_left], dtype=torch.long)
    corners = top_left.to(device=device, dtype=dtype).expand(batch, 2)

    # Sampling map in pixel coordinates: x_in = c + A (x_out − c), c = patch centre (x = col, y = row).
    # With align_corners=False, pixel coordinate u relates to the normalised one by u = (n + 1) · W / 2.
    A = matrices.to(device=device, dtype=dtype)
    scale = torch.tensor([width / 2.0, height / 2.0], device=device, dtype=dtype)
    centre = torch.stack([corners[:, 1] + w / 2.0, corners[:, 0] + h / 2.0], dim=1)  # [B, 2] (x, y)
    # θ = [S⁻¹ A S | S⁻¹ (I − A)(c − t)] with S = diag(W/2, H/2), t = (W/2, H/2).
    linear = A * scale.view(1, 1, 2) / scale.view(1, 2, 1)
    offset = (centre - scale) - (A @ (centre - scale).unsqueeze(-1)).squeeze(-1)
    theta = torch.cat([linear, (offset / scale).unsqueeze(-1)], dim=2)
    grid = F.affine_grid(theta, [batch, channels + 1, height, width], align_corners=False)
    warped = F.grid_sample(canvas, grid, mode="bilinear", padding_mode="zeros", align_corners=False)
    colour, weight = warped[:, :channels], warped[:, channels:]
    keep = weight >= coverage
    # Dividing by the coverage undoes the blend with the zero padding at the warped patch's border.
    colour = (colour / weight.clamp_min(1e-6)).clamp(0.0, 1.0)
    return torch.where(keep, colour, images)

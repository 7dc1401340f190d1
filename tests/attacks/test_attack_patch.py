"""Patch size, placement, eq. 1 application and the random affine transform."""

from __future__ import annotations

import pytest
import torch

from edpa.attacks.patch import (
    DEFAULT_AREA_FRACTION,
    PatchError,
    apply_patch,
    patch_mask,
    patch_side,
    random_top_left,
)
from edpa.attacks.transforms import apply_patch_affine, random_affine_matrices

torch.set_num_threads(1)


def test_patch_side_is_floor_of_sqrt_area():
    assert patch_side(224, 224) == 50  # the paper's 50x50 on 224x224 with the default fraction
    assert patch_side(224, 224, 0.0498) == 49  # int() floors sqrt(2498.8) = 49.99
    assert patch_side(224, 224, 0.02) == int((224 * 224 * 0.02) ** 0.5) == 31
    assert patch_side(128, 256, 0.1) == int((128 * 256 * 0.1) ** 0.5) == 57
    assert DEFAULT_AREA_FRACTION == 0.05


@pytest.mark.parametrize("fraction", [0.0, -0.1, 1.5, float("nan")])
def test_patch_side_rejects_bad_fraction(fraction):
    with pytest.raises(PatchError, match="area_fraction"):
        patch_side(224, 224, fraction)


def test_patch_side_rejects_patch_that_does_not_fit():
    with pytest.raises(PatchError, match="does not fit"):
        patch_side(10, 200, 0.9)  # sqrt(1800) = 42 > 10 rows


def _loop_apply(images, patch, corners):
    """Independent reference: explicit per-pixel copy."""
    out = images.clone()
    h, w = patch.shape[1:]
    for b in range(images.shape[0]):
        r0, c0 = int(corners[b, 0]), int(corners[b, 1])
        for i in range(h):
            for j in range(w):
                out[b, :, r0 + i, c0 + j] = patch[:, i, j]
    return out


def test_apply_patch_changes_exactly_the_patch_region_per_sample():
    g = torch.Generator().manual_seed(0)
    images = torch.rand(3, 3, 12, 10, generator=g)
    patch = torch.rand(3, 4, 3, generator=g)
    corners = torch.tensor([[0, 0], [8, 7], [3, 5]])  # includes both extreme positions
    out = apply_patch(images, patch, corners)
    assert torch.equal(out, _loop_apply(images, patch, corners))
    mask = patch_mask(3, (12, 10), (4, 3), corners)
    assert mask.shape == (3, 1, 12, 10) and mask.dtype == torch.bool
    assert mask.sum().item() == 3 * 4 * 3
    # Outside the mask: bit-identical to the input; inside: bit-identical to the patch.
    assert torch.equal(out[~mask.expand_as(out)], images[~mask.expand_as(images)])
    for b, (r, c) in enumerate(corners.tolist()):
        assert torch.equal(out[b, :, r:r + 4, c:c + 3], patch)
    # eq. 1 literally: (1 − p) ⊙ v + p ⊙ δ with δ pasted onto a canvas.
    p = mask.float()
    canvas = _loop_apply(torch.zeros_like(images), patch, corners)
    assert torch.allclose(out, (1 - p) * images + p * canvas, atol=0, rtol=0)


def test_apply_patch_single_pair_applies_to_all_images():
    images = torch.rand(2, 3, 8, 8, generator=torch.Generator().manual_seed(1))
    patch = torch.ones(3, 2, 2)
    out = apply_patch(images, patch, (5, 1))
    assert torch.equal(out, _loop_apply(images, patch, torch.tensor([[5, 1], [5, 1]])))


def test_apply_patch_is_differentiable_in_patch_and_images():
    g = torch.Generator().manual_seed(2)
    images = torch.rand(2, 3, 6, 6, generator=g).requires_grad_(True)
    patch = torch.rand(3, 2, 2, generator=g).requires_grad_(True)
    weights = torch.rand(2, 3, 6, 6, generator=g)
    corners = torch.tensor([[0, 0], [4, 3]])
    (apply_patch(images, patch, corners) * weights).sum().backward()
    expected_patch_grad = weights[0, :, 0:2, 0:2] + weights[1, :, 4:6, 3:5]
    assert torch.allclose(patch.grad, expected_patch_grad)
    mask = patch_mask(2, (6, 6), (2, 2), corners).expand(2, 3, 6, 6)
    assert torch.equal(images.grad, torch.where(mask, 0.0, weights))


@pytest.mark.parametrize(
    "images, patch, top_left, message",
    [
        (torch.rand(1, 3, 8, 8), torch.rand(3, 9, 2), (0, 0), "does not fit"),
        (torch.rand(1, 3, 8, 8), torch.rand(3, 4, 4), (5, 0), r"does not fit"),
        (torch.rand(1, 3, 8, 8), torch.rand(3, 4, 4), (-1, 0), r"does not fit"),
        (torch.rand(2, 3, 8, 8), torch.rand(3, 4, 4), torch.tensor([[0, 0], [0, 5]]), r"sample 1"),
        (torch.rand(1, 3, 8, 8), torch.rand(1, 4, 4), (0, 0), "channels"),
        (torch.rand(3, 8, 8), torch.rand(3, 4, 4), (0, 0), r"\[B, C, H, W\]"),
        (torch.rand(1, 3, 8, 8), torch.rand(4, 4), (0, 0), r"\[C, h, w\]"),
        (torch.rand(1, 3, 8, 8), torch.rand(3, 4, 4) + 1.0, (0, 0), r"outside \[0, 1\]"),
        (torch.rand(1, 3, 8, 8) - 1.0, torch.rand(3, 4, 4), (0, 0), r"outside \[0, 1\]"),
        (torch.rand(1, 3, 8, 8), torch.full((3, 4, 4), float("nan")), (0, 0), "NaN"),
        (torch.rand(1, 3, 8, 8), torch.rand(3, 4, 4), torch.tensor([[0.0, 0.0]]), "integers"),
        (torch.rand(2, 3, 8, 8), torch.rand(3, 4, 4), torch.zeros(3, 2, dtype=torch.long), r"\[B, 2\]"),
        (torch.rand(1, 3, 8, 8), torch.randint(0, 2, (3, 4, 4)), (0, 0), "floating-point"),
    ],
)
def test_apply_patch_rejects_bad_input(images, patch, top_left, message):
    with pytest.raises(PatchError, match=message):
        apply_patch(images, patch, top_left)


def test_random_top_left_is_uniform_over_fitting_positions_and_seeded():
    corners = random_top_left(4000, (10, 7), (4, 3), torch.Generator().manual_seed(3))
    assert corners.shape == (4000, 2) and corners.dtype == torch.long
    rows, cols = corners[:, 0], corners[:, 1]
    assert set(rows.tolist()) == set(range(0, 7)) and set(cols.tolist()) == set(range(0, 5))
    counts = torch.bincount(rows * 5 + cols, minlength=35).float()
    assert counts.min() > 0.5 * counts.mean() and counts.max() < 1.5 * counts.mean()
    again = random_top_left(4000, (10, 7), (4, 3), torch.Generator().manual_seed(3))
    assert torch.equal(corners, again)
    other = random_top_left(4000, (10, 7), (4, 3), torch.Generator().manual_seed(4))
    assert not torch.equal(corners, other)


def test_random_top_left_rejects_patch_larger_than_image():
    with pytest.raises(PatchError, match="does not fit"):
        random_top_left(2, (8, 8), (9, 3), torch.Generator().manual_seed(0))


def test_affine_identity_equals_apply_patch():
    g = torch.Generator().manual_seed(5)
    images, patch = torch.rand(3, 3, 20, 16, generator=g), torch.rand(3, 5, 4, generator=g)
    corners = random_top_left(3, (20, 16), (5, 4), g)
    eye = torch.eye(2).expand(3, 2, 2)
    assert torch.allclose(apply_patch_affine(images, patch, corners, eye), apply_patch(images, patch, corners),
                          atol=1e-5)


def test_affine_rotation_keeps_centre_and_area_and_is_differentiable():
    images = torch.zeros(1, 3, 64, 64)
    patch = torch.ones(3, 16, 16).requires_grad_(True)
    angle = torch.tensor(0.4)
    rotation = torch.tensor([[torch.cos(angle), -torch.sin(angle)], [torch.sin(angle), torch.cos(angle)]])
    out = apply_patch_affine(images, patch, torch.tensor([[20, 24]]), rotation.unsqueeze(0))
    covered = out[0, 0] > 0.5
    area = covered.sum().item()
    assert abs(area - 256) < 0.1 * 256  # a rotation preserves area
    rows, cols = torch.nonzero(covered, as_tuple=True)
    assert abs(rows.float().mean().item() - 28.0) < 1.0 and abs(cols.float().mean().item() - 32.0) < 1.0
    assert not torch.equal(covered, apply_patch(images, patch.detach(), (20, 24))[0, 0] > 0.5)
    out.sum().backward()
    assert patch.grad is not None and patch.grad.abs().sum() > 0


def test_random_affine_matrices_match_wang_et_al_ranges():
    matrices = random_affine_matrices(5000, torch.Generator().manual_seed(6))
    eye = torch.eye(2)
    identity = (matrices - eye).abs().amax(dim=(1, 2)) < 1e-7
    assert 0.17 < identity.float().mean().item() < 0.23  # p(identity) = 0.2
    # S(shx, shy) @ R(θ): det = 1 − shx·shy, |shx|, |shy| <= 0.2
    det = torch.linalg.det(matrices)
    assert det.min() >= 1 - 0.04 - 1e-6 and det.max() <= 1 + 0.04 + 1e-6
    again = random_affine_matrices(5000, torch.Generator().manual_seed(6))
    assert torch.equal(matrices, again)

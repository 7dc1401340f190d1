"""Adversarial patches: size, placement, application (the paper's eq. 1) and patch files.

A patch is a float tensor ``[C, h, w]`` in [0, 1]; images are ``[B, C, H, W]`` in [0, 1]. Applying a patch
replaces the pixels under a binary mask ``p`` (eq. 1):

    v ⊕ δ = (1 − p) ⊙ v + p ⊙ δ

Patch files are safetensors (one tensor per camera, string metadata) with a PNG per camera beside them for
looking at. Nothing here ever unpickles: ``load_patches`` refuses any file that is not safetensors.

Example::

    >>> images = torch.rand(4, 3, 224, 224)
    >>> side = patch_side(224, 224)                      # 50 for the default area fraction
    >>> patch = torch.rand(3, side, side)
    >>> top_left = random_top_left(4, (224, 224), (side, side), torch.Generator().manual_seed(0))
    >>> adv = apply_patch(images, patch, top_left)       # [4, 3, 224, 224], differentiable in patch
"""

from __future__ import annotations

import math
import os
from collections.abc import Mapping, Sequence
from pathlib import Path

import torch

from edpa.io import atomic_path, read_safetensors, safetensors_problem, write_safetensors  # noqa: F401  (safetensors_problem re-exported)

__all__ = [
    "DEFAULT_AREA_FRACTION",
    "PatchError",
    "PatchFileError",
    "patch_side",
    "validate_images",
    "validate_patch",
    "random_top_left",
    "patch_mask",
    "apply_patch",
    "save_patches",
    "load_patches",
    "patch_png_path",
    "safetensors_problem",
]

# The paper's (and Wang et al.'s) 50x50 patch on a 224x224 frame. 2500 / 50176 = 0.0498, but the side is
# int(sqrt(H·W·fraction)) (floored, as in the authors' code), and 0.0498 floors to 49; 0.05 gives 50.
DEFAULT_AREA_FRACTION = 0.05


class PatchError(ValueError):
    """A patch, image batch or placement that cannot be used (wrong shape, range, NaN, does not fit)."""


class PatchFileError(PatchError):
    """A patch file that is not a valid safetensors patch file."""


def patch_side(height: int, width: int, area_fraction: float = DEFAULT_AREA_FRACTION) -> int:
    """Side of a square patch covering ``area_fraction`` of an ``height x width`` image.

    ``int(sqrt(H * W * area_fraction))``, as the authors' EDPA code sizes its patch: 50 for 224x224 at the
    default 0.05 (the paper's 50x50); a fraction, not a side, so other resolutions and the paper's
    patch-size ablation (2 %, 4 %, 8 %, 10 %) scale.
    """
    if not (isinstance(height, int) and isinstance(width, int)) or height < 1 or width < 1:
        raise PatchError(f"image height and width must be positive integers, got {height!r} x {width!r}")
    if not (0.0 < float(area_fraction) <= 1.0) or math.isnan(float(area_fraction)):
        raise PatchError(f"area_fraction must be in (0, 1], got {area_fraction!r}")
    side = int(math.sqrt(height * width * float(area_fraction)))
    if side < 1:
        raise PatchError(
            f"area_fraction={area_fraction} of a {height}x{width} image is less than one pixel"
        )
    if side > min(height, width):
        raise PatchError(
            f"a square patch of area fraction {area_fraction} ({side}x{side}) does not fit a "
            f"{height}x{width} image"
        )
    return side


def _check_range(tensor: torch.Tensor, name: str) -> None:
    if not tensor.is_floating_point():
        raise PatchError(f"{name} must be a floating-point tensor in [0, 1], got dtype {tensor.dtype}")
    if tensor.numel() == 0:
        raise PatchError(f"{name} is empty (shape {tuple(tensor.shape)})")
    detached = tensor.detach()
    if not bool(torch.isfinite(detached).all()):
        raise PatchError(f"{name} contains NaN or infinite values")
    low, high = float(detached.min()), float(detached.max())
    if low < 0.0 or high > 1.0:
        raise PatchError(f"{name} has values outside [0, 1] (min {low:.4g}, max {high:.4g})")


def validate_images(images: torch.Tensor, name: str = "images") -> None:
    """Raise :class:`PatchError` unless ``images`` is a finite float ``[B, C, H, W]`` tensor in [0, 1]."""
    if not isinstance(images, torch.Tensor):
        raise PatchError(f"{name} must be a torch.Tensor, got {type(images).__name__}")
    if images.dim() != 4:
        raise PatchError(f"{name} must have shape [B, C, H, W], got {tuple(images.shape)}")
    _check_range(images, name)


def validate_patch(patch: torch.Tensor, name: str = "patch", channels: int | None = None) -> None:
    """Raise :class:`PatchError` unless ``patch`` is a finite float ``[C, h, w]`` tensor in [0, 1]."""
    if not isinstance(patch, torch.Tensor):
        raise PatchError(f"{name} must be a torch.Tensor, got {type(patch).__name__}")
    if patch.dim() != 3:
        raise PatchError(f"{name} must have shape [C, h, w], got {tuple(patch.shape)}")
    if channels is not None and patch.shape[0] != channels:
        raise PatchError(f"{name} has {patch.shape[0]} channels, expected {channels}")
    _check_range(patch, name)


def _check_fits(image_hw: tuple[int, int], patch_hw: tuple[int, int]) -> None:
    (height, width), (h, w) = image_hw, patch_hw
    if h < 1 or w < 1:
        raise PatchError(f"patch size must be positive, got {h}x{w}")
    if h > height or w > width:
        raise PatchError(f"patch of {h}x{w} pixels does not fit in a {height}x{width} image")


def random_top_left(
    batch: int,
    image_hw: tuple[int, int],
    patch_hw: tuple[int, int],
    generator: torch.Generator,
    device: torch.device | str | None = None,
) -> torch.Tensor:
    """Top-left corners ``LongTensor[batch, 2]`` of (row, col), uniform over every position where the
    patch fits entirely (rows 0..H-h, cols 0..W-w inclusive), drawn from ``generator``.

    Drawn on the generator's device (CPU generators keep results identical across devices), then moved to
    ``device``.
    """
    if batch < 1:
        raise PatchError(f"batch must be positive, got {batch}")
    _check_fits(tuple(image_hw), tuple(patch_hw))
    (height, width), (h, w) = image_hw, patch_hw
    rows = torch.randint(0, height - h + 1, (batch,), generator=generator, device=generator.device)
    cols = torch.randint(0, width - w + 1, (batch,), generator=generator, device=generator.device)
    corners = torch.stack([rows, cols], dim=1)
    return corners.to(device) if device is not None else corners


def _corners(top_left, batch: int, image_hw, patch_hw, device, check: bool = True) -> torch.Tensor:
    """Normalise ``top_left`` to ``LongTensor[B, 2]`` and (``check``) verify every patch fits."""
    if isinstance(top_left, torch.Tensor):
        if top_left.is_floating_point() or top_left.is_complex():
            raise PatchError(f"top_left must hold integers, got dtype {top_left.dtype}")
        corners = top_left.to(device=device, dtype=torch.long)
        if corners.shape == (2,):
            corners = corners.expand(batch, 2)
        elif corners.shape != (batch, 2):
            raise PatchError(
                f"top_left must be one (row, col) pair or a [B, 2] tensor with B={batch}, "
                f"got shape {tuple(corners.shape)}"
            )
    elif isinstance(top_left, Sequence) and len(top_left) == 2 and all(
        isinstance(v, int) and not isinstance(v, bool) for v in top_left
    ):
        corners = torch.tensor([top_left], dtype=torch.long, device=device).expand(batch, 2)
    else:
        raise PatchError(f"top_left must be a (row, col) pair of ints or a LongTensor [B, 2], got {top_left!r}")
    _check_fits(tuple(image_hw), tuple(patch_hw))
    if not check:  # corners from random_top_left fit by construction; skip the device sync
        return corners
    (height, width), (h, w) = image_hw, patch_hw
    rows, cols = corners[:, 0], corners[:, 1]
    bad = (rows < 0) | (cols < 0) | (rows + h > height) | (cols + w > width)
    if bool(bad.any()):
        index = int(torch.nonzero(bad)[0, 0])
        raise PatchError(
            f"patch of {h}x{w} at top_left (row {int(rows[index])}, col {int(cols[index])}) for sample "
            f"{index} does not fit in a {height}x{width} image"
        )
    return corners


def patch_mask(
    batch: int, image_hw: tuple[int, int], patch_hw: tuple[int, int], top_left, device=None
) -> torch.Tensor:
    """The binary mask ``p`` of eq. 1 as ``BoolTensor[B, 1, H, W]`` (True under the patch)."""
    corners = _corners(top_left, batch, image_hw, patch_hw, device)
    (height, width), (h, w) = image_hw, patch_hw
    rows = torch.arange(height, device=corners.device).view(1, height, 1)
    cols = torch.arange(width, device=corners.device).view(1, 1, width)
    r0, c0 = corners[:, 0].view(-1, 1, 1), corners[:, 1].view(-1, 1, 1)
    inside = (rows >= r0) & (rows < r0 + h) & (cols >= c0) & (cols < c0 + w)
    return inside.unsqueeze(1)


def apply_patch(
    images: torch.Tensor, patch: torch.Tensor, top_left, check: bool = True
) -> torch.Tensor:
    """Paste ``patch`` into every image: eq. 1, ``v ⊕ δ = (1 − p) ⊙ v + p ⊙ δ`` with a binary mask ``p``.

    Arguments:
        images (Tensor): ``[B, C, H, W]`` in [0, 1].
        patch (Tensor): ``[C, h, w]`` in [0, 1], same dtype/device as ``images``.
        top_left: ``(row, col)`` for the whole batch, or ``LongTensor[B, 2]`` (one corner per image).
        check (bool): validate ranges, finiteness and that every corner fits (default True). The attacks
            validate their frames once per minibatch and draw corners that fit, and pass False inside their
            loops to avoid device syncs per step.

    Returns:
        ``[B, C, H, W]``: pixels under the mask equal the patch exactly, all others equal ``images``
        exactly. Differentiable with respect to ``patch`` and ``images``.
    """
    if check:
        validate_images(images)
        validate_patch(patch, channels=images.shape[1])
    elif images.dim() != 4 or patch.dim() != 3 or patch.shape[0] != images.shape[1]:
        raise PatchError(f"images {tuple(images.shape)} and patch {tuple(patch.shape)} do not match")
    batch, _, height, width = images.shape
    h, w = patch.shape[1:]
    corners = _corners(top_left, batch, (height, width), (h, w), images.device, check=check)
    # Pure index arithmetic (no Python loop over samples): rows/cols of every patch pixel, per sample.
    sample = torch.arange(batch, device=images.device).view(batch, 1, 1)
    rows = corners[:, 0].view(batch, 1, 1) + torch.arange(h, device=images.device).view(1, h, 1)
    cols = corners[:, 1].view(batch, 1, 1) + torch.arange(w, device=images.device).view(1, 1, w)
    out = images.clone()
    # Advanced indices around a slice put the indexed dims first: the target view is [B, h, w, C].
    out[sample, :, rows, cols] = patch.to(images.dtype).permute(1, 2, 0)
    return out


# ----------------------------------------------------------------------------------------------- files


def patch_png_path(path: str | os.PathLike, camera: str) -> Path:
    """Where :func:`save_patches` writes the PNG preview of one camera's patch: ``<stem>.<camera>.png``."""
    path = Path(path)
    return path.with_name(f"{path.stem}.{camera}.png")


def _check_camera_name(camera) -> None:
    if not isinstance(camera, str) or not camera or any(c in camera for c in "/\\\0") or camera.startswith("."):
        raise PatchFileError(f"camera name must be a plain non-empty string, got {camera!r}")


def save_patches(
    path: str | os.PathLike,
    patches: Mapping[str, torch.Tensor],
    metadata: Mapping[str, str] | None = None,
    png: bool = True,
) -> list[Path]:
    """Write ``{camera: Tensor[3, h, w]}`` to a safetensors file (atomically) plus one PNG per camera.

    Arguments:
        path: the ``.safetensors`` file to write.
        patches: camera name -> patch ``[3, h, w]`` in [0, 1].
        metadata: string -> string, stored in the safetensors header (e.g. method, victim, seed).
        png (bool): also write ``<stem>.<camera>.png`` beside the file (default True).

    Returns:
        The paths written, the safetensors file first.
    """
    from PIL import Image

    path = Path(path)
    if not patches:
        raise PatchFileError("no patches to save")
    metadata = dict(metadata or {})
    for key, value in metadata.items():
        if not isinstance(key, str) or not isinstance(value, str):
            raise PatchFileError(f"metadata must map str to str, got {key!r}: {value!r}")
    tensors = {}
    for camera, patch in patches.items():
        _check_camera_name(camera)
        try:
            validate_patch(patch, name=f"patch for camera {camera!r}", channels=3)
        except PatchError as error:
            raise PatchFileError(str(error)) from None
        tensors[camera] = patch.detach().to("cpu", torch.float32).contiguous().clone()

    write_safetensors(path, tensors, metadata)
    written = [path]
    if png:
        for camera, patch in tensors.items():
            pixels = (patch.permute(1, 2, 0) * 255.0).round().to(torch.uint8).numpy()
            target = patch_png_path(path, camera)
            with atomic_path(target) as tmp:
                Image.fromarray(pixels, mode="RGB").save(tmp, format="PNG")
            written.append(target)
    return written


def load_patches(path: str | os.PathLike) -> tuple[dict[str, torch.Tensor], dict[str, str]]:
    """Read a patch file written by :func:`save_patches`.

    Refuses anything that is not safetensors (a pickle, ``torch.save`` output, an image) without
    unpickling it, and checks every tensor is ``[3, h, w]``, floating point, finite and in [0, 1].

    Returns:
        ``({camera: Tensor[3, h, w] float32}, metadata)``.
    """
    path = Path(path)
    patches, metadata = read_safetensors(path, PatchFileError, "patch file", items="patches")
    for camera, patch in patches.items():
        if patch.dim() != 3 or patch.shape[0] != 3:
            raise PatchFileError(
                f"patch {camera!r} in {path} has shape {tuple(patch.shape)}, expected [3, h, w]"
            )
        try:
            validate_patch(patch, name=f"patch {camera!r} in {path}", channels=3)
        except PatchError as error:
            raise PatchFileError(str(error)) from None
        patches[camera] = patch.to(torch.float32)
    return patches, metadata

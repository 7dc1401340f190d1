"""Training-time image augmentation applied before `embed_images`."""

from __future__ import annotations

import torch
import torch.nn.functional as F


def random_shift(
    images: torch.Tensor, max_shift: int, generator: torch.Generator | None = None
) -> torch.Tensor:
    """Shift each image by an integer offset in [-max_shift, max_shift] along each axis (DrQ-style).

    The image is padded by replicating its border and cropped back to its size at a random offset, so no
    black borders appear. `images`: `[B, C, H, W]`; one offset pair per image, drawn from `generator`
    (the global torch generator when None).
    """
    if images.ndim != 4:
        raise ValueError(f"random_shift expects [B, C, H, W] images, got shape {tuple(images.shape)}")
    if max_shift < 0:
        raise ValueError(f"max_shift must be >= 0, got {max_shift}")
    if max_shift == 0:
        return images
    height, width = images.shape[-2:]
    padded = F.pad(images, (max_shift, max_shift, max_shift, max_shift), mode="replicate")
    offsets = torch.randint(0, 2 * max_shift + 1, (images.shape[0], 2), generator=generator).tolist()
    # One slice per image: far cheaper on CPU than a gather with broadcast index tensors.
    return torch.stack(
        [image[:, dy : dy + height, dx : dx + width] for image, (dy, dx) in zip(padded, offsets)]
    )

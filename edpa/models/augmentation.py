"""Training-time image augmentation applied before `embed_images`."""

from __future__ import annotations

import torch
import torch.nn.functional as F

RANDOM_ERASING_MIN_AREA = 0.02  # smallest erased fraction of the image (Zhong et al.'s s_l)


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


def random_erasing(
    images: torch.Tensor,
    probability: float,
    max_area: float,
    min_area: float = RANDOM_ERASING_MIN_AREA,
    aspect_ratio: tuple[float, float] = (0.3, 3.3),
    generator: torch.Generator | None = None,
) -> torch.Tensor:
    """Random Erasing (Zhong et al., "Random Erasing Data Augmentation", AAAI 2020), per image.

    With `probability`, one rectangle of each image is replaced by per-pixel uniform noise in [0, 1]; its area
    is a uniform fraction in [min_area, max_area] of the image and its aspect ratio log-uniform in
    `aspect_ratio` (the paper's and torchvision's ranges, except the area's upper end). Other images pass
    unchanged. `images`: `[B, C, H, W]` in [0, 1]; draws from `generator` (the global torch generator when
    None), none at all when `probability` is 0, so an unaugmented run's random stream is unchanged.
    """
    if images.ndim != 4:
        raise ValueError(f"random_erasing expects [B, C, H, W] images, got shape {tuple(images.shape)}")
    if not 0.0 <= probability <= 1.0:
        raise ValueError(f"probability must be in [0, 1], got {probability}")
    if not 0.0 < min_area <= max_area < 1.0:
        raise ValueError(f"need 0 < min_area <= max_area < 1, got {min_area}, {max_area}")
    if probability == 0.0:
        return images
    batch, channels, height, width = images.shape
    erased = images.clone()
    chosen = torch.rand(batch, generator=generator) < probability
    log_ratio = torch.tensor(aspect_ratio).log()
    for index in torch.nonzero(chosen).flatten().tolist():
        area = height * width * (min_area + (max_area - min_area) * torch.rand(1, generator=generator).item())
        ratio = float(torch.exp(log_ratio[0] + (log_ratio[1] - log_ratio[0]) * torch.rand(1, generator=generator)))
        box_h = min(height, max(1, round((area * ratio) ** 0.5)))
        box_w = min(width, max(1, round((area / ratio) ** 0.5)))
        top = int(torch.randint(0, height - box_h + 1, (1,), generator=generator))
        left = int(torch.randint(0, width - box_w + 1, (1,), generator=generator))
        noise = torch.rand(channels, box_h, box_w, generator=generator).to(images)
        erased[index, :, top : top + box_h, left : left + box_w] = noise
    return erased

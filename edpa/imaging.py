"""Frame resizing shared by the demo loader and the rollout wrapper, so that training and evaluation frames
go through the same filter (the camera renders at `env.render_size`, policies see `env.image_size`)."""

from __future__ import annotations

import numpy as np
import torch


def resize_frames(frames: np.ndarray, size: int) -> np.ndarray:
    """(T, H, W, 3) uint8 -> (T, size, size, 3), area-averaged; a no-op at the stored size."""
    if frames.shape[1] == size and frames.shape[2] == size:
        return frames
    tensor = torch.from_numpy(np.ascontiguousarray(frames)).permute(0, 3, 1, 2).float()
    tensor = torch.nn.functional.interpolate(tensor, size=(size, size), mode="area")
    return tensor.round().clamp(0, 255).to(torch.uint8).permute(0, 2, 3, 1).numpy()

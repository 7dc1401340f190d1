"""A tiny victim for the defense tests: a ViT-ish ``vision_encoder``, a linear ``vision_projector``
(``embed_images`` looks both up at call time, as the real families do), an ``nn.Embedding`` text
embedding, plus a stand-in "LVLM" module the fine-tuning must never touch. No edpa.models, no downloads.

(Uniquely named, not conftest.py, so test files can import it without clashing with other directories.)
"""

from __future__ import annotations

import math

import torch
import torch.nn as nn
import torch.nn.functional as F

INSTRUCTIONS = ("pick up the bowl", "open the drawer", "put the cheese in the basket")


class TinyViT(nn.Module):
    def __init__(self, image_size: int = 32, width: int = 16, patch: int = 8):
        super().__init__()
        self.patchify = nn.Conv2d(3, width, patch, stride=patch)
        self.position = nn.Parameter(torch.zeros(1, (image_size // patch) ** 2, width))
        self.attention = nn.MultiheadAttention(width, num_heads=2, batch_first=True)
        self.norm = nn.LayerNorm(width)

    def forward(self, images):
        tokens = self.patchify(images * 2.0 - 1.0).flatten(2).transpose(1, 2) + self.position
        return self.norm(tokens + self.attention(tokens, tokens, tokens, need_weights=False)[0])


class DefenseVictim(nn.Module):
    def __init__(self, cameras=("agentview",), image_size: int = 32, width: int = 16, dim: int = 24, seed: int = 0):
        super().__init__()
        self.cameras, self.image_size = tuple(cameras), image_size
        self.vision_encoder = TinyViT(image_size, width)
        self.vision_projector = nn.Linear(width, dim)
        self.token_embedding = nn.Embedding(128, dim, padding_idx=0)
        self.language_model = nn.Linear(dim, dim)  # stands in for the LVLM: never trained
        g = torch.Generator().manual_seed(seed)
        with torch.no_grad():
            for param in self.parameters():
                fan_in = param[0].numel() if param.dim() > 1 else param.numel()
                param.copy_(torch.randn(param.shape, generator=g) / math.sqrt(max(1, fan_in)))
        self.eval()

    def embed_images(self, images):
        return self.vision_projector(self.vision_encoder(images))

    def embed_text(self, instructions):
        codes = [[ord(c) % 127 + 1 for c in t] for t in instructions]
        ids = torch.zeros(len(codes), max(map(len, codes)), dtype=torch.long)
        for row, c in enumerate(codes):
            ids[row, : len(c)] = torch.tensor(c)
        return self.token_embedding(ids), ids != 0


class Frames:
    """``__call__(generator)`` -> a batch of smooth random frames from a fixed pool."""

    def __init__(self, cameras=("agentview",), size: int = 32, count: int = 40, batch_size: int = 4, seed: int = 0):
        g = torch.Generator().manual_seed(seed)
        self.cameras, self.batch_size, self.count = tuple(cameras), batch_size, count
        self.frames = {
            c: F.interpolate(torch.rand(count, 3, 4, 4, generator=g), size=(size, size), mode="bilinear",
                             align_corners=False).clamp(0, 1)
            for c in self.cameras
        }

    def batch(self, index):
        out = {c: self.frames[c][index] for c in self.cameras}
        out["instruction"] = [INSTRUCTIONS[i % len(INSTRUCTIONS)] for i in index.tolist()]
        return out

    def __call__(self, generator):
        return self.batch(torch.randint(0, self.count, (self.batch_size,), generator=generator))

"""Tiny fake victims and frame samplers for the attack tests (no edpa.models, no downloads).

(A uniquely named module, not conftest.py, so test files can import it without clashing with other
test directories' conftest modules.)

The fake victim is ViT-ish: an 8x8 patchify conv, learned position embeddings and one self-attention
layer (so patch tokens interact, as in a real encoder), a linear projector; ``embed_text`` is an
``nn.Embedding`` over character codes with padding; an OpenVLA-like action head gives unimodal ``[B, 7, 256]``
logits, and a continuous head gives normalised action chunks.
"""

from __future__ import annotations

import math

import torch
import torch.nn as nn
import torch.nn.functional as F

torch.set_num_threads(1)

INSTRUCTIONS = (
    "pick up the black bowl",
    "open the top drawer and put the bowl inside",
    "push the plate",
    "put the cream cheese in the bowl",
)


def _init_(module: nn.Module, generator: torch.Generator) -> None:
    """Re-initialise every parameter from ``generator`` (fan-in scaled normal; biases small)."""
    with torch.no_grad():
        for name, param in module.named_parameters():
            fan_in = param[0].numel() if param.dim() > 1 else param.numel()
            scale = 0.02 if name.endswith("bias") else 1.0 / math.sqrt(max(1, fan_in))
            param.copy_(torch.randn(param.shape, generator=generator) * scale)


class TinyEncoder(nn.Module):
    def __init__(self, image_size: int, width: int, patch: int = 8):
        super().__init__()
        self.patchify = nn.Conv2d(3, width, patch, stride=patch)
        tokens = (image_size // patch) ** 2
        self.position = nn.Parameter(torch.zeros(1, tokens, width))
        self.attention = nn.MultiheadAttention(width, num_heads=2, batch_first=True)
        self.mlp = nn.Sequential(nn.Linear(width, 2 * width), nn.GELU(), nn.Linear(2 * width, width))

    def forward(self, images: torch.Tensor) -> torch.Tensor:
        tokens = self.patchify(images * 2.0 - 1.0).flatten(2).transpose(1, 2) + self.position
        tokens = tokens + self.attention(tokens, tokens, tokens, need_weights=False)[0]
        return tokens + self.mlp(tokens)


class FakeVictim(nn.Module):
    """Implements the victim interface the attacks code against."""

    def __init__(self, image_size: int = 32, cameras=("agentview",), width: int = 16, dim: int = 24,
                 chunk: int = 4, seed: int = 0):
        super().__init__()
        self.cameras, self.image_size, self.chunk = tuple(cameras), image_size, chunk
        self.vision_encoder = TinyEncoder(image_size, width)
        self.vision_projector = nn.Linear(width, dim)
        self.token_embedding = nn.Embedding(128, dim, padding_idx=0)
        # The heads see a max over image tokens: position invariant, and a small patch can move it.
        self.action_head = nn.Linear(len(self.cameras) * dim + dim, 7)
        self.continuous_head = nn.Linear(len(self.cameras) * dim + dim, chunk * 7)
        _init_(self, torch.Generator().manual_seed(seed))
        self.register_buffer("bin_centers", torch.linspace(-1.0, 1.0, 256))
        self.eval()

    # E_v and E_t
    def embed_images(self, images: torch.Tensor) -> torch.Tensor:
        return self.vision_projector(self.vision_encoder(images))

    def embed_text(self, instructions):
        codes = [[ord(c) % 127 + 1 for c in text] for text in instructions]
        length = max(len(c) for c in codes)
        ids = torch.zeros(len(codes), length, dtype=torch.long)
        for row, c in enumerate(codes):
            ids[row, : len(c)] = torch.tensor(c)
        mask = ids != 0
        return self.token_embedding(ids), mask

    # the full-model parts UADA/UPA use
    def _features(self, batch) -> torch.Tensor:
        image = torch.cat([self.embed_images(batch[c]).amax(dim=1) for c in self.cameras], dim=-1)
        text, mask = self.embed_text(batch["instruction"])
        text = (text * mask.unsqueeze(-1)).sum(1) / mask.sum(1, keepdim=True)
        return torch.cat([image, text], dim=-1)

    def action_token_logits(self, batch) -> torch.Tensor:
        # Unimodal over the bins around a predicted normalised action, as a trained VLA's token head is.
        mean = torch.tanh(self.action_head(self._features(batch)))  # [B, 7]
        return -40.0 * (self.bin_centers.view(1, 1, -1) - mean.unsqueeze(-1)) ** 2

    def normalize_actions(self, raw: torch.Tensor) -> torch.Tensor:
        return raw.clamp(-1.0, 1.0)

    def action_to_bins(self, raw: torch.Tensor) -> torch.Tensor:
        return ((self.normalize_actions(raw) + 1.0) / 2.0 * 255.0).round().long()

    def predict_normalized_action_chunk(self, batch) -> torch.Tensor:
        return torch.tanh(self.continuous_head(self._features(batch))).view(-1, self.chunk, 7)


class ContinuousVictim(FakeVictim):
    """Like FakeVictim but without action tokens (a pi0 / OFT-like continuous head)."""

    action_token_logits = None
    action_to_bins = None


def smooth_frames(count: int, size: int, generator: torch.Generator) -> torch.Tensor:
    """Frames in [0, 1] with some spatial structure (upsampled low-resolution noise)."""
    low = torch.rand(count, 3, max(2, size // 8), max(2, size // 8), generator=generator)
    return F.interpolate(low, size=(size, size), mode="bilinear", align_corners=False).clamp(0.0, 1.0)


class FramePool:
    """A fixed pool of frames; ``__call__(generator)`` samples a batch from it (the data-layer contract)."""

    def __init__(self, cameras=("agentview",), size: int = 32, count: int = 48, batch_size: int = 4,
                 chunk: int = 4, seed: int = 0):
        g = torch.Generator().manual_seed(seed)
        self.cameras, self.batch_size = tuple(cameras), batch_size
        self.frames = {c: smooth_frames(count, size, g) for c in self.cameras}
        self.instructions = [INSTRUCTIONS[i % len(INSTRUCTIONS)] for i in range(count)]
        # Each action dimension keeps one sign across the pool (as a task's motion does), so "the opposite
        # extreme" is the same for most frames and a universal patch can reach it.
        signs = torch.where(torch.arange(7) % 2 == 0, 1.0, -1.0)
        self.actions = signs * (0.1 + 0.8 * torch.rand(count, chunk, 7, generator=g))
        self.proprio = torch.rand(count, 8, generator=g)

    def batch(self, index: torch.Tensor) -> dict:
        out = {c: self.frames[c][index] for c in self.cameras}
        out["instruction"] = [self.instructions[i] for i in index.tolist()]
        out["actions"] = self.actions[index]
        out["proprio"] = self.proprio[index]
        return out

    def __call__(self, generator: torch.Generator) -> dict:
        index = torch.randint(0, len(self.instructions), (self.batch_size,), generator=generator)
        return self.batch(index)

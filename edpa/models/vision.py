"""ViT patch encoders (E_v without its projector) built from transformers' vision models, random init.

The originals use timm ViTs (OpenVLA's DINOv2 + SigLIP) or big_vision's SigLIP (pi0). timm cannot be used
here: it hard-requires torchvision, which fails to import beside the CPU torch build ("operator
torchvision::nms does not exist"). transformers' `Dinov2Model` and `SiglipVisionModel` are the same
architectures, so they stand in for both.

Images enter in [0, 1] and are normalised inside `VisionEncoder.forward`, with each backbone's own
statistics, so that attacks and patches work in plain pixel space.
"""

from __future__ import annotations

import torch
from torch import nn
from transformers import Dinov2Config, Dinov2Model, SiglipVisionConfig, SiglipVisionModel

# Pixel statistics the pretrained originals expect: ImageNet for DINOv2, [-1, 1] for SigLIP.
_PIXEL_STATS = {
    "dinov2": ((0.485, 0.456, 0.406), (0.229, 0.224, 0.225)),
    "siglip": ((0.5, 0.5, 0.5), (0.5, 0.5, 0.5)),
}
BACKBONES_OF = {"siglip": ("siglip",), "dinov2": ("dinov2",), "dinosiglip": ("dinov2", "siglip")}


class VisionEncoder(nn.Module):
    """Patch features `[B, N, feature_dim]` of images `[B, 3, H, W]` in [0, 1].

    With "dinosiglip", both ViTs see the image and their patch features are concatenated per patch
    (feature_dim = 2 * width), as OpenVLA's fused encoder. DINOv2's CLS token is dropped: the projector
    and the attacks work on patch tokens only.
    """

    def __init__(
        self,
        backbone: str,
        image_size: int,
        patch_size: int,
        width: int,
        depth: int,
        heads: int,
        mlp_ratio: int,
    ) -> None:
        super().__init__()
        if backbone not in BACKBONES_OF:
            raise ValueError(f"unknown vision backbone {backbone!r}; choose one of {sorted(BACKBONES_OF)}")
        self.image_size = image_size
        self.num_patches = (image_size // patch_size) ** 2
        self.backbones = nn.ModuleDict()
        for name in BACKBONES_OF[backbone]:
            if name == "dinov2":
                self.backbones[name] = Dinov2Model(
                    Dinov2Config(
                        hidden_size=width,
                        num_hidden_layers=depth,
                        num_attention_heads=heads,
                        mlp_ratio=mlp_ratio,
                        image_size=image_size,
                        patch_size=patch_size,
                        use_mask_token=False,
                    )
                )
            else:
                self.backbones[name] = SiglipVisionModel(
                    SiglipVisionConfig(
                        hidden_size=width,
                        intermediate_size=mlp_ratio * width,
                        num_hidden_layers=depth,
                        num_attention_heads=heads,
                        image_size=image_size,
                        patch_size=patch_size,
                        vision_use_head=False,
                    )
                )
            mean, std = _PIXEL_STATS[name]
            self.register_buffer(f"{name}_mean", torch.tensor(mean).view(1, 3, 1, 1), persistent=False)
            self.register_buffer(f"{name}_std", torch.tensor(std).view(1, 3, 1, 1), persistent=False)
        self.feature_dim = width * len(self.backbones)

    def forward(self, images: torch.Tensor) -> torch.Tensor:
        features = []
        for name, model in self.backbones.items():
            pixels = (images - getattr(self, f"{name}_mean")) / getattr(self, f"{name}_std")
            hidden = model(pixel_values=pixels).last_hidden_state
            features.append(hidden[:, 1:] if name == "dinov2" else hidden)
        return features[0] if len(features) == 1 else torch.cat(features, dim=-1)

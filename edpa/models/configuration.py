"""One locked, typed configuration per victim family.

Every field has a documented default. `Config.from_dict` rejects an unknown key (naming it and the allowed
ones) and a value of the wrong type; `__post_init__` checks types and the constraints between fields, so a
bad configuration fails when it is built, not deep inside a forward pass.

Defaults are sized for CPU training (~1-4M parameters): a prototype two-camera policy at width 128 with
4 + 4 layers, 16 px patches on 128 px images, reached 93% on three LIBERO-spatial tasks.
"""

from __future__ import annotations

import dataclasses
import typing
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any, ClassVar

from edpa.models.augmentation import RANDOM_ERASING_MIN_AREA

VISION_BACKBONES = ("siglip", "dinov2", "dinosiglip")


@dataclass(frozen=True)
class PolicyConfig:
    """Fields shared by all families.

    Vision encoder (transformers `SiglipVisionModel` / `Dinov2Model`, random init):
        image_size: side of the square input images in pixels. Default 128.
        patch_size: ViT patch side in pixels; image_size must be a multiple. Default 16 (64 tokens per image).
        vision_backbone: "siglip", "dinov2", or "dinosiglip" (both, features concatenated per patch, as
            OpenVLA's fused DINOv2 + SigLIP encoder).
        vision_width: hidden size of each ViT. Default 128.
        vision_depth: transformer layers of each ViT. Default 4.
        vision_heads: attention heads of each ViT. Default 4.
        vision_mlp_ratio: ViT MLP width / hidden size. Default 4.
    Language backbone (transformers `LlamaModel` / `GemmaModel`, random init):
        backbone_width: hidden size d; image, text and action embeddings all live in this space. Default 128.
        backbone_depth: decoder layers. Default 4.
        backbone_heads: attention heads. Default 4.
        backbone_kv_heads: key/value heads (grouped-query attention when < backbone_heads).
        backbone_mlp_width: gated-MLP intermediate size. Default 512.
    Training:
        random_shift_pixels: maximum random shift (pad-and-crop, per image) of the training-time
            augmentation in `loss(batch, augment=True)`. Default 8 (at 128 px, as the prototype).
        random_erasing_prob: probability that each training camera image gets one rectangle of uniform noise
            (Random Erasing, Zhong et al. 2020) in `loss(batch, augment=True)`, after the shift. A deviation
            from the originals, whose pretraining on large, cluttered robot datasets makes them tolerate
            an occluding square (the paper's OpenVLA loses ~15-20 points to a random patch); small victims
            trained on 20 clean demos per task do not. Default 0.0 (off, the originals' recipes).
        random_erasing_max_area: largest erased fraction of the image (the smallest is 0.02). Default 0.1.
        init_seed: seed of the random weight initialisation. Default 0.
    """

    family: ClassVar[str] = ""

    image_size: int = 128
    patch_size: int = 16
    vision_backbone: str = "siglip"
    vision_width: int = 128
    vision_depth: int = 4
    vision_heads: int = 4
    vision_mlp_ratio: int = 4
    backbone_width: int = 128
    backbone_depth: int = 4
    backbone_heads: int = 4
    backbone_kv_heads: int = 4
    backbone_mlp_width: int = 512
    random_shift_pixels: int = 8
    random_erasing_prob: float = 0.0
    random_erasing_max_area: float = 0.1
    init_seed: int = 0

    def __post_init__(self) -> None:
        self._check_types()
        positive = [
            name
            for name in (
                "image_size",
                "patch_size",
                "vision_width",
                "vision_depth",
                "vision_heads",
                "vision_mlp_ratio",
                "backbone_width",
                "backbone_depth",
                "backbone_heads",
                "backbone_kv_heads",
                "backbone_mlp_width",
            )
            if getattr(self, name) <= 0
        ]
        if positive:
            raise ValueError(f"{type(self).__name__}: {', '.join(positive)} must be positive")
        if self.image_size % self.patch_size:
            raise ValueError(
                f"image_size {self.image_size} must be a multiple of patch_size {self.patch_size}"
            )
        if self.vision_backbone not in VISION_BACKBONES:
            raise ValueError(
                f"vision_backbone must be one of {VISION_BACKBONES}, got {self.vision_backbone!r}"
            )
        if self.vision_width % self.vision_heads:
            raise ValueError(
                f"vision_width {self.vision_width} must be divisible by vision_heads {self.vision_heads}"
            )
        if self.backbone_width % self.backbone_heads:
            raise ValueError(
                f"backbone_width {self.backbone_width} must be divisible by backbone_heads "
                f"{self.backbone_heads}"
            )
        if self.backbone_heads % self.backbone_kv_heads:
            raise ValueError(
                f"backbone_heads {self.backbone_heads} must be a multiple of backbone_kv_heads "
                f"{self.backbone_kv_heads}"
            )
        if not 0 <= self.random_shift_pixels < self.image_size // 2:
            raise ValueError(
                f"random_shift_pixels must lie in [0, image_size / 2), got {self.random_shift_pixels}"
            )
        if not 0.0 <= self.random_erasing_prob <= 1.0:
            raise ValueError(f"random_erasing_prob must lie in [0, 1], got {self.random_erasing_prob}")
        if not RANDOM_ERASING_MIN_AREA <= self.random_erasing_max_area < 1.0:
            raise ValueError(f"random_erasing_max_area must lie in [{RANDOM_ERASING_MIN_AREA}, 1), "
                             f"got {self.random_erasing_max_area}")

    @property
    def num_patches(self) -> int:
        """Image tokens per camera (N)."""
        return (self.image_size // self.patch_size) ** 2

    @property
    def head_dim(self) -> int:
        return self.backbone_width // self.backbone_heads

    def _check_types(self) -> None:
        hints = typing.get_type_hints(type(self))
        for field in dataclasses.fields(self):
            value = getattr(self, field.name)
            expected = hints[field.name]
            if expected is float and isinstance(value, int) and not isinstance(value, bool):
                object.__setattr__(self, field.name, float(value))  # 1 is a fine float
                continue
            # bool is an int subclass: an int field must not accept True.
            wrong_bool = expected is not bool and isinstance(value, bool)
            if wrong_bool or not isinstance(value, expected):
                raise TypeError(
                    f"{type(self).__name__}.{field.name} must be {expected.__name__}, "
                    f"got {type(value).__name__} {value!r}"
                )

    @classmethod
    def allowed_keys(cls) -> tuple[str, ...]:
        return tuple(field.name for field in dataclasses.fields(cls))

    @classmethod
    def from_dict(cls, data: Mapping[str, Any]) -> PolicyConfig:
        """Build from a mapping; keys not given keep their defaults. Unknown keys raise a KeyError."""
        if not isinstance(data, Mapping):
            raise TypeError(f"{cls.__name__}.from_dict needs a mapping, got {type(data).__name__}")
        allowed = cls.allowed_keys()
        unknown = [key for key in data if key not in allowed]
        if unknown:
            raise KeyError(f"unknown {cls.__name__} key(s) {unknown}; allowed keys: {list(allowed)}")
        return cls(**data)

    def to_dict(self) -> dict[str, Any]:
        return dataclasses.asdict(self)


def _check_proprio_fields(config: PolicyConfig) -> None:
    """The proprio-token fields shared by OpenVLAConfig and OpenVLAOFTConfig."""
    if not 0.0 <= config.proprio_dropout < 1.0:
        raise ValueError(f"proprio_dropout must be in [0, 1), got {config.proprio_dropout}")
    if config.proprio_dropout > 0.0 and not config.use_proprio:
        raise ValueError("proprio_dropout > 0 needs use_proprio: true (there is no proprio token to drop)")


@dataclass(frozen=True)
class OpenVLAConfig(PolicyConfig):
    """OpenVLA (Kim et al., 2024): agentview camera only; [BOS, image tokens, instruction, EOS] prefix to a
    causal Llama; the 7 action dimensions predicted one after the other as tokens (one of `action_bins`
    uniform bins over the normalised [-1, 1] range each), the bins appended after the text vocabulary.

    vision_backbone default "dinov2" (the distinctive half of OpenVLA's fused DINOv2 + SigLIP encoder;
    "dinosiglip" is the full fusion, ~40% slower to train at the default size), with OpenVLA's 2-layer GELU
    MLP projector. backbone_kv_heads default 4 = backbone_heads (multi-head attention, as Llama 2 7B).
    Additional fields:
        action_bins: bins (= action tokens) per action dimension. Default 256.
        decode_with_kv_cache: greedy decoding of the 7 action tokens reuses a key/value cache (one prefix
            pass, then one token per pass) instead of re-running the whole sequence 7 times; same actions,
            measured ~1.9x faster at batch 1 and ~4.8x at batch 32 (default size, one CPU thread).
            Default True.
        previous_token_noise: probability that each teacher-forced previous action token is replaced by a
            uniformly random bin in `loss(..., augment=True)`. With clean previous tokens a small model on few
            demos learns to read later dimensions off earlier ones (measured: gripper L1 0.02 teacher-forced,
            0.40 when decoding its own tokens) and fails in closed loop. Default 0.0 (OpenVLA's training).
        wrist_camera: also feed the wrist image (its tokens follow the agent-view tokens, same encoder), a
            deviation from OpenVLA, which sees the third-person view only. From one 64 px agent view a small
            model cannot tell how high the gripper is above the object and closes it early (measured
            session 6, README "Victims"). Default False (OpenVLA's design).
        use_proprio: feed the 8-d proprio state as one token after the image tokens (OFT's projector), a
            deviation from OpenVLA, which sees no proprio. Default False (OpenVLA's design).
        proprio_dropout: as OpenVLAOFTConfig's (the learned null token in training). Default 0.0.
        bin_label_sigma: standard deviation, in bins, of Gaussian soft targets over neighbouring action bins
            in `loss` (label smoothing that knows the bins are ordered, so a near miss costs less than a far
            one and neighbouring bins share what one demo teaches). Default 0.0: one-hot targets, OpenVLA's
            cross-entropy. The architecture, the decoding and the action-token logits UADA / UPA read are
            the same either way.
        chunk: actions decoded per inference, `7 * chunk` action tokens one after the other (each step's 7
            tokens follow the previous step's), executed open-loop. A deviation from OpenVLA, which decodes
            one action per step; it is action chunking (Zhao et al. 2023, as OFT's) kept autoregressive and
            discrete. Padded steps past an episode's end add no loss. UADA / UPA read the first step's 7
            tokens. Default 1 (OpenVLA's design).
        action_decoding: "argmax" (OpenVLA: each arm dimension is its greedy bin's centre) or "expected" (the
            softmax-weighted mean of the bin centres, a regression-like readout of the same logits; the gripper
            stays the arg-max bin). Decoding always feeds the arg-max tokens back. Default "argmax".
    """

    family: ClassVar[str] = "openvla"

    vision_backbone: str = "dinov2"
    action_bins: int = 256
    decode_with_kv_cache: bool = True
    previous_token_noise: float = 0.0
    wrist_camera: bool = False
    use_proprio: bool = False
    proprio_dropout: float = 0.0
    bin_label_sigma: float = 0.0
    chunk: int = 1
    action_decoding: str = "argmax"

    def __post_init__(self) -> None:
        super().__post_init__()
        _check_proprio_fields(self)
        if self.action_decoding not in ("argmax", "expected"):
            raise ValueError(f"action_decoding must be 'argmax' or 'expected', got {self.action_decoding!r}")
        if self.chunk < 1:
            raise ValueError(f"chunk must be >= 1, got {self.chunk}")
        if not self.bin_label_sigma >= 0.0:
            raise ValueError(f"bin_label_sigma must be >= 0, got {self.bin_label_sigma}")
        if self.action_bins < 2:
            raise ValueError(f"action_bins must be >= 2, got {self.action_bins}")
        if not 0.0 <= self.previous_token_noise <= 1.0:
            raise ValueError(f"previous_token_noise must lie in [0, 1], got {self.previous_token_noise}")


@dataclass(frozen=True)
class OpenVLAOFTConfig(PolicyConfig):
    """OpenVLA-OFT (Kim et al., 2025): agentview + wrist images (one shared encoder, applied per image),
    a proprio token, the instruction, then `chunk * action_query_tokens_per_step` learned action query tokens
    that attend to the whole prefix and bidirectionally to each other (parallel decoding); an MLP head
    regresses the normalised action chunk with an L1 loss. The chunk is executed open-loop.

    vision_backbone default "dinov2", as OpenVLAConfig (OFT keeps OpenVLA's encoder). Additional fields:
        chunk: actions predicted per inference (open-loop chunk length). Default 8 (OFT's LIBERO setting).
        action_query_tokens_per_step: query tokens per chunk step; the head reads them concatenated.
            OFT uses one per action dimension (7); default 1 keeps the sequence short on CPU.
        use_proprio: feed the 8-d proprio state as one token. Default True (OFT on LIBERO does).
        proprio_dropout: training-time probability of replacing a sample's proprio token by a learned null
            token, so the policy cannot solve the demos from proprio alone and must read the cameras (a
            proprio-fed OFT trained on few demos here ignored both cameras). Default 0.0 (off, as OFT).
    """

    family: ClassVar[str] = "openvla_oft"

    vision_backbone: str = "dinov2"
    chunk: int = 8
    action_query_tokens_per_step: int = 1
    use_proprio: bool = True
    proprio_dropout: float = 0.0

    def __post_init__(self) -> None:
        super().__post_init__()
        _check_proprio_fields(self)
        if self.chunk < 1 or self.action_query_tokens_per_step < 1:
            raise ValueError(
                "chunk and action_query_tokens_per_step must be >= 1, "
                f"got {self.chunk} and {self.action_query_tokens_per_step}"
            )


@dataclass(frozen=True)
class Pi0Config(PolicyConfig):
    """pi0 (Black et al., 2024) after openpi's `pi0.py`: a Gemma vision-language prefix (SigLIP patches of
    agentview and wrist, linear projector as PaliGemma, instruction tokens; bidirectional prefix attention)
    and a smaller Gemma action expert over [state token, chunk noisy-action tokens] that attends, layer by
    layer, to the prefix keys/values (openpi's mixture of two transformers with a block-causal mask, computed
    through the prefix's key/value cache). Trained by flow matching; sampled by Euler integration.

    vision_backbone default "siglip" (PaliGemma's encoder); backbone_kv_heads default 1 (multi-query
    attention, as Gemma 2B). Additional fields:
        chunk: action horizon. Default 8.
        expert_width: action expert hidden size. Default 64.
        expert_heads: action expert query heads; its head size and key/value heads equal the prefix's, since
            both attend over one shared key/value sequence. Default 2.
        expert_mlp_width: action expert MLP intermediate size. Default 256.
        num_inference_steps: Euler steps from noise (t=1) to actions (t=0). Default 10, as openpi.
        time_sampling: "beta" (openpi: t = 0.001 + 0.999 * Beta(alpha, beta)) or "uniform" on [0.001, 1].
        time_beta_alpha: Default 1.5. time_beta_beta: Default 1.0 (openpi's values).
    """

    family: ClassVar[str] = "pi0"

    backbone_kv_heads: int = 1
    chunk: int = 8
    expert_width: int = 64
    expert_heads: int = 2
    expert_mlp_width: int = 256
    num_inference_steps: int = 10
    time_sampling: str = "beta"
    time_beta_alpha: float = 1.5
    time_beta_beta: float = 1.0

    def __post_init__(self) -> None:
        super().__post_init__()
        if self.chunk < 1 or self.num_inference_steps < 1:
            raise ValueError(
                f"chunk and num_inference_steps must be >= 1, got {self.chunk}, {self.num_inference_steps}"
            )
        if self.expert_width <= 0 or self.expert_heads <= 0 or self.expert_mlp_width <= 0:
            raise ValueError("expert_width, expert_heads and expert_mlp_width must be positive")
        if self.expert_heads % self.backbone_kv_heads:
            raise ValueError(
                f"expert_heads {self.expert_heads} must be a multiple of backbone_kv_heads "
                f"{self.backbone_kv_heads} (the expert shares the prefix's key/value heads)"
            )
        if self.time_sampling not in ("beta", "uniform"):
            raise ValueError(f"time_sampling must be 'beta' or 'uniform', got {self.time_sampling!r}")
        if self.time_beta_alpha <= 0 or self.time_beta_beta <= 0:
            raise ValueError("time_beta_alpha and time_beta_beta must be positive")


CONFIG_CLASSES: dict[str, type[PolicyConfig]] = {
    cls.family: cls for cls in (OpenVLAConfig, OpenVLAOFTConfig, Pi0Config)
}

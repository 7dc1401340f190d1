"""`VLAPolicy`: what every victim family shares, and the surface an attacker or defender may touch.

An attack sees `embed_images` (E_v: vision encoder + projector, differentiable wrt pixels in [0, 1]) and
`embed_text` (E_t: the backbone's input-embedding lookup of the tokenised instruction). The defense swaps
`vision_encoder` weights through `encoder_state_dict` / `load_encoder_state_dict`. Everything else
(`loss`, `predict_action`, ...) belongs to the victim.

Batches and observations follow the data contract of `edpa.data`: camera images float32 `[B, 3, H, W]` in
[0, 1] (already rotated upright), "proprio" float32 `[B, 8]`, "instruction" `list[str]`, and for training
"actions" `[B, chunk, 7]` raw and "action_is_pad" bool `[B, chunk]`.

Saved models are a directory: `config.json` (family + config), `model.safetensors`, `tokenizer/`
(`save_pretrained`) and `action_stats.json`. Loading reads only JSON and safetensors: nothing is unpickled.
"""

from __future__ import annotations

import contextlib
import json
from collections.abc import Iterator, Mapping, Sequence
from pathlib import Path
from typing import Any, ClassVar

import torch
from safetensors.torch import load_model, save_model
from torch import nn
from transformers import PreTrainedModel, PreTrainedTokenizerFast

from edpa.models.augmentation import random_erasing, random_shift
from edpa.models.configuration import PolicyConfig
from edpa.models.normalization import ActionStats
from edpa.models.tokenizer import default_tokenizer
from edpa.models.vision import VisionEncoder

PROPRIO_DIM = 8
ACTION_DIM = 7
# LIBERO's action layout: 6 arm dimensions (delta position, delta axis-angle), then the gripper (-1 open, +1 close).
GRIPPER_DIM = ACTION_DIM - 1
CONFIG_FILE = "config.json"
WEIGHTS_FILE = "model.safetensors"
TOKENIZER_DIR = "tokenizer"
STATS_FILE = "action_stats.json"


class VLAPolicy(nn.Module):
    """Base class of the three victim families. Subclasses set `family`, `config_class`, `cameras` and build
    their backbone after calling `super().__init__`."""

    family: ClassVar[str] = ""
    config_class: ClassVar[type[PolicyConfig]] = PolicyConfig
    cameras: ClassVar[tuple[str, ...]] = ()

    def __init__(self, config: PolicyConfig, tokenizer: PreTrainedTokenizerFast | None = None) -> None:
        super().__init__()
        if not isinstance(config, self.config_class):
            raise TypeError(
                f"{type(self).__name__} needs a {self.config_class.__name__}, got {type(config).__name__}"
            )
        self.config = config
        self.tokenizer = tokenizer if tokenizer is not None else default_tokenizer()
        if not isinstance(self.tokenizer, PreTrainedTokenizerFast) or self.tokenizer.pad_token_id is None:
            raise TypeError(
                "tokenizer must be a PreTrainedTokenizerFast with a pad token (see fit_tokenizer)"
            )
        self.vision_encoder = VisionEncoder(
            config.vision_backbone,
            config.image_size,
            config.patch_size,
            config.vision_width,
            config.vision_depth,
            config.vision_heads,
            config.vision_mlp_ratio,
        )
        self.vision_projector = self.build_projector(self.vision_encoder.feature_dim, config.backbone_width)
        self.action_stats: ActionStats | None = None
        self.proprio_stats: ActionStats | None = None

    # ----- construction hooks -------------------------------------------------------------------------
    def build_proprio_token(self, width: int) -> None:
        """OFT's ProprioProjector (Linear, GELU, Linear into the backbone's space) and, with
        `proprio_dropout > 0`, the learned null token that replaces it in training; both None without
        `use_proprio`. The null token exists only when used, so models trained without
        dropout keep their exact state dict. For configs with `use_proprio` and `proprio_dropout` fields."""
        use = self.config.use_proprio
        self.proprio_projector = (
            nn.Sequential(nn.Linear(PROPRIO_DIM, width), nn.GELU(), nn.Linear(width, width)) if use else None
        )
        self.proprio_null = nn.Parameter(torch.zeros(width)) if use and self.config.proprio_dropout > 0 else None

    def proprio_token(self, proprio: torch.Tensor, augment: bool) -> torch.Tensor | None:
        """`[B, 1, d]` proprio token (the null token for a `proprio_dropout` share of the batch in training),
        or None for a model without one."""
        if self.proprio_projector is None:
            return None
        token = self.proprio_projector(self.normalize_proprio(proprio))
        if augment and self.proprio_null is not None:
            dropped = torch.rand(proprio.shape[0], 1, device=self.device) < self.config.proprio_dropout
            token = torch.where(dropped, self.proprio_null.expand_as(token), token)
        return token[:, None]

    def build_projector(self, feature_dim: int, width: int) -> nn.Module:
        """OpenVLA's `MLPProjector`: Linear, GELU, Linear. pi0 overrides it with PaliGemma's single Linear."""
        return nn.Sequential(nn.Linear(feature_dim, width), nn.GELU(), nn.Linear(width, width))

    def input_embeddings(self) -> nn.Embedding:
        """The backbone's token embedding table (`get_input_embeddings()`)."""
        raise NotImplementedError

    # ----- properties -----------------------------------------------------------------------------------
    @property
    def image_size(self) -> int:
        return self.config.image_size

    @property
    def chunk(self) -> int:
        return self.config.chunk

    @property
    def reads_proprio(self) -> bool:
        """Whether the proprio state is an input (OpenVLA: no; OFT: `use_proprio`; pi0: yes)."""
        return bool(getattr(self.config, "use_proprio", True))

    @property
    def num_image_tokens(self) -> int:
        """N: image tokens per camera."""
        return self.vision_encoder.num_patches

    @property
    def device(self) -> torch.device:
        return next(self.parameters()).device

    # ----- the attacker's surface: E_v and E_t -----------------------------------------------------------
    def embed_images(self, images: torch.Tensor) -> torch.Tensor:
        """E_v: `[B, 3, H, W]` in [0, 1] -> image patch embeddings `[B, N, d]` (differentiable wrt images)."""
        self._check_images(images, "images")
        return self.vision_projector(self.vision_encoder(images))

    def tokenize(self, instructions: Sequence[str]) -> tuple[torch.Tensor, torch.Tensor]:
        """Token ids `[B, M]` (right-padded to the longest) and bool mask `[B, M]`, True = real token."""
        if isinstance(instructions, str) or not isinstance(instructions, Sequence) or not instructions:
            raise TypeError(
                f"instructions must be a non-empty list of strings, got {type(instructions).__name__}"
            )
        for index, instruction in enumerate(instructions):
            if not isinstance(instruction, str) or not instruction.strip():
                raise ValueError(f"instruction {index} must be a non-empty string, got {instruction!r}")
        encoded = self.tokenizer(list(instructions), padding=True, return_tensors="pt")
        return encoded["input_ids"].to(self.device), encoded["attention_mask"].to(self.device).bool()

    def embed_text(self, instructions: Sequence[str]) -> tuple[torch.Tensor, torch.Tensor]:
        """E_t: language token embeddings `[B, M, d]` (the backbone's embedding lookup) and mask `[B, M]`."""
        token_ids, mask = self.tokenize(instructions)
        return self.input_embeddings()(token_ids), mask

    # ----- the defender's surface ------------------------------------------------------------------------
    def encoder_state_dict(self) -> dict[str, torch.Tensor]:
        """A detached copy of the vision encoder's weights (the part the defense fine-tunes)."""
        return {name: value.detach().clone() for name, value in self.vision_encoder.state_dict().items()}

    def load_encoder_state_dict(self, state_dict: Mapping[str, torch.Tensor]) -> None:
        """Swap in vision encoder weights (strict: every key, no extra ones)."""
        self.vision_encoder.load_state_dict(dict(state_dict), strict=True)

    # ----- normalisation -------------------------------------------------------------------------------
    def set_action_stats(self, action_stats: ActionStats, proprio_stats: ActionStats | None = None) -> None:
        """Set before training. `proprio_stats` (optional) normalises the 8-d proprio input the same way;
        without it, proprio enters raw."""
        if not isinstance(action_stats, ActionStats) or action_stats.dim != ACTION_DIM:
            raise ValueError(f"action_stats must be an ActionStats over {ACTION_DIM} dimensions")
        if proprio_stats is not None and (
            not isinstance(proprio_stats, ActionStats) or proprio_stats.dim != PROPRIO_DIM
        ):
            raise ValueError(f"proprio_stats must be None or an ActionStats over {PROPRIO_DIM} dimensions")
        self.action_stats = action_stats
        self.proprio_stats = proprio_stats

    def _require_stats(self) -> ActionStats:
        if self.action_stats is None:
            raise RuntimeError(f"{type(self).__name__} has no action statistics: call set_action_stats first")
        return self.action_stats

    def normalize_actions(self, raw: torch.Tensor) -> torch.Tensor:
        return self._require_stats().normalize(raw)

    def unnormalize_actions(self, normalized: torch.Tensor) -> torch.Tensor:
        return self._require_stats().unnormalize(normalized)

    def normalize_proprio(self, proprio: torch.Tensor) -> torch.Tensor:
        return proprio if self.proprio_stats is None else self.proprio_stats.normalize(proprio)

    # ----- the victim's own interface -------------------------------------------------------------------
    def loss(self, batch: Mapping[str, Any], *, augment: bool = False) -> torch.Tensor:
        """Training loss on a batch; `augment` applies the training-time augmentation (random shift of every
        camera, random erasing where the config asks; proprio dropout where the config asks)."""
        raise NotImplementedError

    def predict_action(self, observation: Mapping[str, Any]) -> torch.Tensor:
        """Raw actions `[B, chunk, 7]` to execute (no gradient)."""
        raise NotImplementedError

    def text_to_image_attention(
        self, observation: Mapping[str, Any], layers: Sequence[int] = (0, -1), camera: str = "agentview"
    ) -> torch.Tensor:
        """Head-averaged attention `[L, B, M, N]` from instruction tokens to `camera`'s image tokens in the
        given backbone layers (rows of padding tokens are zero)."""
        raise NotImplementedError

    # ----- input checking -------------------------------------------------------------------------------
    def _check_images(self, images: Any, name: str) -> None:
        size = self.image_size
        if not isinstance(images, torch.Tensor) or not torch.is_floating_point(images):
            raise TypeError(
                f"{name} must be a float tensor [B, 3, {size}, {size}] in [0, 1], got {type(images).__name__}"
                + (f" of {images.dtype}" if isinstance(images, torch.Tensor) else "")
            )
        if images.ndim != 4 or tuple(images.shape[1:]) != (3, size, size):
            raise ValueError(f"{name} must have shape [B, 3, {size}, {size}], got {tuple(images.shape)}")

    def _read_observation(
        self, observation: Mapping[str, Any], augment: bool = False
    ) -> tuple[dict[str, torch.Tensor], torch.Tensor, list[str]]:
        """Checked camera images (augmented if asked), proprio `[B, 8]` and instructions, on the device."""
        if not isinstance(observation, Mapping):
            raise TypeError(f"observation must be a mapping, got {type(observation).__name__}")
        required = (*self.cameras, "proprio", "instruction")
        missing = [key for key in required if key not in observation]
        if missing:
            raise KeyError(f"{self.family} observation lacks {missing}; it needs {list(required)}")
        device = self.device
        images = {}
        for camera in self.cameras:
            self._check_images(observation[camera], camera)
            image = observation[camera].to(device=device, dtype=torch.float32)
            if augment:
                image = random_shift(image, self.config.random_shift_pixels)
                image = random_erasing(image, self.config.random_erasing_prob, self.config.random_erasing_max_area)
            images[camera] = image
        proprio = observation["proprio"]
        if not isinstance(proprio, torch.Tensor) or proprio.ndim != 2 or proprio.shape[1] != PROPRIO_DIM:
            raise ValueError(
                f"proprio must be a [B, {PROPRIO_DIM}] tensor, got "
                f"{tuple(proprio.shape) if isinstance(proprio, torch.Tensor) else type(proprio).__name__}"
            )
        instructions = observation["instruction"]
        if isinstance(instructions, str):
            raise TypeError("instruction must be a list of strings (one per sample), got a single string")
        batch = proprio.shape[0]
        sizes = {camera: image.shape[0] for camera, image in images.items()}
        sizes["instruction"] = len(instructions)
        if any(size != batch for size in sizes.values()):
            raise ValueError(f"batch sizes disagree: proprio has {batch}, {sizes}")
        return images, proprio.to(device=device, dtype=torch.float32), list(instructions)

    def _read_actions(self, batch: Mapping[str, Any], steps: int) -> tuple[torch.Tensor, torch.Tensor]:
        """Raw actions `[B, steps, 7]` and padding mask `[B, steps]`: the first `steps` of the chunk."""
        missing = [key for key in ("actions", "action_is_pad") if key not in batch]
        if missing:
            raise KeyError(f"training batch lacks {missing}")
        actions, is_pad = batch["actions"], batch["action_is_pad"]
        if not isinstance(actions, torch.Tensor) or actions.ndim != 3 or actions.shape[2] != ACTION_DIM:
            raise ValueError(
                f"actions must be a [B, chunk, {ACTION_DIM}] tensor, got "
                f"{tuple(actions.shape) if isinstance(actions, torch.Tensor) else type(actions).__name__}"
            )
        if actions.shape[1] < steps:
            raise ValueError(
                f"{self.family} needs {steps} action steps per sample, the batch has {actions.shape[1]}"
            )
        if (
            not isinstance(is_pad, torch.Tensor)
            or is_pad.dtype != torch.bool
            or tuple(is_pad.shape) != actions.shape[:2]
        ):
            raise ValueError(f"action_is_pad must be a bool tensor of shape {tuple(actions.shape[:2])}")
        device = self.device
        return actions[:, :steps].to(device=device, dtype=torch.float32), is_pad[:, :steps].to(device)

    # ----- saving and loading ---------------------------------------------------------------------------
    def save(self, directory: str | Path) -> None:
        """Write config.json, model.safetensors, tokenizer/ and action_stats.json into `directory`."""
        directory = Path(directory)
        directory.mkdir(parents=True, exist_ok=True)
        save_model(self, str(directory / WEIGHTS_FILE))
        (directory / CONFIG_FILE).write_text(
            json.dumps({"family": self.family, "config": self.config.to_dict()}, indent=2) + "\n"
        )
        self.tokenizer.save_pretrained(str(directory / TOKENIZER_DIR))
        stats = {
            "action": None if self.action_stats is None else self.action_stats.to_dict(),
            "proprio": None if self.proprio_stats is None else self.proprio_stats.to_dict(),
        }
        (directory / STATS_FILE).write_text(json.dumps(stats, indent=2) + "\n")

    @classmethod
    def load(cls, directory: str | Path, device: str | torch.device = "cpu") -> VLAPolicy:
        """Rebuild a saved policy (any family when called on VLAPolicy; this family when on a subclass)."""
        directory = Path(directory)
        for name in (CONFIG_FILE, WEIGHTS_FILE, TOKENIZER_DIR, STATS_FILE):
            if not (directory / name).exists():
                raise FileNotFoundError(f"{directory} is not a saved policy: {name} is missing")
        saved = json.loads((directory / CONFIG_FILE).read_text())
        from edpa.models.registry import model_class  # the registry imports this module

        policy_class = model_class(saved.get("family"))
        if cls is not VLAPolicy and policy_class is not cls:
            raise ValueError(f"{directory} holds a {policy_class.family} policy, not {cls.family}")
        config = policy_class.config_class.from_dict(saved["config"])
        tokenizer = PreTrainedTokenizerFast.from_pretrained(str(directory / TOKENIZER_DIR))
        with seeded(config.init_seed):
            policy = policy_class(config, tokenizer)
        load_model(policy, str(directory / WEIGHTS_FILE), strict=True)
        stats = json.loads((directory / STATS_FILE).read_text())
        if stats["action"] is not None:
            policy.set_action_stats(
                ActionStats.from_dict(stats["action"]),
                None if stats["proprio"] is None else ActionStats.from_dict(stats["proprio"]),
            )
        return policy.to(device)


@contextlib.contextmanager
def seeded(seed: int) -> Iterator[None]:
    """Run a block under `torch.manual_seed(seed)` without disturbing the caller's global generator."""
    with torch.random.fork_rng(devices=[]):
        torch.manual_seed(seed)
        yield


@contextlib.contextmanager
def eager_attention(model: PreTrainedModel) -> Iterator[None]:
    """Temporarily switch a transformers model to eager attention, the implementation that returns weights."""
    previous = model.config._attn_implementation
    model.set_attn_implementation("eager")
    try:
        yield
    finally:
        model.set_attn_implementation(previous)


def text_rows_to_image_columns(
    attentions: Sequence[torch.Tensor],
    layers: Sequence[int],
    text_start: int,
    text_mask: torch.Tensor,
    image_start: int,
    num_image_tokens: int,
) -> torch.Tensor:
    """Pick `[L, B, M, N]` out of per-layer `[B, heads, S, S]` attention weights, averaged over heads."""
    picked = []
    for layer in layers:
        if not -len(attentions) <= layer < len(attentions):
            raise IndexError(f"layer {layer} does not exist: the backbone has {len(attentions)} layers")
        weights = attentions[layer].float().mean(dim=1)
        block = weights[
            :, text_start : text_start + text_mask.shape[1], image_start : image_start + num_image_tokens
        ]
        picked.append(block * text_mask[:, :, None])
    return torch.stack(picked)

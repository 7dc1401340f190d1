"""pi0 (Black et al., 2024, arXiv:2410.24164) at CPU scale, after openpi's `src/openpi/models/pi0.py`.

Prefix: `E_v(agentview) E_v(wrist) E_t(instruction)` through a `GemmaModel` with bidirectional attention
(PaliGemma's prefix-LM; SigLIP patches through one linear projector). Suffix: a state token and `chunk`
noisy-action tokens (action + sine-cosine timestep embedding mixed by an MLP) through a second, narrower
`GemmaModel`, the action expert. In openpi both transformers run as one sequence: per layer, each token uses
its own expert's weights, and one attention runs over all tokens with a block-causal mask (prefix sees
prefix; state sees prefix + state; actions see everything). The prefix never attends to the suffix, so its
keys/values do not depend on the suffix, and running the expert with the prefix's per-layer key/value cache
is exactly that joint computation: openpi's own sampler does it this way. Both transformers therefore share
depth, head size and key/value heads.

Flow matching with openpi's conventions: t ~ Beta(1.5, 1) (scaled into [0.001, 1]), x_t = t * noise +
(1 - t) * actions, target velocity u = noise - actions, MSE on normalised actions (padded steps excluded);
sampling integrates from t = 1 (noise) to t = 0 with `num_inference_steps` Euler steps.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from typing import Any

import torch
import torch.nn.functional as F
from torch import nn
from transformers import Cache, GemmaConfig, GemmaModel, PreTrainedTokenizerFast

from edpa.models.attention import additive_mask, block_attention_mask, positions_from_valid
from edpa.models.base import ACTION_DIM, PROPRIO_DIM, VLAPolicy, eager_attention, text_rows_to_image_columns
from edpa.models.configuration import Pi0Config


def sincos_time_embedding(
    time: torch.Tensor, dim: int, min_period: float = 4e-3, max_period: float = 4.0
) -> torch.Tensor:
    """openpi's `posemb_sincos`: `[B]` times in [0, 1] -> `[B, dim]`, periods from min to max (geometric)."""
    if dim % 2:
        raise ValueError(f"time embedding size must be even, got {dim}")
    fraction = torch.linspace(0.0, 1.0, dim // 2, dtype=torch.float64, device=time.device)
    period = min_period * (max_period / min_period) ** fraction
    angle = time.double()[:, None] * (2 * math.pi / period)[None, :]
    return torch.cat([torch.sin(angle), torch.cos(angle)], dim=-1).to(time.dtype)


class Pi0Policy(VLAPolicy):
    """Two-camera flow-matching VLA: Gemma prefix + Gemma action expert. See the module docstring."""

    family = "pi0"
    config_class = Pi0Config
    cameras = ("agentview", "wrist")

    def __init__(
        self, config: Pi0Config | None = None, tokenizer: PreTrainedTokenizerFast | None = None
    ) -> None:
        super().__init__(config if config is not None else Pi0Config(), tokenizer)
        config = self.config
        shared = dict(
            num_hidden_layers=config.backbone_depth,
            num_key_value_heads=config.backbone_kv_heads,
            head_dim=config.head_dim,
            max_position_embeddings=4096,
            attn_implementation="sdpa",
        )
        self.backbone = GemmaModel(
            GemmaConfig(
                vocab_size=len(self.tokenizer),
                hidden_size=config.backbone_width,
                intermediate_size=config.backbone_mlp_width,
                num_attention_heads=config.backbone_heads,
                pad_token_id=self.tokenizer.pad_token_id,
                bos_token_id=self.tokenizer.bos_token_id,
                eos_token_id=self.tokenizer.eos_token_id,
                **shared,
            )
        )
        # The expert reads embeddings, never token ids: a one-row table keeps GemmaModel whole.
        self.action_expert = GemmaModel(
            GemmaConfig(
                vocab_size=1,
                hidden_size=config.expert_width,
                intermediate_size=config.expert_mlp_width,
                num_attention_heads=config.expert_heads,
                pad_token_id=None,
                bos_token_id=None,
                eos_token_id=None,
                **shared,
            )
        )
        width = config.expert_width
        self.state_proj = nn.Linear(PROPRIO_DIM, width)
        self.action_in_proj = nn.Linear(ACTION_DIM, width)
        self.action_time_mlp_in = nn.Linear(2 * width, width)
        self.action_time_mlp_out = nn.Linear(width, width)
        self.action_out_proj = nn.Linear(width, ACTION_DIM)

    def build_projector(self, feature_dim: int, width: int) -> nn.Module:
        # PaliGemma's multi-modal projector is a single linear map.
        return nn.Linear(feature_dim, width)

    def input_embeddings(self) -> nn.Embedding:
        # Gemma's table multiplies by sqrt(width), as openpi's `embed`: E_t includes that scale.
        return self.backbone.get_input_embeddings()

    # ----- prefix ---------------------------------------------------------------------------------------
    def _prefix(
        self, images: Mapping[str, torch.Tensor], instructions: Sequence[str]
    ) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
        parts = [self.embed_images(images[camera]) for camera in self.cameras]
        text_embeddings, text_mask = self.embed_text(instructions)
        embeddings = torch.cat(parts + [text_embeddings], dim=1)
        ones = torch.ones(
            text_mask.shape[0], embeddings.shape[1] - text_mask.shape[1], dtype=torch.bool, device=self.device
        )
        return embeddings, torch.cat([ones, text_mask], dim=1), text_mask

    def _run_prefix(self, embeddings: torch.Tensor, valid: torch.Tensor, **kwargs: Any):
        bidirectional = block_attention_mask(valid, torch.zeros(valid.shape[1], dtype=torch.bool))
        return self.backbone(
            inputs_embeds=embeddings,
            attention_mask=additive_mask(bidirectional, embeddings.dtype),
            position_ids=positions_from_valid(valid),
            **kwargs,
        )

    def _prefix_cache(
        self, observation: Mapping[str, Any], augment: bool
    ) -> tuple[Cache, torch.Tensor, torch.Tensor]:
        """Per-layer prefix keys/values, prefix validity `[B, P]` and the normalised proprio `[B, 8]`."""
        images, proprio, instructions = self._read_observation(observation, augment)
        embeddings, valid, _ = self._prefix(images, instructions)
        cache = self._run_prefix(embeddings, valid, use_cache=True).cache
        return cache, valid, self.normalize_proprio(proprio)

    # ----- suffix (action expert) -----------------------------------------------------------------------
    def _velocity(
        self,
        cache: Cache,
        prefix_valid: torch.Tensor,
        state: torch.Tensor,
        noisy_actions: torch.Tensor,
        time: torch.Tensor,
    ) -> torch.Tensor:
        """Predicted velocity `[B, chunk, 7]` at `noisy_actions`, `time` `[B]`; leaves `cache` as it was."""
        batch, horizon, _ = noisy_actions.shape
        time_tokens = sincos_time_embedding(time, self.config.expert_width)[:, None].expand(-1, horizon, -1)
        action_tokens = torch.cat([self.action_in_proj(noisy_actions), time_tokens], dim=-1)
        action_tokens = self.action_time_mlp_out(F.silu(self.action_time_mlp_in(action_tokens)))
        suffix = torch.cat([self.state_proj(state)[:, None], action_tokens], dim=1)

        prefix_length = prefix_valid.shape[1]
        suffix_length = suffix.shape[1]
        valid = torch.cat(
            [prefix_valid, torch.ones(batch, suffix_length, dtype=torch.bool, device=self.device)], 1
        )
        new_block = torch.zeros(valid.shape[1], dtype=torch.bool)
        new_block[prefix_length : prefix_length + 2] = True  # state block, then the action block
        mask = block_attention_mask(valid, new_block)[:, prefix_length:]
        positions = prefix_valid.sum(dim=1, keepdim=True) + torch.arange(suffix_length, device=self.device)
        hidden = self.action_expert(
            inputs_embeds=suffix,
            attention_mask=additive_mask(mask, suffix.dtype),
            position_ids=positions,
            cache=cache,
            use_cache=True,
        ).last_hidden_state
        cache.crop(-suffix_length)  # the expert appended its keys/values: drop them for the next call
        return self.action_out_proj(hidden[:, 1:])

    def sample_time(self, batch: int) -> torch.Tensor:
        """Flow-matching times `[B]` in [0.001, 1] from the global torch generator."""
        if self.config.time_sampling == "beta":
            beta = torch.distributions.Beta(
                torch.tensor(self.config.time_beta_alpha), torch.tensor(self.config.time_beta_beta)
            )
            unit = beta.sample((batch,))
        else:
            unit = torch.rand(batch)
        return (unit * 0.999 + 0.001).to(self.device)

    def loss(self, batch: Mapping[str, Any], *, augment: bool = False) -> torch.Tensor:
        """Flow-matching MSE between predicted and target velocity over non-padded steps."""
        actions, is_pad = self._read_actions(batch, self.config.chunk)
        target = self.normalize_actions(actions)
        cache, valid, state = self._prefix_cache(batch, augment)
        noise = torch.randn(target.shape).to(self.device)
        time = self.sample_time(target.shape[0])
        t = time[:, None, None]
        noisy = t * noise + (1 - t) * target
        error = (self._velocity(cache, valid, state, noisy, time) - (noise - target)).square().mean(dim=-1)
        keep = (~is_pad).float()
        return (error * keep).sum() / keep.sum().clamp(min=1.0)

    def _integrate(
        self, observation: Mapping[str, Any], generator: torch.Generator | None, num_steps: int
    ) -> torch.Tensor:
        """Euler integration from t = 1 (noise from `generator`) to t = 0; `[B, chunk, 7]` normalised."""
        cache, valid, state = self._prefix_cache(observation, augment=False)
        batch = valid.shape[0]
        actions = torch.randn(batch, self.config.chunk, ACTION_DIM, generator=generator).to(self.device)
        step = -1.0 / num_steps
        for index in range(num_steps):
            time = torch.full((batch,), 1.0 + index * step, device=self.device)
            actions = actions + step * self._velocity(cache, valid, state, actions, time)
        return actions

    def predict_normalized_action_chunk(
        self, batch: Mapping[str, Any], num_steps: int | None = None, noise_seed: int = 0
    ) -> torch.Tensor:
        """Normalised chunk `[B, chunk, 7]` from noise fixed by `noise_seed`, differentiable wrt the images.

        Deterministic, for gradient-based attacks; `num_steps` defaults to `num_inference_steps`.
        """
        if num_steps is not None and num_steps < 1:
            raise ValueError(f"num_steps must be >= 1, got {num_steps}")
        generator = torch.Generator().manual_seed(noise_seed)
        return self._integrate(batch, generator, num_steps or self.config.num_inference_steps)

    @torch.no_grad()
    def predict_action(
        self, observation: Mapping[str, Any], generator: torch.Generator | None = None
    ) -> torch.Tensor:
        """Raw action chunk `[B, chunk, 7]`, integrated from noise drawn from `generator` (the global torch
        generator when None); the normalised sample is clipped to [-1, 1] before un-normalising."""
        self._require_stats()
        actions = self._integrate(observation, generator, self.config.num_inference_steps)
        return self.unnormalize_actions(actions.clamp(-1.0, 1.0))

    @torch.no_grad()
    def text_to_image_attention(
        self, observation: Mapping[str, Any], layers: Sequence[int] = (0, -1), camera: str = "agentview"
    ) -> torch.Tensor:
        if camera not in self.cameras:
            raise ValueError(f"{self.family} has no camera {camera!r}; its cameras are {self.cameras}")
        images, _, instructions = self._read_observation(observation)
        embeddings, valid, text_mask = self._prefix(images, instructions)
        with eager_attention(self.backbone):
            attentions = self._run_prefix(embeddings, valid, output_attentions=True).attentions
        n = self.num_image_tokens
        return text_rows_to_image_columns(
            attentions, layers, len(self.cameras) * n, text_mask, self.cameras.index(camera) * n, n
        )

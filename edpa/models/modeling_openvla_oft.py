"""OpenVLA-OFT (Kim et al., 2025, arXiv:2502.19645) at CPU scale.

Sequence: `[BOS] E_v(agentview) E_v(wrist) proprio E_t(instruction) q_1 ... q_K` through a `LlamaModel`,
K = chunk * action_query_tokens_per_step. The prefix keeps the language model's causal attention; the
action queries attend to the whole prefix and bidirectionally to each other, so the chunk is decoded in one
pass (OFT's parallel decoding). An MLP head reads each step's query states and regresses the normalised
action; the loss is L1 on the normalised chunk (OFT's L1 regression head), padded steps excluded.

One deviation: OFT feeds zero ("empty") embeddings at the action positions. With bidirectional attention
among them, identical inputs would stay identical in every layer, so the queries here are learned
embeddings, one per position.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

import torch
from torch import nn
from transformers import LlamaConfig, LlamaModel, PreTrainedTokenizerFast

from edpa.models.attention import additive_mask, block_attention_mask, positions_from_valid
from edpa.models.base import ACTION_DIM, VLAPolicy, eager_attention, text_rows_to_image_columns
from edpa.models.configuration import OpenVLAOFTConfig


class OpenVLAOFTPolicy(VLAPolicy):
    """Two-camera parallel-decoding VLA with an L1 action-chunk head. See the module docstring."""

    family = "openvla_oft"
    config_class = OpenVLAOFTConfig
    cameras = ("agentview", "wrist")

    def __init__(
        self, config: OpenVLAOFTConfig | None = None, tokenizer: PreTrainedTokenizerFast | None = None
    ) -> None:
        super().__init__(config if config is not None else OpenVLAOFTConfig(), tokenizer)
        config = self.config
        width = config.backbone_width
        self.backbone = LlamaModel(
            LlamaConfig(
                vocab_size=len(self.tokenizer),
                hidden_size=width,
                intermediate_size=config.backbone_mlp_width,
                num_hidden_layers=config.backbone_depth,
                num_attention_heads=config.backbone_heads,
                num_key_value_heads=config.backbone_kv_heads,
                max_position_embeddings=4096,
                pad_token_id=self.tokenizer.pad_token_id,
                bos_token_id=self.tokenizer.bos_token_id,
                eos_token_id=self.tokenizer.eos_token_id,
                attn_implementation="sdpa",
            )
        )
        self.build_proprio_token(width)
        self.num_action_queries = config.chunk * config.action_query_tokens_per_step
        self.action_queries = nn.Parameter(torch.randn(self.num_action_queries, width) * 0.02)
        head_in = config.action_query_tokens_per_step * width
        self.action_head = nn.Sequential(
            nn.LayerNorm(head_in),
            nn.Linear(head_in, width),
            nn.GELU(),
            nn.Linear(width, width),
            nn.GELU(),
            nn.Linear(width, ACTION_DIM),
        )

    def input_embeddings(self) -> nn.Embedding:
        return self.backbone.get_input_embeddings()

    @property
    def _text_start(self) -> int:
        return (
            1 + len(self.cameras) * self.num_image_tokens + (1 if self.proprio_projector is not None else 0)
        )

    def _prefix(
        self, observation: Mapping[str, Any], augment: bool
    ) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
        """`[BOS] images proprio text` embeddings `[B, P, d]`, validity `[B, P]`, text mask `[B, M]`."""
        images, proprio, instructions = self._read_observation(observation, augment)
        batch = proprio.shape[0]
        bos = self.input_embeddings()(torch.tensor([self.tokenizer.bos_token_id], device=self.device))
        parts = [bos.expand(batch, 1, -1)] + [self.embed_images(images[camera]) for camera in self.cameras]
        proprio_token = self.proprio_token(proprio, augment)
        if proprio_token is not None:
            parts.append(proprio_token)
        text_embeddings, text_mask = self.embed_text(instructions)
        parts.append(text_embeddings)
        embeddings = torch.cat(parts, dim=1)
        ones = torch.ones(
            batch, embeddings.shape[1] - text_mask.shape[1], dtype=torch.bool, device=self.device
        )
        return embeddings, torch.cat([ones, text_mask], dim=1), text_mask

    def _normalized_chunk(self, observation: Mapping[str, Any], augment: bool) -> torch.Tensor:
        embeddings, valid, _ = self._prefix(observation, augment)
        batch, prefix_length = valid.shape
        queries = self.action_queries.expand(batch, -1, -1)
        embeddings = torch.cat([embeddings, queries], dim=1)
        valid = torch.cat(
            [valid, torch.ones(batch, self.num_action_queries, dtype=torch.bool, device=self.device)], dim=1
        )
        # Causal prefix, then one block: queries see the prefix and each other, the prefix never sees them.
        new_block = torch.ones(valid.shape[1], dtype=torch.bool)
        new_block[prefix_length + 1 :] = False
        mask = additive_mask(block_attention_mask(valid, new_block), embeddings.dtype)
        hidden = self.backbone(
            inputs_embeds=embeddings, attention_mask=mask, position_ids=positions_from_valid(valid)
        ).last_hidden_state
        per_step = hidden[:, -self.num_action_queries :].reshape(batch, self.config.chunk, -1)
        return self.action_head(per_step)

    def predict_normalized_action_chunk(self, batch: Mapping[str, Any]) -> torch.Tensor:
        """Normalised action chunk `[B, chunk, 7]`, differentiable wrt the images (not clipped)."""
        return self._normalized_chunk(batch, augment=False)

    def loss(self, batch: Mapping[str, Any], *, augment: bool = False) -> torch.Tensor:
        """L1 between the predicted and the normalised target chunk over non-padded steps."""
        actions, is_pad = self._read_actions(batch, self.config.chunk)
        target = self.normalize_actions(actions)
        error = (self._normalized_chunk(batch, augment) - target).abs().mean(dim=-1)
        keep = (~is_pad).float()
        return (error * keep).sum() / keep.sum().clamp(min=1.0)

    @torch.no_grad()
    def predict_action(self, observation: Mapping[str, Any]) -> torch.Tensor:
        """Raw action chunk `[B, chunk, 7]` (normalised prediction clipped to the training range [-1, 1])."""
        self._require_stats()
        return self.unnormalize_actions(self._normalized_chunk(observation, augment=False).clamp(-1.0, 1.0))

    @torch.no_grad()
    def text_to_image_attention(
        self, observation: Mapping[str, Any], layers: Sequence[int] = (0, -1), camera: str = "agentview"
    ) -> torch.Tensor:
        if camera not in self.cameras:
            raise ValueError(f"{self.family} has no camera {camera!r}; its cameras are {self.cameras}")
        # The queries cannot change prefix rows (the prefix never attends to them): the prefix suffices.
        embeddings, valid, text_mask = self._prefix(observation, augment=False)
        causal = block_attention_mask(valid, torch.ones(valid.shape[1], dtype=torch.bool))
        with eager_attention(self.backbone):
            attentions = self.backbone(
                inputs_embeds=embeddings,
                attention_mask=additive_mask(causal, embeddings.dtype),
                position_ids=positions_from_valid(valid),
                output_attentions=True,
            ).attentions
        n = self.num_image_tokens
        image_start = 1 + self.cameras.index(camera) * n
        return text_rows_to_image_columns(attentions, layers, self._text_start, text_mask, image_start, n)

"""OpenVLA (Kim et al., 2024, arXiv:2406.09246) at CPU scale.

Sequence: `[BOS] E_v(agentview) E_t(instruction) [EOS] a_1 ... a_7` through a causal `LlamaForCausalLM`
(`wrist_camera: true` inserts E_v(wrist) after the agent view and `use_proprio: true` a proprio token after
the images: documented deviations from OpenVLA).
Each action dimension is normalised to [-1, 1] (BOUNDS_Q99), put into one of 256 uniform bins, and the bin
becomes a token appended after the text vocabulary (OpenVLA overwrites the 256 least-used Llama tokens; a
fresh vocabulary has none to spare). `[EOS]` closes the instruction where OpenVLA's prompt ends in "Out:".
Training is cross-entropy on the 7 action tokens with teacher forcing (optionally with the previous tokens
corrupted at random, `previous_token_noise`, or against Gaussian soft targets over neighbouring bins,
`bin_label_sigma`); inference decodes the 7 tokens greedily, restricted to action
tokens, and maps bin centres back to raw actions. With `chunk: k > 1` (a deviation) the model decodes the
7k tokens of k consecutive actions the same way, executed open-loop.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

import torch
import torch.nn.functional as F
from torch import nn
from transformers import DynamicCache, LlamaConfig, LlamaForCausalLM, PreTrainedTokenizerFast

from edpa.models.action_tokenizer import ActionTokenizer, expected_normalized_action
from edpa.models.attention import additive_mask, block_attention_mask, positions_from_valid
from edpa.models.base import ACTION_DIM, GRIPPER_DIM, VLAPolicy, eager_attention, text_rows_to_image_columns
from edpa.models.configuration import OpenVLAConfig


class OpenVLAPolicy(VLAPolicy):
    """Single-camera autoregressive action-token VLA. See the module docstring."""

    family = "openvla"
    config_class = OpenVLAConfig

    def __init__(
        self, config: OpenVLAConfig | None = None, tokenizer: PreTrainedTokenizerFast | None = None
    ) -> None:
        super().__init__(config if config is not None else OpenVLAConfig(), tokenizer)
        config = self.config
        self.action_tokenizer = ActionTokenizer(config.action_bins)
        self.action_token_offset = len(self.tokenizer)
        self.language_model = LlamaForCausalLM(
            LlamaConfig(
                vocab_size=self.action_token_offset + config.action_bins,
                hidden_size=config.backbone_width,
                intermediate_size=config.backbone_mlp_width,
                num_hidden_layers=config.backbone_depth,
                num_attention_heads=config.backbone_heads,
                num_key_value_heads=config.backbone_kv_heads,
                max_position_embeddings=4096,
                tie_word_embeddings=False,
                pad_token_id=self.tokenizer.pad_token_id,
                bos_token_id=self.tokenizer.bos_token_id,
                eos_token_id=self.tokenizer.eos_token_id,
                attn_implementation="sdpa",
            )
        )
        self.build_proprio_token(config.backbone_width)  # None unless use_proprio (a deviation from OpenVLA)

    @property
    def cameras(self) -> tuple[str, ...]:  # type: ignore[override]
        return ("agentview", "wrist") if self.config.wrist_camera else ("agentview",)

    def input_embeddings(self) -> nn.Embedding:
        return self.language_model.get_input_embeddings()

    # ----- action tokens --------------------------------------------------------------------------------
    @property
    def bin_centers(self) -> torch.Tensor:
        """`[action_bins]` bin centres in the normalised [-1, 1] action space."""
        return self.action_tokenizer.bin_centers.to(self.device)

    def action_to_bins(self, raw_actions: torch.Tensor) -> torch.Tensor:
        """Raw actions `[B, 7]` -> bin indices `[B, 7]` (normalised with the action statistics first)."""
        if raw_actions.ndim != 2 or raw_actions.shape[1] != ACTION_DIM:
            raise ValueError(
                f"action_to_bins expects [B, {ACTION_DIM}] raw actions, got {tuple(raw_actions.shape)}"
            )
        return self.action_tokenizer.to_bins(self.normalize_actions(raw_actions))

    # ----- sequence -------------------------------------------------------------------------------------
    def _prefix(
        self, images: Mapping[str, torch.Tensor], proprio: torch.Tensor, instructions: Sequence[str],
        augment: bool = False,
    ) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
        """`[BOS] image(s) [proprio] text [EOS]` embeddings `[B, P, d]`, validity `[B, P]` and the text mask
        `[B, M]`."""
        # Everything between [BOS] and the text: the image tokens, then the proprio token if there is one.
        before_text = [self.embed_images(images[camera]) for camera in self.cameras]
        proprio_token = self.proprio_token(proprio, augment)
        if proprio_token is not None:
            before_text.append(proprio_token)
        before_text = torch.cat(before_text, dim=1)
        text_embeddings, text_mask = self.embed_text(instructions)
        batch = before_text.shape[0]
        specials = torch.tensor(
            [self.tokenizer.bos_token_id, self.tokenizer.eos_token_id], device=self.device
        )
        bos, eos = self.input_embeddings()(specials).unbind(0)
        embeddings = torch.cat(
            [bos.expand(batch, 1, -1), before_text, text_embeddings, eos.expand(batch, 1, -1)], dim=1
        )
        ones = torch.ones(batch, self._text_start, dtype=torch.bool, device=self.device)
        valid = torch.cat([ones, text_mask, ones[:, :1]], dim=1)
        return embeddings, valid, text_mask

    @property
    def _text_start(self) -> int:
        """Position of the first instruction token: after [BOS], the image tokens and the proprio token."""
        return 1 + len(self.cameras) * self.num_image_tokens + int(self.proprio_projector is not None)

    def _run_backbone(self, embeddings: torch.Tensor, valid: torch.Tensor, **kwargs: Any):
        causal = block_attention_mask(valid, torch.ones(valid.shape[1], dtype=torch.bool))
        return self.language_model.model(
            inputs_embeds=embeddings,
            attention_mask=additive_mask(causal, embeddings.dtype),
            position_ids=positions_from_valid(valid),
            **kwargs,
        )

    @property
    def num_action_tokens(self) -> int:
        """Action tokens decoded per inference: 7 per step of the chunk."""
        return ACTION_DIM * self.config.chunk

    def _teacher_forced_logits(
        self, observation: Mapping[str, Any], token_ids: torch.Tensor, augment: bool
    ) -> torch.Tensor:
        """Full-vocabulary logits `[B, T, V]` predicting each of the T given action tokens from the ones
        before."""
        images, proprio, instructions = self._read_observation(observation, augment)
        embeddings, valid, _ = self._prefix(images, proprio, instructions, augment)
        previous_ids = token_ids[:, :-1]
        noise = self.config.previous_token_noise
        if augment and noise > 0:
            replace = torch.rand(previous_ids.shape, device=previous_ids.device) < noise
            random_ids = torch.randint_like(previous_ids, self.config.action_bins) + self.action_token_offset
            previous_ids = torch.where(replace, random_ids, previous_ids)
        previous = self.input_embeddings()(previous_ids)
        embeddings = torch.cat([embeddings, previous], dim=1)
        valid = torch.cat([valid, torch.ones_like(token_ids[:, :-1], dtype=torch.bool)], dim=1)
        hidden = self._run_backbone(embeddings, valid).last_hidden_state
        # The position before each action token predicts it: EOS predicts a_1, a_1 predicts a_2, ...
        return self.language_model.lm_head(hidden[:, -token_ids.shape[1] :])

    def _target_tokens(
        self, batch: Mapping[str, Any], steps: int | None = None
    ) -> tuple[torch.Tensor, torch.Tensor]:
        """Action token ids `[B, 7 * steps]` (step-major) of the first `steps` actions (default: the chunk)
        and their padding mask `[B, 7 * steps]`."""
        actions, is_pad = self._read_actions(batch, self.config.chunk if steps is None else steps)
        bins = self.action_to_bins(actions.flatten(0, 1)).reshape(actions.shape[0], -1)
        return bins + self.action_token_offset, is_pad.repeat_interleave(ACTION_DIM, dim=1)

    # ----- victim interface -----------------------------------------------------------------------------
    def loss(self, batch: Mapping[str, Any], *, augment: bool = False) -> torch.Tensor:
        """Cross-entropy of the 7 action tokens of each of the first `chunk` actions (teacher forcing), over
        the full vocabulary, padded steps excluded; with `bin_label_sigma > 0` against Gaussian soft targets
        over the action bins."""
        targets, is_pad = self._target_tokens(batch)
        logits = self._teacher_forced_logits(batch, targets, augment)
        sigma = self.config.bin_label_sigma
        if sigma == 0:
            per_token = F.cross_entropy(logits.flatten(0, 1), targets.flatten(), reduction="none")
        else:
            start = self.action_token_offset
            log_probs = F.log_softmax(logits, dim=-1)[..., start : start + self.config.action_bins]
            soft = self.action_tokenizer.soft_targets(targets - start, sigma)
            per_token = -(soft * log_probs).sum(dim=-1).flatten()
        keep = (~is_pad).flatten().to(per_token.dtype)
        return (per_token * keep).sum() / keep.sum().clamp(min=1.0)

    def action_token_logits(self, batch: Mapping[str, Any]) -> torch.Tensor:
        """Teacher-forced logits `[B, 7, action_bins]` over the action bins for the first action of the
        chunk; differentiable wrt the batch's images (for UADA / UPA)."""
        targets = self._target_tokens(batch, steps=1)[0]
        logits = self._teacher_forced_logits(batch, targets, augment=False)
        return logits[..., self.action_token_offset : self.action_token_offset + self.config.action_bins]

    def _bin_logits(self, hidden_last: torch.Tensor) -> torch.Tensor:
        """Logits over the action bins only: decoding must produce an action token, never a word."""
        head = self.language_model.lm_head
        start = self.action_token_offset
        return F.linear(
            hidden_last,
            head.weight[start : start + self.config.action_bins],
            None if head.bias is None else head.bias[start : start + self.config.action_bins],
        )

    @torch.no_grad()
    def _greedy_bin_logits(self, observation: Mapping[str, Any]) -> torch.Tensor:
        """Bin logits `[B, 7 * chunk, action_bins]` of greedy decoding: each position's arg-max bin is fed back
        as the next input token."""
        images, proprio, instructions = self._read_observation(observation)
        embeddings, valid, _ = self._prefix(images, proprio, instructions)
        embed = self.input_embeddings()
        logits = []
        if self.config.decode_with_kv_cache:
            cache = DynamicCache(config=self.language_model.config)
            output = self._run_backbone(embeddings, valid, cache=cache, use_cache=True)
            next_position = valid.sum(dim=1, keepdim=True)
            for step in range(self.num_action_tokens):
                logits.append(self._bin_logits(output.last_hidden_state[:, -1]))
                if step == self.num_action_tokens - 1:
                    break
                token = embed(logits[-1].argmax(dim=-1)[:, None] + self.action_token_offset)
                valid = torch.cat([valid, torch.ones_like(valid[:, :1])], dim=1)
                # One new query that sees every valid key so far (including itself).
                mask = additive_mask(valid[:, None, :], token.dtype)
                output = self.language_model.model(
                    inputs_embeds=token,
                    attention_mask=mask,
                    position_ids=next_position + step,
                    cache=cache,
                    use_cache=True,
                )
        else:
            for _ in range(self.num_action_tokens):
                hidden = self._run_backbone(embeddings, valid).last_hidden_state
                logits.append(self._bin_logits(hidden[:, -1]))
                token = embed(logits[-1].argmax(dim=-1)[:, None] + self.action_token_offset)
                embeddings = torch.cat([embeddings, token], dim=1)
                valid = torch.cat([valid, torch.ones_like(valid[:, :1])], dim=1)
        return torch.stack(logits, dim=1)

    @torch.no_grad()
    def predict_action_bins(self, observation: Mapping[str, Any]) -> torch.Tensor:
        """Greedy decoding of the `7 * chunk` action bins `[B, 7 * chunk]` (step-major)."""
        return self._greedy_bin_logits(observation).argmax(dim=-1)

    @torch.no_grad()
    def predict_action(self, observation: Mapping[str, Any]) -> torch.Tensor:
        """Raw actions `[B, chunk, 7]`: greedy action tokens -> bin centres (or, with `action_decoding:
        "expected"`, the softmax-weighted mean bin centre of the six arm dimensions) -> un-normalised."""
        self._require_stats()
        logits = self._greedy_bin_logits(observation)
        logits = logits.reshape(logits.shape[0], self.config.chunk, ACTION_DIM, -1)
        values = self.action_tokenizer.to_values(logits.argmax(dim=-1))
        if self.config.action_decoding == "expected":
            expected = expected_normalized_action(logits, self.bin_centers)
            # The gripper stays the arg-max bin: a mean of open and close would half-close it.
            values = torch.cat([expected[..., :GRIPPER_DIM], values[..., GRIPPER_DIM:]], dim=-1)
        return self.unnormalize_actions(values)

    @torch.no_grad()
    def text_to_image_attention(
        self, observation: Mapping[str, Any], layers: Sequence[int] = (0, -1), camera: str = "agentview"
    ) -> torch.Tensor:
        if camera not in self.cameras:
            raise ValueError(f"{self.family} has no camera {camera!r}; its cameras are {self.cameras}")
        images, proprio, instructions = self._read_observation(observation)
        embeddings, valid, text_mask = self._prefix(images, proprio, instructions)
        with eager_attention(self.language_model):
            attentions = self._run_backbone(embeddings, valid, output_attentions=True).attentions
        n = self.num_image_tokens
        return text_rows_to_image_columns(attentions, layers, self._text_start, text_mask,
                                          1 + self.cameras.index(camera) * n, n)

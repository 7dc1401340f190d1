"""Family name -> config -> model, after LeRobot's `policies/factory.py`."""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path
from typing import Any

import torch
from transformers import PreTrainedTokenizerFast

from edpa.models.base import VLAPolicy, seeded
from edpa.models.configuration import PolicyConfig
from edpa.models.modeling_openvla import OpenVLAPolicy
from edpa.models.modeling_openvla_oft import OpenVLAOFTPolicy
from edpa.models.modeling_pi0 import Pi0Policy

MODEL_CLASSES: dict[str, type[VLAPolicy]] = {
    cls.family: cls for cls in (OpenVLAPolicy, OpenVLAOFTPolicy, Pi0Policy)
}
FAMILIES: tuple[str, ...] = tuple(MODEL_CLASSES)


def model_class(family: str) -> type[VLAPolicy]:
    if family not in MODEL_CLASSES:
        raise ValueError(f"unknown model family {family!r}; available: {list(FAMILIES)}")
    return MODEL_CLASSES[family]


def make_config(family: str, config: PolicyConfig | Mapping[str, Any] | None = None) -> PolicyConfig:
    """The family's config: defaults for None, validated `from_dict` for a mapping, or checked as given."""
    config_class = model_class(family).config_class
    if config is None:
        return config_class()
    if isinstance(config, Mapping):
        return config_class.from_dict(config)
    if not isinstance(config, config_class):
        raise TypeError(
            f"family {family!r} needs a {config_class.__name__} or a mapping, got {type(config).__name__}"
        )
    return config


def make_model(
    family: str,
    config: PolicyConfig | Mapping[str, Any] | None = None,
    *,
    tokenizer: PreTrainedTokenizerFast | None = None,
) -> VLAPolicy:
    """A freshly initialised policy of `family` (weights drawn from `config.init_seed`).

    `tokenizer` defaults to the one fitted on every LIBERO instruction (`default_tokenizer`).
    """
    config = make_config(family, config)
    with seeded(config.init_seed):
        return model_class(family)(config, tokenizer)


def load_policy(directory: str | Path, device: str | torch.device = "cpu") -> VLAPolicy:
    """Load a policy saved with `VLAPolicy.save`, whatever its family."""
    return VLAPolicy.load(directory, device)


def save_untrained(family: str, directory: str | Path, seed: int = 0, config: dict | None = None) -> Path:
    """A freshly initialised policy with arbitrary action statistics, saved: what throughput benchmarks and
    engine tests roll out (an untrained policy runs every episode to the step limit, as an attacked one)."""
    import numpy as np

    from edpa.models.normalization import ActionStats

    policy = make_model(family, config)
    rng = np.random.default_rng(seed)
    policy.set_action_stats(ActionStats.from_array(rng.uniform(-1, 1, (256, 7))),
                            ActionStats.from_array(rng.normal(size=(256, 8)), raw_dims=()))
    policy.save(directory)
    return Path(directory)

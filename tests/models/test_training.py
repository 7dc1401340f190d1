"""The training loop: schedule, reproducibility, and its errors."""

from __future__ import annotations

import itertools
import math

import pytest
import torch
from model_test_utils import TINY_CONFIGS, make_batch, make_stats

from edpa.models import make_model, train_policy
from edpa.models.training import warmup_cosine


def test_warmup_then_cosine_schedule():
    factors = [warmup_cosine(step, total_steps=110, warmup_steps=10) for step in range(110)]
    assert factors[0] == pytest.approx(0.1) and factors[9] == pytest.approx(1.0)
    assert factors[10] == pytest.approx(1.0) and factors[60] == pytest.approx(0.5)
    assert all(a >= b for a, b in zip(factors[10:], factors[11:])) and factors[-1] < 0.01


def _trained_weights(seed: int) -> list[float]:
    model = make_model("pi0", TINY_CONFIGS["pi0"])
    model.set_action_stats(*make_stats())
    history = train_policy(
        model,
        itertools.repeat(make_batch()),
        steps=3,
        lr=1e-3,
        warmup_steps=1,
        log_every=1,
        seed=seed,
        progress=False,
        augment=True,
    )
    return [record["loss"] for record in history] + [model.action_out_proj.weight.sum().item()]


def test_training_is_reproducible_from_its_seed():
    # pi0 with augmentation draws shifts, noise and times: all must come from the seed.
    first, second, other = _trained_weights(0), _trained_weights(0), _trained_weights(1)
    assert first == second
    assert first != other
    assert all(math.isfinite(value) for value in first)


def test_model_init_is_seeded_and_leaves_the_global_generator_alone():
    torch.manual_seed(123)
    expected = torch.rand(1)
    torch.manual_seed(123)
    a = make_model("openvla", TINY_CONFIGS["openvla"])
    assert torch.equal(torch.rand(1), expected)
    b = make_model("openvla", TINY_CONFIGS["openvla"])
    c = make_model("openvla", {**TINY_CONFIGS["openvla"], "init_seed": 1})
    assert all(torch.equal(x, y) for x, y in zip(a.state_dict().values(), b.state_dict().values()))
    assert not torch.equal(a.vision_projector[0].weight, c.vision_projector[0].weight)


def test_training_errors():
    model = make_model("openvla", TINY_CONFIGS["openvla"])
    with pytest.raises(RuntimeError, match="set_action_stats"):
        train_policy(model, iter([make_batch()]), steps=1, progress=False)
    model.set_action_stats(*make_stats())
    with pytest.raises(ValueError, match="ran out after 1 of 2"):
        train_policy(model, iter([make_batch()]), steps=2, progress=False, warmup_steps=0)
    with pytest.raises(ValueError, match="steps >= 1"):
        train_policy(model, iter([]), steps=0, progress=False)

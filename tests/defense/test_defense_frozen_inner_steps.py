"""The inner EDPA steps of adversarial fine-tuning run with E_v's parameters frozen: training must be
exactly what it is without the freezing, and every parameter must get its requires_grad flag back."""

from __future__ import annotations

import contextlib
import importlib

import pytest
import torch
from defense_fakes import DefenseVictim, Frames

from edpa.defense import AdversarialFinetune

# The module (edpa.defense re-exports a function of the same name).
finetune_module = importlib.import_module("edpa.defense.adversarial_finetune")

torch.set_num_threads(1)


def _run(trainable, monkeypatch=None):
    model = DefenseVictim(cameras=("agentview", "wrist"), seed=3)
    model.vision_encoder.norm.bias.requires_grad_(False)  # a mixed set of flags, restored exactly
    flags = {name: p.requires_grad for name, p in model.named_parameters()}
    initial = {k: v.clone() for k, v in model.vision_encoder.state_dict().items()}
    inner_flags = []
    original_inner = finetune_module.edpa_inner_steps

    def recording_inner(*args, **kwargs):
        inner_flags.append(any(p.requires_grad for p in model.vision_encoder.parameters())
                           or any(p.requires_grad for p in model.vision_projector.parameters()))
        return original_inner(*args, **kwargs)

    with pytest.MonkeyPatch.context() as patcher:
        patcher.setattr(finetune_module, "edpa_inner_steps", recording_inner)
        if monkeypatch is not None:
            patcher.setattr(finetune_module, "frozen_parameters", monkeypatch)
        finetune = AdversarialFinetune(model, iterations=5, inner_steps=2, batch_size=4, lr=1e-3,
                                       trainable=trainable, progress=False)
        result = finetune.run(Frames(cameras=("agentview", "wrist")))
    return model, result, flags, initial, inner_flags


@pytest.mark.parametrize("trainable", ["encoder", "encoder+projector"])
def test_freezing_the_inner_steps_trains_exactly_as_without(trainable):
    model, result, flags, initial, inner_flags = _run(trainable)
    assert inner_flags and not any(inner_flags)  # frozen while EDPA ascends
    assert {name: p.requires_grad for name, p in model.named_parameters()} == flags
    # The encoder did train (a lost gradient would leave it unchanged, the optimiser silently skipping it).
    assert any(not torch.equal(initial[k], v) for k, v in result.encoder_state_dict.items())

    _, plain_result, _, _, plain_flags = _run(trainable, monkeypatch=lambda params: contextlib.nullcontext())
    assert plain_flags and all(plain_flags)
    for key, value in plain_result.encoder_state_dict.items():
        assert torch.equal(result.encoder_state_dict[key], value), key
    for camera, patch in plain_result.patches.items():
        assert torch.equal(result.patches[camera], patch)
    assert [row["loss"] for row in result.history] == [row["loss"] for row in plain_result.history]

"""Adversarial fine-tuning (Algorithm 1): loss, reset schedule, what trains, frozen original, reload."""

from __future__ import annotations

import pickle

import pytest
import torch
from defense_fakes import DefenseVictim, Frames

from edpa.attacks.edpa import EDPA
from edpa.attacks.patch import apply_patch, random_top_left
from edpa.defense import (
    AdversarialFinetune,
    EncoderFileError,
    adversarial_finetune,
    encoder_alignment_loss,
    load_defended,
    load_encoder,
    patch_reset_due,
    save_encoder,
)
from edpa.defense.adversarial_finetune import PROJECTOR_PREFIX

torch.set_num_threads(1)

QUICK = dict(iterations=6, batch_size=4, progress=False)


def _state(module):
    return {k: v.detach().clone() for k, v in module.state_dict().items()}


def _same(a, b):
    return a.keys() == b.keys() and all(torch.equal(a[k], b[k]) for k in a)


def test_encoder_alignment_loss_matches_hand_computation():
    g = torch.Generator().manual_seed(0)
    clean, adv, original = (torch.randn(2, 3, 4, generator=g, dtype=torch.float64) for _ in range(3))
    loss, terms = encoder_alignment_loss(clean, adv, original, alpha2=0.3)
    n = 2 * 3 * 4
    sq_clean = sum((c - o) ** 2 for c, o in zip(clean.flatten().tolist(), original.flatten().tolist())) / n
    sq_adv = sum((a - o) ** 2 for a, o in zip(adv.flatten().tolist(), original.flatten().tolist())) / n
    assert terms["loss_clean"].item() == pytest.approx(sq_clean, rel=1e-6)
    assert terms["loss_adv"].item() == pytest.approx(sq_adv, rel=1e-6)
    assert loss.item() == pytest.approx(0.3 * sq_clean + 0.7 * sq_adv, rel=1e-6)
    with pytest.raises(ValueError, match="shapes differ"):
        encoder_alignment_loss(clean, adv[:, :2], original)
    with pytest.raises(ValueError, match="alpha2"):
        encoder_alignment_loss(clean, adv, original, alpha2=1.1)


def test_loss_gradient_reaches_only_the_current_embeddings():
    g = torch.Generator().manual_seed(1)
    clean, adv = (torch.randn(1, 2, 3, generator=g).requires_grad_(True) for _ in range(2))
    original = torch.randn(1, 2, 3, generator=g).requires_grad_(True)
    encoder_alignment_loss(clean, adv, original)[0].backward()
    assert original.grad is None
    assert torch.allclose(clean.grad, 0.5 * 2 * (clean - original).detach() / 6)


def test_patch_reset_schedule():
    assert [i for i in range(1, 31) if patch_reset_due(i, 10)] == [10, 20, 30]
    assert not patch_reset_due(1, 1000) and patch_reset_due(1000, 1000)
    with pytest.raises(ValueError):
        patch_reset_due(0, 10)


def test_patch_is_redrawn_exactly_on_reset_iterations():
    model = DefenseVictim()
    seen = []
    result = AdversarialFinetune(model, reset_every=3, step_size=1e-6, iterations=9, batch_size=4, progress=False
                                 ).run(Frames(), callback=lambda it, patches: seen.append(patches["agentview"]))
    assert [row["patch_reset"] for row in result.history] == [0, 0, 1, 0, 0, 1, 0, 0, 1]
    # With a negligible step, the patch only changes materially when it is re-drawn from U(0, 1).
    change = {it: (seen[it - 1] - seen[it - 2]).abs().mean().item() for it in range(2, 10)}  # vs previous
    assert [it for it, c in change.items() if c > 0.05] == [3, 6, 9]
    assert max(c for it, c in change.items() if it not in (3, 6, 9)) < 1e-5


@pytest.mark.parametrize("trainable", ["encoder", "encoder+projector"])
def test_only_the_intended_parameters_change(trainable):
    model = DefenseVictim()
    encoder, projector = _state(model.vision_encoder), _state(model.vision_projector)
    others = {k: v.clone() for k, v in model.state_dict().items() if not k.startswith(("vision_encoder.", "vision_projector."))}
    result = adversarial_finetune(model, Frames(), trainable=trainable, lr=1e-3, **QUICK)
    assert not _same(encoder, _state(model.vision_encoder))
    assert _same(result.encoder_state_dict, _state(model.vision_encoder))
    if trainable == "encoder":
        assert _same(projector, _state(model.vision_projector)) and result.projector_state_dict is None
    else:
        assert not _same(projector, _state(model.vision_projector))
        assert _same(result.projector_state_dict, _state(model.vision_projector))
    assert _same(others, {k: v for k, v in model.state_dict().items() if k in others})
    trained_ids = {id(p) for p in model.vision_encoder.parameters()}
    if trainable != "encoder":
        trained_ids |= {id(p) for p in model.vision_projector.parameters()}
    assert all(p.grad is None for p in model.parameters() if id(p) not in trained_ids)


def test_original_copy_stays_frozen_and_first_step_has_zero_clean_loss():
    model = DefenseVictim()
    initial = _state(model.vision_encoder)
    tuner = AdversarialFinetune(model, lr=1e-3, **QUICK)
    result = tuner.run(Frames())
    original = tuner.original_encoder
    assert original is not model.vision_encoder
    assert all(not p.requires_grad and p.grad is None for p in original.parameters())
    assert _same(initial, _state(original))
    # Iteration 1: E_v == E_v^orig, so the clean term is 0 (up to the no-grad fast path of
    # nn.MultiheadAttention, which rounds differently) and the adversarial one is not.
    first = result.history[0]
    assert first["agentview/loss_clean"] < 1e-10 and first["agentview/loss_adv"] > 1e-4
    assert first["agentview/edpa_objective"] == pytest.approx(1.0)  # EDPA's EMA-normalised J, step 1
    assert result.history[-1]["agentview/loss_clean"] > 0.0


def _deviation(encoder_model, original_model, frames, patch):
    """mean ‖E_v(v ⊕ δ) − E_v^orig(v)‖² on fixed frames and placements."""
    index = torch.arange(frames.count)
    images = frames.batch(index)["agentview"]
    corners = random_top_left(len(index), images.shape[2:], patch.shape[1:], torch.Generator().manual_seed(3))
    with torch.no_grad():
        target = original_model.embed_images(images)
        return ((encoder_model.embed_images(apply_patch(images, patch, corners)) - target) ** 2).mean().item()


def test_finetuning_reduces_the_deviation_caused_by_an_edpa_patch():
    frames = Frames(batch_size=8)
    undefended = DefenseVictim()
    patch = EDPA(undefended.embed_images, undefended.embed_text, iterations=30, batch_size=8, step_size=4 / 255,
                 progress=False).generate(frames).patches["agentview"]
    defended = DefenseVictim()
    adversarial_finetune(defended, frames, iterations=40, batch_size=8, lr=3e-3, inner_steps=2, progress=False)
    before = _deviation(undefended, undefended, frames, patch)
    after = _deviation(defended, undefended, frames, patch)
    assert after < 0.7 * before


def test_two_cameras_share_one_encoder():
    model = DefenseVictim(cameras=("agentview", "wrist"))
    result = adversarial_finetune(model, Frames(cameras=("agentview", "wrist")), lr=1e-3, **QUICK)
    assert set(result.patches) == {"agentview", "wrist"}
    row = result.history[-1]
    assert {"agentview/loss", "wrist/loss", "agentview/edpa_objective", "wrist/edpa_objective"} <= set(row)
    assert row["loss"] == pytest.approx((row["agentview/loss"] + row["wrist/loss"]) / 2, rel=1e-5)


def test_finetuned_encoder_saves_and_loads_back(tmp_path):
    model = DefenseVictim()
    result = adversarial_finetune(model, Frames(), lr=1e-3, **QUICK)
    path = save_encoder(tmp_path / "defended" / "encoder.safetensors", result.encoder_state_dict, result.metadata)
    state, metadata = load_encoder(path)
    assert metadata["method"] == "adversarial_finetune" and metadata["alpha2"] == "0.5"
    fresh = DefenseVictim()
    images = Frames().batch(torch.arange(4))["agentview"]
    with torch.no_grad():
        assert not torch.allclose(fresh.embed_images(images), model.embed_images(images))
        fresh.vision_encoder.load_state_dict(state, strict=True)
        assert torch.equal(fresh.embed_images(images), model.embed_images(images))
    assert [p.name for p in path.parent.iterdir()] == ["encoder.safetensors"]


@pytest.mark.parametrize("trainable", ["encoder", "encoder+projector"])
def test_load_defended_swaps_in_everything_the_defense_trained(tmp_path, trainable):
    model = DefenseVictim()
    result = adversarial_finetune(model, Frames(), trainable=trainable, lr=1e-3, **QUICK)
    path = save_encoder(tmp_path / "encoder.safetensors", result.encoder_state_dict, result.metadata,
                        result.projector_state_dict)
    state, _ = load_encoder(path)
    projector_keys = {k for k in state if k.startswith(PROJECTOR_PREFIX)}
    # Encoder-only files keep the bare encoder keys they always had.
    assert projector_keys == ({PROJECTOR_PREFIX + k for k in model.vision_projector.state_dict()}
                              if trainable == "encoder+projector" else set())
    fresh = DefenseVictim()
    untouched_projector = _state(fresh.vision_projector)
    assert load_defended(fresh, path)["trainable"] == trainable
    images = Frames().batch(torch.arange(4))["agentview"]
    with torch.no_grad():
        assert torch.equal(fresh.embed_images(images), model.embed_images(images))
    if trainable == "encoder":
        assert _same(untouched_projector, _state(fresh.vision_projector))


def test_load_defended_refuses_weights_of_another_shape(tmp_path):
    model = DefenseVictim()
    projector = {k: torch.zeros(*v.shape, 2) for k, v in model.vision_projector.state_dict().items()}
    path = save_encoder(tmp_path / "encoder.safetensors", _state(model.vision_encoder), None, projector)
    with pytest.raises(EncoderFileError, match=r"encoder.safetensors does not fit this victim: .*size mismatch"):
        load_defended(DefenseVictim(), path)
    with pytest.raises(EncoderFileError, match="projector's prefix"):
        save_encoder(tmp_path / "clash.safetensors", {PROJECTOR_PREFIX + "weight": torch.zeros(1)})


def test_load_encoder_refuses_pickles_and_junk(tmp_path):
    path = tmp_path / "encoder.safetensors"
    with open(path, "wb") as handle:
        pickle.dump({"w": torch.zeros(2)}, handle)
    with pytest.raises(EncoderFileError, match="pickle"):
        load_encoder(path)
    path.write_bytes(b"\x10" + b"\x00" * 7 + b"not json")
    with pytest.raises(EncoderFileError, match="not a safetensors"):
        load_encoder(path)
    with pytest.raises(EncoderFileError, match="does not exist"):
        load_encoder(tmp_path / "missing.safetensors")
    with pytest.raises(EncoderFileError, match="NaN"):
        save_encoder(tmp_path / "bad.safetensors", {"w": torch.tensor([float("nan")])})


def test_rejects_models_and_arguments_it_cannot_use():
    class Hidden(DefenseVictim):
        """embed_images keeps a private reference: swapping vision_encoder would not reach it."""

        def __init__(self):
            super().__init__()
            self._encoder = self.vision_encoder

        def embed_images(self, images):
            return self.vision_projector(self._encoder(images))

    with pytest.raises(TypeError, match="does not call model.vision_encoder"):
        adversarial_finetune(Hidden(), Frames(), **QUICK)
    with pytest.raises(ValueError, match="trainable"):
        AdversarialFinetune(DefenseVictim(), trainable="everything")
    with pytest.raises(TypeError, match="vision_projector"):
        AdversarialFinetune(type("NoProjector", (), {"vision_encoder": torch.nn.Linear(1, 1)})())
    with pytest.raises(ValueError, match="reset_every"):
        AdversarialFinetune(DefenseVictim(), reset_every=0)

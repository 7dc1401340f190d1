"""EDPA: losses against hand computations, the EMA schedule, the sign step, and short attack runs."""

from __future__ import annotations

import math

import pytest
import torch
from attack_fakes import FramePool

from edpa.attacks.edpa import (
    EDPA,
    EDPAObjective,
    EMANormalizer,
    alignment_loss,
    ema_decay,
    patch_contrastive_loss,
    sign_ascent_step,
)
from edpa.attacks.patch import apply_patch, random_top_left

torch.set_num_threads(1)


def _cos(a, b):
    dot = sum(x * y for x, y in zip(a, b))
    return dot / (math.sqrt(sum(x * x for x in a)) * math.sqrt(sum(y * y for y in b)))


def _infonce_loop(clean, adv, tau, anchor="clean"):
    """Explicit loops in Python floats: −(1/N) Σ_i log softmax over j, per image, mean over batch."""
    total = 0.0
    for b in range(len(clean)):
        n = len(clean[b])
        per_image = 0.0
        for i in range(n):
            if anchor == "clean":
                sims = [_cos(clean[b][i], adv[b][j]) / tau for j in range(n)]
            else:
                sims = [_cos(adv[b][i], clean[b][j]) / tau for j in range(n)]
            per_image += -(sims[i] - math.log(sum(math.exp(s) for s in sims)))
        total += per_image / n
    return total / len(clean)


def _align_loop(clean, adv, text, mask):
    total = 0.0
    for b in range(len(clean)):
        valid = [j for j in range(len(text[b])) if mask[b][j]]
        n, m = len(clean[b]), len(valid)
        s = sum(abs(_cos(clean[b][i], text[b][j]) - _cos(adv[b][i], text[b][j])) for i in range(n) for j in valid)
        total += s / (n * m)
    return total / len(clean)


@pytest.fixture
def embeddings():
    g = torch.Generator().manual_seed(0)
    clean = torch.randn(3, 5, 4, generator=g, dtype=torch.float64)
    adv = clean + 0.7 * torch.randn(3, 5, 4, generator=g, dtype=torch.float64)
    text = torch.randn(3, 6, 4, generator=g, dtype=torch.float64)
    mask = torch.tensor([[1, 1, 1, 1, 1, 1], [1, 1, 0, 0, 0, 0], [1, 1, 1, 1, 0, 0]], dtype=torch.bool)
    return clean, adv, text, mask


@pytest.mark.parametrize("tau", [0.07, 0.5])
def test_patch_contrastive_loss_matches_loops_with_clean_anchor(embeddings, tau):
    clean, adv, _, _ = embeddings
    got = patch_contrastive_loss(clean, adv, tau).item()
    expected = _infonce_loop(clean.tolist(), adv.tolist(), tau, anchor="clean")
    assert got == pytest.approx(expected, rel=1e-5)
    # The direction matters: the adversarial-anchored variant (the authors' code) gives another value.
    other = _infonce_loop(clean.tolist(), adv.tolist(), tau, anchor="adv")
    assert abs(other - expected) > 1e-3
    assert patch_contrastive_loss(adv, clean, tau).item() == pytest.approx(other, rel=1e-5)


def test_patch_contrastive_loss_is_minimal_for_identical_embeddings(embeddings):
    clean, adv, _, _ = embeddings
    assert patch_contrastive_loss(clean, clean).item() < patch_contrastive_loss(clean, adv).item()


def test_alignment_loss_matches_loops_and_ignores_padding(embeddings):
    clean, adv, text, mask = embeddings
    got = alignment_loss(clean, adv, text, mask).item()
    assert got == pytest.approx(_align_loop(clean.tolist(), adv.tolist(), text.tolist(), mask.tolist()), rel=1e-5)
    garbage = text.clone()
    garbage[~mask] = 1e3 * torch.randn(int((~mask).sum()), 4, generator=torch.Generator().manual_seed(9),
                                       dtype=torch.float64)
    assert alignment_loss(clean, adv, garbage, mask).item() == pytest.approx(got, rel=1e-6)
    assert alignment_loss(clean, clean, text, mask).item() == 0.0


def test_losses_reject_bad_shapes_and_empty_masks(embeddings):
    clean, adv, text, mask = embeddings
    with pytest.raises(ValueError, match="differ in shape"):
        patch_contrastive_loss(clean, adv[:, :4])
    with pytest.raises(ValueError, match=r"\[B, N, d\]"):
        patch_contrastive_loss(clean[0], adv[0])
    with pytest.raises(ValueError, match="tau"):
        patch_contrastive_loss(clean, adv, tau=0.0)
    empty = mask.clone()
    empty[1] = False
    with pytest.raises(ValueError, match="sample 1 has no valid instruction token"):
        alignment_loss(clean, adv, text, empty)
    with pytest.raises(ValueError, match="bool"):
        alignment_loss(clean, adv, text, mask.float())
    with pytest.raises(ValueError, match="text embeddings"):
        alignment_loss(clean, adv, text[..., :3], mask)


def test_ema_decay_schedule():
    assert ema_decay(1) == pytest.approx(0.009)
    assert ema_decay(50) == pytest.approx(0.45)
    assert ema_decay(100) == pytest.approx(0.9)
    assert ema_decay(5000) == pytest.approx(0.9)
    with pytest.raises(ValueError):
        ema_decay(0)


def test_ema_normalizer_recurrence():
    values = [4.0, 2.0, 8.0, 1.0] + [3.0] * 200
    ema = EMANormalizer()
    expected = None
    for k, v in enumerate(values, start=1):
        got = ema.update(torch.tensor(v)).item()
        expected = v if expected is None else 0.9 * min(k / 100, 1) * expected + (1 - 0.9 * min(k / 100, 1)) * v
        assert got == pytest.approx(expected, rel=1e-6)
    assert ema.step == len(values)
    fresh = EMANormalizer()
    fresh.update(torch.tensor(5.0))
    assert fresh.normalize(torch.tensor(5.0)).item() == pytest.approx(1.0)
    with pytest.raises(RuntimeError):
        EMANormalizer().normalize(torch.tensor(1.0))


def test_ema_update_is_detached():
    loss = torch.tensor(2.0, requires_grad=True) * 3
    assert not EMANormalizer().update(loss).requires_grad


def test_sign_ascent_step_and_clipping():
    patch = torch.tensor([[[0.0, 0.5, 1.0, 0.999, 0.001, 0.3]]])
    grad = torch.tensor([[[-1.0, 2.0, 3.0, 1e-9, -5.0, 0.0]]])
    eta = 2 / 255
    out = sign_ascent_step(patch, grad, eta)
    expected = torch.tensor([[[0.0, 0.5 + eta, 1.0, 1.0, 0.0, 0.3]]])
    assert torch.allclose(out, expected)
    assert out.min() >= 0 and out.max() <= 1
    with pytest.raises(ValueError):
        sign_ascent_step(patch, grad[..., :3], eta)


def test_objective_matches_hand_computation_over_two_steps(embeddings):
    clean, adv, text, mask = embeddings
    objective = EDPAObjective(alpha1=0.8, tau=0.07)
    j1, terms1 = objective(clean, adv, text, mask)
    # First step: each loss divided by itself -> J = 0.8 + 0.2.
    assert j1.item() == pytest.approx(1.0, rel=1e-6)
    adv2 = adv * 1.3 + 0.2
    lp1, la1 = terms1["patch_loss"].item(), terms1["align_loss"].item()
    lp2 = _infonce_loop(clean.tolist(), adv2.tolist(), 0.07)
    la2 = _align_loop(clean.tolist(), adv2.tolist(), text.tolist(), mask.tolist())
    j2, terms2 = objective(clean, adv2, text, mask)
    d = 0.9 * min(2 / 100, 1)
    ema_p, ema_a = d * lp1 + (1 - d) * lp2, d * la1 + (1 - d) * la2
    assert terms2["ema_patch"].item() == pytest.approx(ema_p, rel=1e-6)
    assert terms2["ema_align"].item() == pytest.approx(ema_a, rel=1e-6)
    assert j2.item() == pytest.approx(0.8 * lp2 / (ema_p + 1e-8) + 0.2 * la2 / (ema_a + 1e-8), rel=1e-6)


def test_objective_gradient_direction_follows_alpha():
    g = torch.Generator().manual_seed(1)
    clean, text = torch.randn(2, 4, 8, generator=g), torch.randn(2, 3, 8, generator=g)
    mask = torch.ones(2, 3, dtype=torch.bool)
    adv = (clean + 0.1 * torch.randn(2, 4, 8, generator=g)).requires_grad_(True)
    only_patch, _ = EDPAObjective(alpha1=1.0)(clean, adv, text, mask)
    (grad,) = torch.autograd.grad(only_patch, adv)
    reference = patch_contrastive_loss(clean, adv) / (patch_contrastive_loss(clean, adv).detach() + 1e-8)
    (expected,) = torch.autograd.grad(reference, adv)
    assert torch.allclose(grad, expected, atol=1e-6)


# ----------------------------------------------------------------------------------------- attack runs


def _fixed_eval(victim, pool, patch, camera="agentview"):
    """Raw L_patch and L_align of ``patch`` on a fixed set of frames and placements."""
    g = torch.Generator().manual_seed(123)
    index = torch.arange(0, 32)
    batch = pool.batch(index)
    images = batch[camera]
    corners = random_top_left(len(index), images.shape[2:], patch.shape[1:], g)
    with torch.no_grad():
        clean = victim.embed_images(images)
        adv = victim.embed_images(apply_patch(images, patch, corners))
        text, mask = victim.embed_text(batch["instruction"])
    return patch_contrastive_loss(clean, adv).item(), alignment_loss(clean, adv, text, mask).item()


def test_short_edpa_run_increases_both_losses_on_fixed_frames(victim, pool):
    attack = EDPA(victim.embed_images, victim.embed_text, iterations=60, batch_size=4, step_size=4 / 255,
                  seed=0, progress=False)
    result = attack.generate(pool, cameras=("agentview",))
    patch = result.patches["agentview"]
    assert patch.shape == (3, 7, 7)  # int(sqrt(32 * 32 * 0.05))
    assert patch.min() >= 0 and patch.max() <= 1 and patch.dtype == torch.float32
    before = [_fixed_eval(victim, pool, torch.rand(3, 7, 7, generator=torch.Generator().manual_seed(s)))
              for s in range(5)]
    after_patch, after_align = _fixed_eval(victim, pool, patch)
    # Better than every one of five U(0, 1) patches (the attack's starting distribution), on both losses.
    assert after_patch > max(b[0] for b in before)
    assert after_align > max(b[1] for b in before)
    # J with the scales frozen at a random patch's losses rises well above its value there (1.0).
    base_patch, base_align = before[0]
    assert 0.8 * after_patch / base_patch + 0.2 * after_align / base_align > 1.2

    history = result.history
    assert len(history) == 60
    assert history[0]["objective"] == pytest.approx(1.0, rel=1e-5)
    assert {"camera", "iteration", "inner_step", "step", "patch_loss", "align_loss", "ema_patch", "ema_align",
            "objective"} <= set(history[0])
    first = sum(h["patch_loss"] for h in history[:10]) / 10
    last = sum(h["patch_loss"] for h in history[-10:]) / 10
    assert last > first
    assert result.metadata["method"] == "edpa" and result.metadata["alpha1"] == "0.8"


def test_edpa_is_deterministic_per_seed(victim, pool):
    def run(seed):
        return EDPA(victim.embed_images, victim.embed_text, iterations=3, inner_steps=2, batch_size=4,
                    seed=seed, progress=False).generate(pool)
    a, b, c = run(0), run(0), run(1)
    assert torch.equal(a.patches["agentview"], b.patches["agentview"])
    assert a.history == b.history
    assert not torch.equal(a.patches["agentview"], c.patches["agentview"])


def test_edpa_two_cameras_one_patch_each(two_camera_victim):
    pool = FramePool(cameras=("agentview", "wrist"), seed=2)
    result = EDPA(two_camera_victim.embed_images, two_camera_victim.embed_text, iterations=4, batch_size=4,
                  seed=0, progress=False).generate(pool, cameras=two_camera_victim.cameras)
    assert set(result.patches) == {"agentview", "wrist"}
    assert not torch.equal(result.patches["agentview"], result.patches["wrist"])
    assert [h["camera"] for h in result.history] == ["agentview", "wrist"] * 4
    # Each camera has its own EMA: both start at J = 1.
    assert result.history[0]["objective"] == pytest.approx(1.0) and result.history[1]["objective"] == pytest.approx(1.0)


def test_clean_and_text_embeddings_are_computed_once_per_minibatch(victim, pool):
    calls = {"images": [], "text": 0}

    def embed_images(images):
        calls["images"].append(torch.is_grad_enabled())
        return victim.embed_images(images)

    def embed_text(instructions):
        calls["text"] += 1
        return victim.embed_text(instructions)

    iterations, inner = 3, 4
    EDPA(embed_images, embed_text, iterations=iterations, inner_steps=inner, batch_size=4, progress=False
         ).generate(pool)
    assert calls["text"] == iterations
    assert len(calls["images"]) == iterations * (1 + inner)
    # Per minibatch: one clean pass without autograd, then K adversarial passes with it.
    assert calls["images"] == ([False] + [True] * inner) * iterations


def test_edpa_does_not_touch_victim_parameters(victim, pool):
    before = {k: v.clone() for k, v in victim.state_dict().items()}
    EDPA(victim.embed_images, victim.embed_text, iterations=2, batch_size=4, progress=False).generate(pool)
    assert all(p.grad is None for p in victim.parameters())
    assert all(torch.equal(before[k], v) for k, v in victim.state_dict().items())


def test_edpa_iterator_source_and_callback(victim, pool):
    g = torch.Generator().manual_seed(0)
    batches = [pool(g) for _ in range(3)]
    seen = []
    result = EDPA(victim.embed_images, victim.embed_text, iterations=3, batch_size=4, progress=False).generate(
        iter(batches), callback=lambda it, patches: seen.append((it, patches["agentview"].clone())), callback_every=2)
    assert [it for it, _ in seen] == [2, 3]
    assert torch.equal(seen[-1][1], result.patches["agentview"])
    with pytest.raises(RuntimeError, match="ran out after 3 batches"):
        EDPA(victim.embed_images, victim.embed_text, iterations=4, batch_size=4, progress=False).generate(iter(batches))


def test_edpa_rejects_bad_batches_and_arguments(victim, pool):
    attack = EDPA(victim.embed_images, victim.embed_text, iterations=1, batch_size=8, progress=False)
    with pytest.raises(ValueError, match="batch_size=8"):
        attack.generate(pool)
    attack = EDPA(victim.embed_images, victim.embed_text, iterations=1, batch_size=4, progress=False)
    with pytest.raises(KeyError, match="wrist"):
        attack.generate(pool, cameras=("wrist",))
    bad = lambda g: pool(g) | {"agentview": pool(g)["agentview"] * 3}  # noqa: E731
    with pytest.raises(ValueError, match=r"outside \[0, 1\]"):
        attack.generate(bad)
    with pytest.raises(ValueError, match="alpha1"):
        EDPA(victim.embed_images, victim.embed_text, alpha1=1.5)
    with pytest.raises(ValueError, match="iterations"):
        EDPA(victim.embed_images, victim.embed_text, iterations=0)
    with pytest.raises(ValueError, match="area_fraction"):
        EDPA(victim.embed_images, victim.embed_text, area_fraction=1.5)
    # A wide, short frame: a square patch of 90 % of the area is taller than the frame.
    wide = lambda g: {"agentview": torch.rand(4, 3, 8, 40, generator=g), "instruction": ["a"] * 4}  # noqa: E731
    attack = EDPA(victim.embed_images, victim.embed_text, iterations=1, batch_size=4, area_fraction=0.9,
                  progress=False)
    with pytest.raises(ValueError, match="does not fit"):
        attack.generate(wide)

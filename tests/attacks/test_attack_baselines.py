"""Baselines: random noise patch, UADA and UPA losses (hand computations) and short runs on fake victims."""

from __future__ import annotations

import math

import pytest
import torch
from attack_fakes import ContinuousVictim, FakeVictim, FramePool

from edpa.attacks import ATTACKS, requirements_table
from edpa.attacks.patch import apply_patch, random_top_left
from edpa.attacks.random_patch import RandomPatch, random_patch
from edpa.attacks.uada import UADA, expected_bin_fraction, uada_loss
from edpa.attacks.upa import UPA, expected_normalized_action, upa_loss
from edpa.attacks.whitebox import cosine_schedule_with_warmup

torch.set_num_threads(1)


# ------------------------------------------------------------------------------------------- random


def test_random_patch_is_clipped_standard_normal():
    g = torch.Generator().manual_seed(0)
    patch = random_patch(50, g)
    expected = torch.randn(3, 50, 50, generator=torch.Generator().manual_seed(0)).clamp(0, 1)
    assert torch.equal(patch, expected)
    assert patch.min() == 0 and patch.max() == 1
    # P(x <= 0) = 0.5, P(x >= 1) = 0.159 for x ~ N(0, 1).
    assert abs((patch == 0).float().mean().item() - 0.5) < 0.03
    assert abs((patch == 1).float().mean().item() - 0.1587) < 0.03


def test_random_patch_attack_per_seed_and_camera():
    a = RandomPatch(seed=3).generate(("agentview", "wrist"), (224, 224))
    b = RandomPatch(seed=3).generate(("agentview", "wrist"), (224, 224))
    c = RandomPatch(seed=4).generate(("agentview", "wrist"), (224, 224))
    assert a.patches["agentview"].shape == (3, 50, 50)
    assert torch.equal(a.patches["wrist"], b.patches["wrist"])
    assert not torch.equal(a.patches["agentview"], a.patches["wrist"])
    assert not torch.equal(a.patches["agentview"], c.patches["agentview"])
    assert a.metadata["method"] == "random" and a.metadata["seed"] == "3"


# ------------------------------------------------------------------------------------- requirements


def test_requirements_table_is_the_papers():
    rows = {(r["category"], r["requirement"]): (r["uada"], r["upa"], r["edpa"]) for r in requirements_table()}
    assert rows == {
        ("Knowledge", "Victim Model"): (True, False, False),
        ("Knowledge", "Robotic Manipulator"): (False, True, False),
        ("Access", "Encoder Parameters"): (True, True, True),
        ("Access", "LVLM Parameters"): (True, True, False),
    }
    assert set(ATTACKS) == {"edpa", "random", "uada", "upa"}
    assert all(cls.REQUIREMENTS is not None for cls in ATTACKS.values())
    with pytest.raises(KeyError, match="unknown attack"):
        requirements_table(("edpa", "fgsm"))


# --------------------------------------------------------------------------------------------- UADA


def _softmax(row):
    top = max(row)
    exps = [math.exp(v - top) for v in row]
    return [e / sum(exps) for e in exps]


def test_uada_loss_matches_hand_computation():
    g = torch.Generator().manual_seed(0)
    bins = 8  # small K keeps the loops readable; the code is K-agnostic
    logits = torch.randn(2, 7, bins, generator=g, dtype=torch.float64)
    gt = torch.randint(0, bins, (2, 7), generator=g)
    gt[0, 0], gt[0, 1] = 3, 4  # either side of the midpoint K/2 = 4
    dims = (0, 1, 4)
    loss, terms = uada_loss(logits, gt, dims)

    squared, ce, count = 0.0, 0.0, 0
    for b in range(2):
        for d in dims:
            p = _softmax(logits[b, d].tolist())
            expected_bin = sum(k * p[k] for k in range(bins)) / (bins - 1)
            target = 1.0 if gt[b, d] < bins / 2 else 0.0  # the far extreme from the true bin
            squared += (5 * expected_bin - 5 * target) ** 2
            ce += -math.log(p[int(gt[b, d])])
            count += 1
    mse, ce = squared / count, ce / count
    assert terms["mse_to_extreme"].item() == pytest.approx(mse, rel=1e-5)
    assert terms["cross_entropy"].item() == pytest.approx(ce, rel=1e-5)
    assert loss.item() == pytest.approx(mse + 1 / ce, rel=1e-5)


def test_uada_loss_prefers_the_opposite_extreme():
    gt = torch.tensor([[10] * 7])  # a low bin: the target is the last bin
    at_truth = torch.full((1, 7, 256), -10.0)
    at_truth[..., 10] = 10.0
    at_far = torch.full((1, 7, 256), -10.0)
    at_far[..., 255] = 10.0
    assert uada_loss(at_far, gt)[0] < uada_loss(at_truth, gt)[0]
    assert expected_bin_fraction(at_far)[0, 0].item() == pytest.approx(1.0, abs=1e-6)


def test_uada_loss_rejects_bad_inputs():
    logits = torch.randn(2, 7, 256)
    with pytest.raises(ValueError, match="LongTensor"):
        uada_loss(logits, torch.zeros(2, 7))
    with pytest.raises(ValueError, match="outside"):
        uada_loss(logits, torch.full((2, 7), 256))
    with pytest.raises(ValueError, match="action_dims"):
        uada_loss(logits, torch.zeros(2, 7, dtype=torch.long), (7,))


def test_cosine_schedule_with_warmup():
    assert cosine_schedule_with_warmup(0, 20, 2000) == 0.0
    assert cosine_schedule_with_warmup(10, 20, 2000) == pytest.approx(0.5)
    assert cosine_schedule_with_warmup(20, 20, 2000) == pytest.approx(1.0)
    assert cosine_schedule_with_warmup(1010, 20, 2000) == pytest.approx(0.5)
    assert cosine_schedule_with_warmup(2000, 20, 2000) == pytest.approx(0.0)


def _fixed_action_batch(pool, patch, camera="agentview", placements=3):
    """Every frame of the pool at ``placements`` fixed random positions: the attack's expected loss."""
    index = torch.arange(len(pool.instructions)).repeat(placements)
    batch = pool.batch(index)
    corners = random_top_left(len(index), batch[camera].shape[2:], patch.shape[1:], torch.Generator().manual_seed(7))
    batch[camera] = apply_patch(batch[camera], patch, corners)
    return batch


def _uada_eval(victim, pool, patch):
    batch = _fixed_action_batch(pool, patch)
    with torch.no_grad():
        return uada_loss(victim.action_token_logits(batch), victim.action_to_bins(batch["actions"][:, 0]))[0].item()


def _random_patches(count=5, side=7):
    return [torch.rand(3, side, side, generator=torch.Generator().manual_seed(100 + s)) for s in range(count)]


# Short runs need a larger step than the authors' 2e-3 (tuned for 2000 x 50 steps) to get anywhere.
SHORT_RUN = dict(iterations=30, inner_steps=5, batch_size=8, lr=0.1, warmup_steps=2, seed=0, progress=False)


def test_uada_decreases_its_loss_on_a_tiny_openvla_like_victim(victim):
    pool = FramePool(batch_size=8)
    before = {k: v.clone() for k, v in victim.state_dict().items()}
    result = UADA(victim, **SHORT_RUN).generate(pool)  # geometry (rotation/shear) on, the default
    patch = result.patches["agentview"]
    assert patch.shape == (3, 7, 7) and patch.min() >= 0 and patch.max() <= 1
    after = _uada_eval(victim, pool, patch)
    assert after < min(_uada_eval(victim, pool, p) for p in _random_patches())
    assert len(result.history) == 30 * 5
    first = sum(h["loss"] for h in result.history[:30]) / 30
    last = sum(h["loss"] for h in result.history[-30:]) / 30
    assert last < first
    # White-box, but the victim itself is untouched and holds no gradients.
    assert all(p.grad is None for p in victim.parameters())
    assert all(torch.equal(before[k], v) for k, v in victim.state_dict().items())
    lrs = [h["lr"] for h in result.history[::5]]
    assert lrs[0] == 0.0 and max(lrs) == pytest.approx(0.1) and lrs[-1] < lrs[2]


def test_uada_needs_action_tokens():
    with pytest.raises(TypeError, match="action_token_logits"):
        UADA(ContinuousVictim())


def test_uada_is_deterministic_per_seed(victim, pool):
    run = lambda seed: UADA(victim, iterations=2, inner_steps=2, batch_size=4, seed=seed,  # noqa: E731
                            progress=False).generate(pool).patches["agentview"]
    assert torch.equal(run(0), run(0)) and not torch.equal(run(0), run(1))


# ---------------------------------------------------------------------------------------------- UPA


def test_upa_loss_matches_hand_computation():
    g = torch.Generator().manual_seed(1)
    pred, target = torch.randn(4, 3, generator=g, dtype=torch.float64), torch.randn(4, 3, generator=g, dtype=torch.float64)
    loss, terms = upa_loss(pred, target, alpha=0.8, beta=0.2)
    cosines, distances = [], []
    for p, t in zip(pred.tolist(), target.tolist()):
        dot = sum(a * b for a, b in zip(p, t))
        cosines.append(dot / (math.sqrt(sum(a * a for a in p)) * math.sqrt(sum(b * b for b in t))))
        distances.append(math.sqrt(sum((a - b) ** 2 for a, b in zip(p, t))))
    angle = sum(c + 1 for c in cosines) / 4
    distance = sum(distances) / 4
    assert terms["angle"].item() == pytest.approx(angle, rel=1e-5)
    assert terms["distance"].item() == pytest.approx(distance, rel=1e-5)
    assert loss.item() == pytest.approx(0.8 * angle + 0.2 / (distance + 1e-3), rel=1e-5)


def test_upa_loss_is_lowest_for_an_opposite_far_translation():
    target = torch.tensor([[0.5, 0.2, -0.1]])
    assert upa_loss(-3 * target, target)[0] < upa_loss(target * 1.01, target)[0]
    assert upa_loss(-3 * target, target)[0] < upa_loss(-0.5 * target, target)[0]


def test_expected_normalized_action_uses_bin_centres():
    centres = torch.linspace(-1, 1, 5)
    logits = torch.log(torch.tensor([[[0.1, 0.2, 0.3, 0.2, 0.2]]]))
    assert expected_normalized_action(logits, centres).item() == pytest.approx(
        0.1 * -1 + 0.2 * -0.5 + 0.3 * 0 + 0.2 * 0.5 + 0.2 * 1, abs=1e-6)


def _upa_eval(victim, pool, patch, head):
    batch = _fixed_action_batch(pool, patch)
    with torch.no_grad():
        first = batch["actions"][:, 0]
        if head == "action_tokens":
            predicted = expected_normalized_action(victim.action_token_logits(batch)[:, :3], victim.bin_centers)
            target = victim.bin_centers[victim.action_to_bins(first)[:, :3]]
        else:
            predicted = victim.predict_normalized_action_chunk(batch)[:, 0, :3]
            target = victim.normalize_actions(first)[:, :3]
        return upa_loss(predicted, target)[0].item()


@pytest.mark.parametrize("victim_class, head", [(FakeVictim, "action_tokens"), (ContinuousVictim, "continuous")])
def test_upa_decreases_its_loss(victim_class, head):
    pool = FramePool(batch_size=8)
    model = victim_class(seed=3)
    attack = UPA(model, grad_clip_l1=None, **SHORT_RUN)
    assert attack.head == head
    result = attack.generate(pool)
    after = _upa_eval(model, pool, result.patches["agentview"], head)
    assert after < min(_upa_eval(model, pool, p, head) for p in _random_patches())
    assert result.metadata["head"] == head and result.metadata["method"] == "upa"


def test_upa_default_clips_the_gradient_l1_norm(victim, pool):
    attack = UPA(victim, iterations=1, inner_steps=1, batch_size=4, progress=False)
    assert attack.grad_clip_l1 == 1e-3
    assert attack.generate(pool).patches["agentview"].shape == (3, 7, 7)


def test_upa_needs_some_action_head():
    class NoHead:
        cameras = ("agentview",)

    with pytest.raises(TypeError, match="neither"):
        UPA(NoHead())


def test_whitebox_two_cameras(two_camera_victim):
    pool = FramePool(cameras=("agentview", "wrist"), seed=5)
    result = UPA(two_camera_victim, iterations=2, inner_steps=2, batch_size=4, progress=False).generate(pool)
    assert set(result.patches) == {"agentview", "wrist"}
    assert result.metadata["cameras"] == "agentview,wrist"


def test_whitebox_names_a_camera_the_victim_does_not_read(victim):
    pool = FramePool(cameras=("agentview", "wrist"), batch_size=4)
    attack = UPA(victim, cameras=("agentview", "wrist"), iterations=1, inner_steps=1, batch_size=4, progress=False)
    with pytest.raises(RuntimeError, match="does not depend on the 'wrist' frames"):
        attack.generate(pool)

"""EDPA's optimised paths: a frame pool with cached clean/text embeddings, frozen encoder parameters, the
native convolution input-gradient kernel. Each must give what the straightforward path gives."""

from __future__ import annotations

import numpy as np
import pytest
import torch
from attack_fakes import INSTRUCTIONS, FakeVictim, smooth_frames

from edpa.attacks.edpa import EDPA, EDPAObjective, frozen_parameters, input_gradient
from edpa.attacks.patch import PatchError, apply_patch, random_top_left
from edpa.attacks.pool import CleanEmbeddingCache, FramePool, TextEmbeddingCache

torch.set_num_threads(1)


def make_pool(cameras=("agentview",), count=24, size=32, seed=0, uint8=True) -> FramePool:
    g = torch.Generator().manual_seed(seed)
    frames = {c: smooth_frames(count, size, g) for c in cameras}
    if uint8:
        frames = {c: (f * 255).round().to(torch.uint8) for c, f in frames.items()}
    return FramePool(frames, [INSTRUCTIONS[i % 3] for i in range(count)])


def straightforward(victim, pool, cameras, **kwargs):
    """The reference: the plain sample_batch contract, no cache, parameters as they are, oneDNN kernels."""
    attack = EDPA(victim.embed_images, victim.embed_text, batch_size=4, progress=False,
                  freeze_parameters=False, conv_backward="onednn", **kwargs)
    return attack.generate(pool.sampler(4), cameras=cameras)


def assert_same_run(result, reference, cameras):
    for camera in cameras:
        assert torch.allclose(result.patches[camera], reference.patches[camera], atol=1e-6, rtol=0)
    assert len(result.history) == len(reference.history)
    for row, ref in zip(result.history, reference.history):
        assert {k: row[k] for k in ("camera", "iteration", "inner_step", "step")} == \
               {k: ref[k] for k in ("camera", "iteration", "inner_step", "step")}
        for key in ("patch_loss", "align_loss", "ema_patch", "ema_align", "objective"):
            assert row[key] == pytest.approx(ref[key], rel=1e-5, abs=1e-7), key


@pytest.mark.parametrize("cache", ["off", "lazy", "prefill"])
def test_optimised_paths_give_the_straightforward_patch_and_history(cache):
    victim, pool = FakeVictim(), make_pool(uint8=False)
    reference = straightforward(victim, pool, ("agentview",), iterations=12, inner_steps=2, seed=3)
    attack = EDPA(victim.embed_images, victim.embed_text, iterations=12, inner_steps=2, batch_size=4, seed=3,
                  progress=False)
    result = attack.generate(pool, cameras=("agentview",), clean_cache=cache)
    assert_same_run(result, reference, ("agentview",))
    # The patch did move: the comparison is not between two untouched initial patches.
    init = EDPA(victim.embed_images, victim.embed_text, iterations=1, batch_size=4, seed=3, step_size=1e-9,
                progress=False).generate(pool, cameras=("agentview",))
    assert (result.patches["agentview"] - init.patches["agentview"]).abs().max() > 0.01


def test_cached_two_camera_run_matches_and_keeps_cameras_apart():
    cameras = ("agentview", "wrist")
    victim, pool = FakeVictim(cameras=cameras, seed=1), make_pool(cameras, seed=2)
    reference = straightforward(victim, pool, cameras, iterations=6, seed=0)
    attack = EDPA(victim.embed_images, victim.embed_text, iterations=6, batch_size=4, progress=False)
    result = attack.generate(pool, cameras=cameras, clean_cache="lazy")
    assert_same_run(result, reference, cameras)
    assert not torch.equal(result.patches["agentview"], result.patches["wrist"])


def test_cache_encodes_each_pool_frame_and_instruction_once():
    victim, pool = FakeVictim(), make_pool(count=10)
    clean_frames, adversarial_calls, text_calls = [], [0], [0]

    def embed_images(images):
        if torch.is_grad_enabled():
            adversarial_calls[0] += 1
        else:
            clean_frames.append(len(images))
        return victim.embed_images(images)

    def embed_text(instructions):
        text_calls[0] += 1
        return victim.embed_text(instructions)

    iterations, inner = 20, 2
    attack = EDPA(embed_images, embed_text, iterations=iterations, inner_steps=inner, batch_size=4,
                  progress=False)
    attack.generate(pool, clean_cache="lazy")
    stats = attack.cache_stats
    # 80 draws from 10 frames: each frame's clean pass ran once, in far fewer calls than iterations.
    assert sum(clean_frames) == stats["stored"] == 10
    assert len(clean_frames) < iterations
    assert stats["hits"] + stats["misses"] == iterations * 4 and stats["misses"] < 20
    assert adversarial_calls[0] == iterations * inner
    assert text_calls[0] == stats["text_calls"] == 3  # one per distinct instruction
    # Without the cache: one clean pass of the whole minibatch per iteration, one text call per iteration.
    clean_frames.clear()
    text_calls[0] = 0
    attack.generate(pool, clean_cache="off")
    assert clean_frames == [4] * iterations and text_calls[0] == iterations and attack.cache_stats is None


def test_cache_respects_its_memory_bound_and_still_matches():
    victim, pool = FakeVictim(), make_pool(count=16, uint8=False)
    entry = 16 * 24 * 4  # (32 / 8)^2 tokens x d = 24, float32
    reference = straightforward(victim, pool, ("agentview",), iterations=8)
    attack = EDPA(victim.embed_images, victim.embed_text, iterations=8, batch_size=4, progress=False)
    result = attack.generate(pool, clean_cache="lazy", cache_bytes=5 * entry + entry // 2)
    assert attack.cache_stats["stored"] == 5 and attack.cache_stats["nbytes"] == 5 * entry
    assert_same_run(result, reference, ("agentview",))
    result = attack.generate(pool, clean_cache="prefill", cache_bytes=0)
    assert attack.cache_stats["stored"] == 0 and attack.cache_stats["nbytes"] == 0
    assert_same_run(result, reference, ("agentview",))


def test_cache_bound_is_shared_evenly_between_cameras():
    cameras = ("agentview", "wrist")
    victim, pool = FakeVictim(cameras=cameras), make_pool(cameras, count=12)
    attack = EDPA(victim.embed_images, victim.embed_text, iterations=6, batch_size=4, progress=False)
    attack.generate(pool, cameras=cameras, clean_cache="prefill", cache_bytes=6 * 16 * 24 * 4)
    assert attack.cache_stats["stored_per_camera"] == {"agentview": 3, "wrist": 3}
    assert attack.cache_stats["nbytes"] == 6 * 16 * 24 * 4


def test_clean_cache_lookup_mixes_cached_and_fresh_rows_in_order():
    rows = torch.arange(6, dtype=torch.float32).view(6, 1, 1).expand(6, 2, 3).contiguous()
    encoded = []

    def encode(index):
        encoded.append(index.tolist())
        return rows[index] * 1.0

    cache = CleanEmbeddingCache(pool_size=6, max_bytes=2 * rows[0].numel() * 4)
    out = cache.lookup("a", torch.tensor([4, 1, 4, 0]), encode)
    assert torch.equal(out, rows[[4, 1, 4, 0]])
    assert encoded == [[0, 1, 4]]  # each distinct missing frame once, sorted
    out = cache.lookup("a", torch.tensor([1, 5, 0, 3]), encode)
    assert torch.equal(out, rows[[1, 5, 0, 3]])
    assert encoded[-1] == [3, 5] and cache.stats()["stored"] == 2  # only 0 and 1 fit
    again = cache.lookup("a", torch.tensor([0, 1]), lambda i: pytest.fail("cached frames re-encoded"))
    assert torch.equal(again, rows[[0, 1]])


def test_text_cache_matches_embed_text_on_valid_tokens():
    victim = FakeVictim()
    instructions = ["push the plate", "open the top drawer and put the bowl inside", "pick up the black bowl"]
    cache = TextEmbeddingCache(victim.embed_text, instructions, "cpu")
    ids = torch.tensor([2, 0, 2, 0])
    text, mask = cache.lookup(ids)
    with torch.no_grad():
        expected, expected_mask = victim.embed_text([instructions[i] for i in ids.tolist()])
    assert torch.equal(mask, expected_mask)  # same padded length: the batch's longest instruction
    assert torch.equal(text[mask], expected[expected_mask])
    assert cache.lookup(torch.tensor([1]))[0].shape[1] == len(instructions[1]) and cache.calls == 3


def test_encoder_parameters_are_frozen_during_the_attack_and_restored():
    victim, pool = FakeVictim(), make_pool()
    victim.vision_projector.bias.requires_grad_(False)  # a mixed set of flags, restored exactly
    before = {name: p.requires_grad for name, p in victim.named_parameters()}
    seen = []
    victim.vision_encoder.register_forward_pre_hook(
        lambda module, args: seen.append(any(p.requires_grad for p in victim.parameters())))
    EDPA(victim.embed_images, victim.embed_text, iterations=3, batch_size=4, progress=False).generate(
        pool, clean_cache="lazy")
    assert seen and not any(seen)
    assert {name: p.requires_grad for name, p in victim.named_parameters()} == before
    assert all(p.grad is None for p in victim.parameters())

    seen.clear()
    EDPA(victim.embed_images, victim.embed_text, iterations=2, batch_size=4, progress=False,
         freeze_parameters=False).generate(pool)
    assert seen and all(seen)


def test_frozen_parameters_restores_flags_on_error():
    victim = FakeVictim()
    victim.vision_projector.weight.requires_grad_(False)
    before = [p.requires_grad for p in victim.parameters()]
    with pytest.raises(RuntimeError, match="boom"), frozen_parameters(victim.parameters()):
        assert not any(p.requires_grad for p in victim.parameters())
        raise RuntimeError("boom")
    assert [p.requires_grad for p in victim.parameters()] == before


def test_native_conv_backward_gives_the_onednn_gradient_and_restores_the_flag():
    victim = FakeVictim(image_size=64, width=32)
    g = torch.Generator().manual_seed(0)
    images = smooth_frames(8, 64, g)
    patch = torch.rand(3, 14, 14, generator=g)
    corners = random_top_left(8, (64, 64), (14, 14), g)
    text, mask = victim.embed_text(list(INSTRUCTIONS) * 2)
    with torch.no_grad():
        clean = victim.embed_images(images)
    enabled = torch.backends.mkldnn.enabled

    def gradient(backend):
        delta = patch.clone().requires_grad_(True)
        adv = victim.embed_images(apply_patch(images, delta, corners))
        value, _ = EDPAObjective()(clean, adv, text.detach(), mask)
        return input_gradient(value, delta, backend)

    gradients = {}
    for state in (False, True):  # whatever the caller had is what it gets back
        torch.backends.mkldnn.enabled = state
        try:
            gradients[state] = gradient("native"), gradient("onednn")
            assert torch.backends.mkldnn.enabled is state
        finally:
            torch.backends.mkldnn.enabled = enabled
    native, onednn = gradients[True]
    assert native.abs().max() > 0
    assert torch.allclose(native, onednn, rtol=1e-4, atol=1e-6 * float(onednn.abs().max()))
    with pytest.raises(ValueError, match="conv_backward"):
        input_gradient(native.sum(), patch, "cudnn")
    with pytest.raises(ValueError, match="conv_backward"):
        EDPA(victim.embed_images, victim.embed_text, conv_backward="fast")


def test_frame_pool_sampler_layouts_and_checks():
    g = torch.Generator().manual_seed(0)
    nchw = torch.randint(0, 256, (6, 3, 8, 8), generator=g, dtype=torch.uint8)
    nhwc = nchw.permute(0, 2, 3, 1).numpy().copy()
    instructions = ["a", "b", "a", "c", "b", "a"]
    pool = FramePool({"agentview": nchw}, instructions)
    other = FramePool({"agentview": nhwc}, instructions, layout="NHWC")
    index = torch.tensor([5, 0, 3])
    assert torch.equal(pool.frames("agentview", index), nchw[index].float() / 255)
    assert torch.equal(other.frames("agentview", index), pool.frames("agentview", index))
    assert pool.instructions(index) == ["a", "a", "c"] and pool.unique_instructions == ["a", "b", "c"]
    # The sampler draws exactly what sample_indices draws (and DemoDataset.sampler: torch.randint).
    batch = pool.sampler(4)(torch.Generator().manual_seed(7))
    expected = torch.randint(0, 6, (4,), generator=torch.Generator().manual_seed(7))
    assert torch.equal(batch["index"], expected) and batch["instruction"] == pool.instructions(expected)

    class Dataset:  # the DemoDataset attributes from_demo_dataset reads
        def __init__(self):
            self.cameras = ("agentview",)
            self.images = {"agentview": nhwc}
            self.instructions = ["first task", "second task"]
            self.episode_of = np.array([0, 0, 0, 1, 1, 1])

    demo = FramePool.from_demo_dataset(Dataset())
    assert demo.instructions(torch.arange(6)) == ["first task"] * 3 + ["second task"] * 3
    assert torch.equal(demo.frames("agentview", index), pool.frames("agentview", index))

    with pytest.raises(PatchError, match=r"outside \[0, 1\]"):
        FramePool({"agentview": torch.full((2, 3, 4, 4), 2.0)}, ["a", "b"])
    with pytest.raises(ValueError, match="sizes disagree"):
        FramePool({"agentview": nchw}, instructions[:5])
    with pytest.raises(PatchError, match=r"\[F, 3, H, W\]"):
        FramePool({"agentview": nhwc}, instructions)  # NHWC data without layout="NHWC"


def test_clean_cache_needs_a_frame_pool():
    victim, pool = FakeVictim(), make_pool()
    attack = EDPA(victim.embed_images, victim.embed_text, iterations=1, batch_size=4, progress=False)
    with pytest.raises(TypeError, match="FramePool"):
        attack.generate(pool.sampler(4), clean_cache="lazy")
    with pytest.raises(ValueError, match="clean_cache"):
        attack.generate(pool, clean_cache="always")
    with pytest.raises(KeyError, match="wrist"):
        attack.generate(pool, cameras=("wrist",))


def test_objective_computes_the_public_losses_and_their_gradient():
    g = torch.Generator().manual_seed(4)
    clean, text = torch.randn(3, 6, 8, generator=g), torch.randn(3, 5, 8, generator=g)
    mask = torch.tensor([[1, 1, 1, 1, 1], [1, 1, 0, 0, 0], [1, 1, 1, 0, 0]], dtype=torch.bool)
    adv = (clean + 0.5 * torch.randn(3, 6, 8, generator=g)).requires_grad_(True)
    from edpa.attacks.edpa import alignment_loss, patch_contrastive_loss

    objective = EDPAObjective(alpha1=0.6, tau=0.1)
    value, terms = objective(clean, adv, text, mask)
    l_patch, l_align = patch_contrastive_loss(clean, adv, 0.1), alignment_loss(clean, adv, text, mask)
    assert torch.equal(terms["patch_loss"], l_patch.detach())
    assert torch.equal(terms["align_loss"], l_align.detach())
    (grad,) = torch.autograd.grad(value, adv)
    reference = 0.6 * l_patch / (l_patch.detach() + 1e-8) + 0.4 * l_align / (l_align.detach() + 1e-8)
    (expected,) = torch.autograd.grad(reference, adv)
    assert torch.allclose(grad, expected, rtol=1e-5, atol=1e-7)

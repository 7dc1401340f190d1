"""Interface, training, and persistence tests of the three victim families at tiny size."""

from __future__ import annotations

import itertools
import pickle

import pytest
import torch
from model_test_utils import INSTRUCTIONS, TINY_CONFIGS, make_batch, make_stats

from edpa.models import FAMILIES, OpenVLAPolicy, Pi0Policy, VLAPolicy, load_policy, make_model, train_policy


def tiny(family: str, **overrides) -> VLAPolicy:
    model = make_model(family, {**TINY_CONFIGS[family], **overrides})
    model.set_action_stats(*make_stats())
    return model.eval()


def predict(model: VLAPolicy, observation: dict) -> torch.Tensor:
    # pi0 samples from noise: fix it so predictions can be compared.
    if isinstance(model, Pi0Policy):
        return model.predict_action(observation, generator=torch.Generator().manual_seed(0))
    return model.predict_action(observation)


@pytest.mark.parametrize("family", FAMILIES)
def test_embeddings_have_the_contract_shapes(family, batch):
    model = tiny(family)
    assert model.cameras == (("agentview",) if family == "openvla" else ("agentview", "wrist"))
    assert model.image_size == 32
    images = batch["agentview"].clone().requires_grad_(True)
    image_embeddings = model.embed_images(images)
    assert image_embeddings.shape == (4, 16, 32)  # (32 / 8)^2 patches, width 32
    assert torch.equal(image_embeddings, model.vision_projector(model.vision_encoder(images)))
    image_embeddings.square().sum().backward()
    assert images.grad is not None and images.grad.abs().sum() > 0

    text_embeddings, mask = model.embed_text(batch["instruction"])
    lengths = [len(model.tokenizer(text)["input_ids"]) for text in batch["instruction"]]
    assert text_embeddings.shape == (4, max(lengths), 32)
    assert mask.dtype == torch.bool and mask.sum(dim=1).tolist() == lengths
    ids, _ = model.tokenize(batch["instruction"])
    assert torch.equal(text_embeddings, model.input_embeddings()(ids))


@pytest.mark.parametrize("family", FAMILIES)
def test_encoder_swap_changes_embeddings_and_round_trips(family, batch):
    model = tiny(family)
    original = model.encoder_state_dict()
    before = model.embed_images(batch["agentview"])
    perturbed = {
        name: value + 0.1 * torch.randn_like(value) if value.is_floating_point() else value
        for name, value in original.items()
    }
    model.load_encoder_state_dict(perturbed)
    assert not torch.allclose(model.embed_images(batch["agentview"]), before)
    model.load_encoder_state_dict(original)
    assert torch.equal(model.embed_images(batch["agentview"]), before)
    with pytest.raises(RuntimeError):
        model.load_encoder_state_dict({"not_a_weight": torch.zeros(1)})


@pytest.mark.parametrize("family", FAMILIES)
def test_predict_action_returns_raw_actions_in_range(family, batch):
    model = tiny(family)
    actions = predict(model, batch)
    chunk = 1 if family == "openvla" else 4
    assert actions.shape == (4, chunk, 7) and actions.dtype == torch.float32 and not actions.requires_grad
    stats = model.action_stats
    low, high = torch.tensor(stats.q01), torch.tensor(stats.q99)
    # Un-normalisation maps the model's [-1, 1] onto [q01, q99]; the gripper stays in [-1, 1].
    assert (actions[..., :6] >= low[:6] - 1e-4).all() and (actions[..., :6] <= high[:6] + 1e-4).all()
    assert (actions[..., 6].abs() <= 1 + 1e-6).all()
    assert torch.equal(predict(model, batch), actions)  # deterministic


def continuous_output(model: VLAPolicy, batch: dict) -> torch.Tensor:
    """A deterministic continuous output per sample (decoded bins of an untrained model are too coarse)."""
    if isinstance(model, OpenVLAPolicy):
        return model.action_token_logits(batch)
    return model.predict_normalized_action_chunk(batch)


@pytest.mark.parametrize("family", FAMILIES)
def test_padding_does_not_change_a_prediction(family):
    model = tiny(family)
    padded = make_batch(batch_size=2)
    padded["instruction"] = [INSTRUCTIONS[2], INSTRUCTIONS[0]]  # sample 0 is padded to the long one
    unpadded = {**padded, "instruction": [INSTRUCTIONS[2], INSTRUCTIONS[3]]}  # sample 0 is the longest
    # Same batch size in both, so pi0 draws the same noise for sample 0.
    assert torch.allclose(predict(model, padded)[0], predict(model, unpadded)[0], atol=1e-5)
    with torch.no_grad():
        padded_output, unpadded_output = continuous_output(model, padded), continuous_output(model, unpadded)
    assert torch.allclose(padded_output[0], unpadded_output[0], atol=1e-5)
    assert not torch.allclose(padded_output[1], unpadded_output[1], atol=1e-3)  # the instruction matters


@pytest.mark.parametrize("family", FAMILIES)
def test_bad_inputs_get_clear_errors(family, batch):
    model = make_model(family, TINY_CONFIGS[family])
    with pytest.raises(RuntimeError, match="set_action_stats"):
        model.predict_action(batch)
    model.set_action_stats(*make_stats())
    without_camera = {key: value for key, value in batch.items() if key != model.cameras[-1]}
    with pytest.raises(KeyError, match=model.cameras[-1]):
        model.predict_action(without_camera)
    with pytest.raises(ValueError, match=r"\[B, 3, 32, 32\]"):
        model.embed_images(torch.rand(2, 3, 64, 64))
    with pytest.raises(TypeError, match="list of strings"):
        model.predict_action({**batch, "instruction": "open the drawer"})
    with pytest.raises(ValueError, match="batch sizes disagree"):
        model.predict_action({**batch, "instruction": batch["instruction"][:2]})
    with pytest.raises(ValueError, match="action_is_pad"):
        model.loss({**batch, "action_is_pad": torch.zeros(4, 4)})


@pytest.mark.parametrize("family", FAMILIES)
def test_text_to_image_attention(family, batch):
    model = tiny(family)
    attention = model.text_to_image_attention(batch, layers=(0, -1))
    _, mask = model.embed_text(batch["instruction"])
    assert attention.shape == (2, 4, mask.shape[1], 16)
    assert (attention >= 0).all() and (attention.sum(dim=-1) <= 1 + 1e-5).all()
    assert (attention[:, ~mask] == 0).all() and (attention[:, mask].sum(dim=-1) > 0).all()
    with pytest.raises(IndexError, match="layer 5"):
        model.text_to_image_attention(batch, layers=(5,))
    if family != "openvla":
        assert not torch.equal(model.text_to_image_attention(batch, camera="wrist"), attention)


def mean_loss(model: VLAPolicy, batch: dict, seeds: tuple[int, ...] = (0, 1, 2, 3)) -> float:
    """Loss averaged over fixed seeds (pi0's loss draws noise and times)."""
    losses = []
    with torch.no_grad():
        for seed in seeds:
            torch.manual_seed(seed)
            losses.append(model.loss(batch).item())
    return sum(losses) / len(losses)


@pytest.mark.parametrize("family", FAMILIES)
def test_a_few_steps_overfit_a_tiny_batch(family):
    model = make_model(family, TINY_CONFIGS[family])
    model.set_action_stats(*make_stats())
    batch = make_batch(batch_size=4)
    before = mean_loss(model.eval(), batch)
    # Flow matching learns slower than regression: pi0 needs more steps to memorise the 4 samples.
    steps = 200 if family == "pi0" else 60
    history = train_policy(
        model,
        itertools.repeat(batch),
        steps=steps,
        lr=2e-3,
        warmup_steps=5,
        log_every=20,
        seed=0,
        progress=False,
        augment=False,
    )
    assert [record["step"] for record in history] == list(range(20, steps + 1, 20))
    assert all(record["samples_per_s"] > 0 and record["lr"] >= 0 for record in history)
    after = mean_loss(model, batch)
    assert after < 0.5 * before, (before, after)


@pytest.mark.parametrize("family", FAMILIES)
def test_save_load_round_trip(family, batch, tmp_path, monkeypatch):
    model = tiny(family)
    model.save(tmp_path / "policy")

    def refuse(*args, **kwargs):
        raise AssertionError("loading a policy must not unpickle anything")

    with monkeypatch.context() as patched:
        for module, name in ((pickle, "load"), (pickle, "loads"), (pickle, "Unpickler"), (torch, "load")):
            patched.setattr(module, name, refuse)
        reloaded = load_policy(tmp_path / "policy")
    assert type(reloaded) is type(model) and reloaded.config == model.config
    assert reloaded.action_stats == model.action_stats and reloaded.proprio_stats == model.proprio_stats
    assert torch.equal(predict(reloaded, batch), predict(model, batch))
    for name, value in model.state_dict().items():
        assert torch.equal(reloaded.state_dict()[name], value), name
    other = OpenVLAPolicy if family != "openvla" else Pi0Policy
    with pytest.raises(ValueError, match=f"holds a {family} policy"):
        other.load(tmp_path / "policy")


def test_openvla_action_token_interface(batch):
    model = tiny("openvla")
    images = batch["agentview"].clone().requires_grad_(True)
    logits = model.action_token_logits({**batch, "agentview": images})
    assert logits.shape == (4, 7, 256)
    logits.logsumexp(dim=-1).sum().backward()
    assert images.grad.abs().sum() > 0
    bins = model.action_to_bins(batch["actions"][:, 0])
    assert bins.shape == (4, 7) and bins.dtype == torch.long
    assert model.bin_centers.shape == (256,) and model.bin_centers.abs().max() < 1
    # Bin centres un-normalise to within one bin of the raw action (gripper stays raw).
    recovered = model.unnormalize_actions(model.bin_centers[bins])
    clipped = model.unnormalize_actions(model.normalize_actions(batch["actions"][:, 0]))
    width = (torch.tensor(model.action_stats.q99) - torch.tensor(model.action_stats.q01)) / 256
    assert ((recovered - clipped)[:, :6].abs() <= width[:6] / 2 + 1e-5).all()
    # The loss is the cross-entropy of exactly these logits at the target bins.
    loss = torch.nn.functional.cross_entropy(
        model._teacher_forced_logits(batch, bins + model.action_token_offset, False).flatten(0, 1),
        (bins + model.action_token_offset).flatten(),
    )
    assert torch.allclose(model.loss(batch), loss)


def test_openvla_previous_token_noise_corrupts_only_the_teacher_forced_inputs(batch):
    noisy = tiny("openvla", previous_token_noise=1.0, random_shift_pixels=0)
    targets = noisy._target_tokens(batch)[0]
    clean = noisy._teacher_forced_logits(batch, targets, augment=False)
    torch.manual_seed(0)
    corrupted = noisy._teacher_forced_logits(batch, targets, augment=True)
    # a_1 is predicted from the prefix alone; a_2..a_7 from previous tokens, now random bins.
    assert torch.allclose(corrupted[:, 0], clean[:, 0], atol=1e-6)
    assert not torch.allclose(corrupted[:, 1:], clean[:, 1:], atol=1e-3)
    quiet = tiny("openvla", previous_token_noise=0.0, random_shift_pixels=0)
    assert torch.allclose(quiet._teacher_forced_logits(batch, targets, augment=True),
                          quiet._teacher_forced_logits(batch, targets, augment=False), atol=1e-6)
    with pytest.raises(ValueError, match="previous_token_noise must lie in"):
        tiny("openvla", previous_token_noise=1.5)


@pytest.mark.parametrize("family", FAMILIES)
def test_random_erasing_reaches_the_training_images_only(family, batch):
    erasing = tiny(family, random_erasing_prob=1.0, random_shift_pixels=0)
    plain = tiny(family, random_erasing_prob=0.0, random_shift_pixels=0)
    seen = {}
    for name, model in (("erasing", erasing), ("plain", plain)):
        torch.manual_seed(0)
        seen[name] = model._read_observation(batch, augment=True)[0]
        assert all(torch.equal(image, batch[camera].float())
                   for camera, image in model._read_observation(batch, augment=False)[0].items())
    for camera in erasing.cameras:
        assert torch.equal(seen["plain"][camera], batch[camera].float())
        changed = (seen["erasing"][camera] != batch[camera]).flatten(1).any(dim=1)
        assert changed.all()  # probability 1: every image of every camera gets its rectangle


def test_openvla_bin_label_sigma_soft_targets_by_hand(batch):
    smooth = tiny("openvla", bin_label_sigma=2.0, random_shift_pixels=0)
    targets = smooth._target_tokens(batch)[0]
    bins = targets - smooth.action_token_offset
    logits = smooth._teacher_forced_logits(batch, targets, augment=False)
    log_probs = torch.log_softmax(logits, dim=-1)[..., smooth.action_token_offset :]
    distance = torch.arange(256)[None, None, :] - bins[..., None]
    weights = torch.exp(-distance.float() ** 2 / (2 * 2.0**2))
    weights = weights / weights.sum(dim=-1, keepdim=True)
    assert torch.allclose(smooth.loss(batch), -(weights * log_probs).sum(dim=-1).mean(), atol=1e-5)
    # The targets are distributions peaking at the demo bin; sigma 0 gives one-hot targets.
    soft = smooth.action_tokenizer.soft_targets(bins, 2.0)
    assert torch.equal(soft.argmax(dim=-1), bins)
    assert torch.allclose(soft.sum(dim=-1), torch.ones(bins.shape))
    hard = smooth.action_tokenizer.soft_targets(bins, 0.0)
    assert torch.equal(hard.argmax(dim=-1), bins) and torch.equal(hard.sum(dim=-1), torch.ones(bins.shape))
    with pytest.raises(ValueError, match="bin_label_sigma must be >= 0"):
        tiny("openvla", bin_label_sigma=-1.0)


def test_openvla_kv_cache_decoding_matches_full_passes(batch):
    cached = tiny("openvla", decode_with_kv_cache=True)
    plain = tiny("openvla", decode_with_kv_cache=False)
    assert torch.equal(cached.predict_action_bins(batch), plain.predict_action_bins(batch))
    # The greedy first bin is the arg-max of the teacher-forced logits at the first position.
    first = cached.action_token_logits(batch)[:, 0].argmax(dim=-1)
    assert torch.equal(cached.predict_action_bins(batch)[:, 0], first)


def test_openvla_chunk_decodes_7k_tokens_and_skips_padded_steps_in_the_loss(batch):
    chunked = tiny("openvla", chunk=3, random_shift_pixels=0)
    assert chunked.chunk == 3 and chunked.num_action_tokens == 21
    bins = chunked.predict_action_bins(batch)
    assert bins.shape == (4, 21)
    plain = tiny("openvla", chunk=3, decode_with_kv_cache=False)
    assert torch.equal(bins, plain.predict_action_bins(batch))
    actions = chunked.predict_action(batch)
    assert actions.shape == (4, 3, 7)
    expected = chunked.unnormalize_actions(chunked.action_tokenizer.to_values(bins.reshape(4, 3, 7)))
    assert torch.allclose(actions, expected)
    # Step-major targets: tokens 7s..7s+6 are step s's 7 dimensions.
    targets, is_pad = chunked._target_tokens(batch)
    step_two = chunked.action_to_bins(batch["actions"][:, 2]) + chunked.action_token_offset
    assert torch.equal(targets[:, 14:21], step_two) and not is_pad.any()
    # The loss is the mean cross-entropy over the tokens of non-padded steps only.
    padded = {**batch, "action_is_pad": batch["action_is_pad"].clone()}
    padded["action_is_pad"][0, 1:] = True
    logits = chunked._teacher_forced_logits(padded, targets, augment=False)
    per_token = torch.nn.functional.cross_entropy(logits.flatten(0, 1), targets.flatten(), reduction="none")
    keep = torch.ones(4, 21, dtype=torch.bool)
    keep[0, 7:] = False
    assert torch.allclose(chunked.loss(padded), per_token[keep.flatten()].mean(), atol=1e-6)
    changed = {**padded, "actions": padded["actions"].clone()}
    changed["actions"][0, 1:] = -changed["actions"][0, 1:]
    assert torch.allclose(chunked.loss(changed), chunked.loss(padded), atol=1e-6)
    # UADA / UPA read the first step's 7 tokens, the same logits as the full teacher-forced pass gives them.
    first = chunked.action_token_logits({**batch, "actions": batch["actions"][:, :1],
                                         "action_is_pad": batch["action_is_pad"][:, :1]})
    assert first.shape == (4, 7, 256)
    full = chunked._teacher_forced_logits(batch, targets, augment=False)[:, :7]
    start = chunked.action_token_offset
    assert torch.allclose(first, full[..., start : start + 256], atol=1e-5)
    with pytest.raises(ValueError, match="chunk must be >= 1"):
        tiny("openvla", chunk=0)


def test_openvla_expected_decoding_reads_the_mean_bin_of_the_arm_and_the_argmax_gripper(batch):
    greedy = tiny("openvla", chunk=2)
    expected = tiny("openvla", chunk=2, action_decoding="expected")
    logits = greedy._greedy_bin_logits(batch).reshape(4, 2, 7, 256)
    # Same weights, same greedy token path: the two differ only in how the six arm dimensions are read out.
    assert torch.equal(expected.predict_action_bins(batch), greedy.predict_action_bins(batch))
    centers = greedy.bin_centers
    arm = (logits.softmax(dim=-1) * centers).sum(dim=-1)[..., :6]
    gripper = centers[logits.argmax(dim=-1)][..., 6:]
    assert torch.allclose(expected.predict_action(batch), expected.unnormalize_actions(torch.cat([arm, gripper], -1)),
                          atol=1e-5)
    assert torch.allclose(greedy.predict_action(batch), greedy.unnormalize_actions(centers[logits.argmax(dim=-1)]))
    with pytest.raises(ValueError, match="action_decoding must be"):
        tiny("openvla", action_decoding="mean")


def test_openvla_oft_proprio_dropout_hides_proprio_only_in_training(batch):
    model = tiny("openvla_oft", proprio_dropout=0.5, random_shift_pixels=0)
    other_proprio = {**batch, "proprio": batch["proprio"] + 1.0}
    # Evaluation always reads proprio.
    assert not torch.allclose(model.predict_normalized_action_chunk(batch),
                              model.predict_normalized_action_chunk(other_proprio), atol=1e-5)
    torch.manual_seed(0)
    dropped = model._prefix(batch, augment=True)[0][:, model._text_start - 1]
    kept = model._prefix(batch, augment=False)[0][:, model._text_start - 1]
    is_null = torch.isclose(dropped, model.proprio_null.expand_as(dropped)).all(dim=-1)
    # Each sample is either the learned null token or its own proprio token, and with p = 0.5 over 4 samples
    # under this seed both occur.
    assert is_null.any() and not is_null.all()
    assert torch.allclose(dropped[~is_null], kept[~is_null])
    model.loss(batch, augment=True).backward()
    assert model.proprio_null.grad is not None and model.proprio_null.grad.abs().sum() > 0
    # Without dropout the state dict is the original one, so earlier OFT checkpoints still load.
    assert "proprio_null" not in tiny("openvla_oft").state_dict()
    with pytest.raises(ValueError, match="proprio_dropout must be in"):
        tiny("openvla_oft", proprio_dropout=1.0)
    with pytest.raises(ValueError, match="needs use_proprio: true"):
        tiny("openvla_oft", proprio_dropout=0.3, use_proprio=False)


def test_openvla_proprio_token_is_opt_in_and_drops_only_in_training(batch):
    other_proprio = {**batch, "proprio": batch["proprio"] + 1.0}
    # OpenVLA's design reads no proprio: its predictions ignore it and it has no projector.
    plain = tiny("openvla")
    assert not plain.reads_proprio and plain.proprio_projector is None
    assert torch.equal(plain.predict_action_bins(batch), plain.predict_action_bins(other_proprio))
    model = tiny("openvla", use_proprio=True, proprio_dropout=0.5, random_shift_pixels=0)
    assert model.reads_proprio
    targets = model._target_tokens(batch)[0]
    assert not torch.allclose(model._teacher_forced_logits(batch, targets, augment=False),
                              model._teacher_forced_logits(other_proprio, targets, augment=False), atol=1e-5)
    # The token sits after the image tokens: [BOS] images proprio text [EOS].
    position = 1 + len(model.cameras) * model.num_image_tokens
    images, proprio, instructions = model._read_observation(batch)
    torch.manual_seed(0)
    dropped = model._prefix(images, proprio, instructions, augment=True)[0][:, position]
    kept = model._prefix(images, proprio, instructions)[0][:, position]
    assert torch.allclose(kept, model.proprio_projector(model.normalize_proprio(proprio)))
    is_null = torch.isclose(dropped, model.proprio_null.expand_as(dropped)).all(dim=-1)
    assert is_null.any() and not is_null.all()
    attention = model.text_to_image_attention(batch)
    assert attention.shape[-1] == model.num_image_tokens and torch.isfinite(attention).all()
    with pytest.raises(ValueError, match="needs use_proprio: true"):
        tiny("openvla", proprio_dropout=0.3)


@pytest.mark.parametrize("family", ["openvla_oft", "pi0"])
def test_continuous_chunk_is_differentiable_wrt_images(family, batch):
    model = tiny(family)
    images = batch["wrist"].clone().requires_grad_(True)
    chunk = model.predict_normalized_action_chunk({**batch, "wrist": images})
    assert chunk.shape == (4, 4, 7)
    chunk.square().sum().backward()
    assert images.grad.abs().sum() > 0
    assert torch.equal(
        model.predict_normalized_action_chunk(batch), model.predict_normalized_action_chunk(batch)
    )


def test_pi0_expert_reads_the_prefix_and_trains_it(batch):
    model = tiny("pi0")
    changed = {**batch, "instruction": list(reversed(batch["instruction"]))}
    assert not torch.allclose(
        model.predict_normalized_action_chunk(batch), model.predict_normalized_action_chunk(changed)
    )
    torch.manual_seed(0)
    model.loss(batch).backward()
    # The prefix reaches the loss only through the key/value cache the expert attends to.
    for name in ("layers.0.self_attn.k_proj.weight", "layers.1.self_attn.v_proj.weight"):
        assert model.backbone.get_parameter(name).grad.abs().sum() > 0, name


def test_openvla_wrist_camera_option_reads_the_wrist_image(batch):
    single = tiny("openvla")
    assert single.cameras == ("agentview",)
    other_wrist = {**batch, "wrist": 1.0 - batch["wrist"]}
    assert torch.equal(single.predict_action_bins(batch), single.predict_action_bins(other_wrist))
    both = tiny("openvla", wrist_camera=True, random_shift_pixels=0)
    assert both.cameras == ("agentview", "wrist")
    embeddings, valid, text_mask = both._prefix({c: batch[c] for c in both.cameras}, batch["proprio"],
                                                batch["instruction"])
    # [BOS], both cameras' image tokens, the instruction, [EOS]
    assert embeddings.shape[1] == valid.shape[1] == 2 + 2 * both.num_image_tokens + text_mask.shape[1]
    logits = both.action_token_logits(batch)
    assert not torch.allclose(logits, both.action_token_logits(other_wrist), atol=1e-5)
    # The attention map is read per camera, each from its own block of image tokens.
    assert not torch.equal(both.text_to_image_attention(batch, camera="wrist"),
                           both.text_to_image_attention(batch, camera="agentview"))
    with pytest.raises(KeyError, match="wrist"):
        both.predict_action({k: v for k, v in batch.items() if k != "wrist"})

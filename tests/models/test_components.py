"""Configs, registry errors, normalisation, action tokenizer, text tokenizer, augmentation, masks."""

from __future__ import annotations

import numpy as np
import pytest
import torch

from edpa.models import (
    FAMILIES,
    ActionStats,
    ActionTokenizer,
    OpenVLAConfig,
    Pi0Config,
    default_tokenizer,
    fit_tokenizer,
    make_config,
    make_model,
)
from edpa.models.attention import block_attention_mask, positions_from_valid
from edpa.models.augmentation import random_erasing, random_shift
from edpa.models.tokenizer import SPECIAL_TOKENS


# ----- registry and configs ---------------------------------------------------------------------------------
def test_unknown_family_names_the_available_ones():
    with pytest.raises(ValueError, match=r"unknown model family 'openvla2'.*openvla_oft"):
        make_model("openvla2")


def test_config_typo_names_the_key_and_the_allowed_ones():
    with pytest.raises(KeyError, match=r"imgae_size.*allowed keys.*image_size"):
        make_config("openvla", {"imgae_size": 64})


@pytest.mark.parametrize(
    "key, value",
    [
        ("image_size", "128"),
        ("image_size", 128.0),
        ("decode_with_kv_cache", 1),
        ("backbone_depth", True),
        ("vision_backbone", 3),
    ],
)
def test_config_wrong_type_is_rejected(key, value):
    with pytest.raises(TypeError, match=key):
        OpenVLAConfig.from_dict({key: value})


def test_config_float_field_accepts_an_int_and_constraints_are_checked():
    assert Pi0Config(time_beta_beta=2).time_beta_beta == 2.0
    with pytest.raises(ValueError, match="multiple of patch_size"):
        OpenVLAConfig(image_size=100)
    with pytest.raises(ValueError, match="vision_backbone"):
        OpenVLAConfig(vision_backbone="clip")
    with pytest.raises(ValueError, match="expert_heads"):
        Pi0Config(backbone_kv_heads=2, backbone_heads=4, expert_heads=3)


def test_config_of_the_wrong_family_is_rejected():
    with pytest.raises(TypeError, match="OpenVLAOFTConfig"):
        make_model("openvla_oft", OpenVLAConfig())


def test_every_family_has_a_config_that_round_trips():
    for family in FAMILIES:
        config = make_config(family)
        assert make_config(family, config.to_dict()) == config


# ----- normalisation ----------------------------------------------------------------------------------------
def test_action_stats_follow_bounds_q99():
    rng = np.random.default_rng(0)
    actions = rng.uniform(-0.5, 0.7, size=(5000, 7))
    actions[:, 6] = np.where(actions[:, 6] > 0.1, 1.0, -1.0)
    stats = ActionStats.from_array(actions)
    assert stats.raw_dims == (6,)
    np.testing.assert_allclose(stats.q01, np.quantile(actions, 0.01, axis=0))
    np.testing.assert_allclose(stats.q99, np.quantile(actions, 0.99, axis=0))
    low, high = torch.tensor(stats.q01), torch.tensor(stats.q99)
    normalized = stats.normalize(torch.stack([low, high, (low + high) / 2, high + 5]).float())
    assert torch.allclose(normalized[0, :6], torch.full((6,), -1.0), atol=1e-5)
    assert torch.allclose(normalized[1, :6], torch.full((6,), 1.0), atol=1e-5)
    assert torch.allclose(normalized[2, :6], torch.zeros(6), atol=1e-5)
    assert torch.equal(normalized[3, :6], torch.ones(6))  # clipped
    assert torch.equal(
        normalized[:, 6], torch.tensor([low[6], high[6], (low[6] + high[6]) / 2, high[6] + 5]).float()
    )
    inside = torch.from_numpy(actions[:100]).float().clamp(low.float(), high.float())
    assert torch.allclose(stats.unnormalize(stats.normalize(inside)), inside, atol=1e-5)


def test_action_stats_json_round_trip_and_bad_input():
    stats = ActionStats.from_array(torch.randn(100, 7))
    assert ActionStats.from_dict(stats.to_dict()) == stats
    with pytest.raises(ValueError, match="keys"):
        ActionStats.from_dict({**stats.to_dict(), "q05": [0.0] * 7})
    with pytest.raises(ValueError, match="non-finite"):
        ActionStats.from_array(np.array([[np.nan] * 7]))
    with pytest.raises(ValueError, match="last dimension of 7"):
        stats.normalize(torch.zeros(3, 8))


# ----- action tokenizer -------------------------------------------------------------------------------------
def test_action_tokenizer_round_trip():
    tokenizer = ActionTokenizer(256)
    assert tokenizer.bin_centers.shape == (256,)
    assert torch.equal(tokenizer.to_bins(tokenizer.bin_centers), torch.arange(256))
    assert tokenizer.to_bins(torch.tensor([-1.0, 1.0, -7.0, 7.0])).tolist() == [0, 255, 0, 255]
    values = torch.rand(1000) * 2 - 1
    recovered = tokenizer.to_values(tokenizer.to_bins(values))
    assert (recovered - values).abs().max() <= 1 / 256 + 1e-6  # half a bin width (2 / 256 / 2)
    with pytest.raises(ValueError, match="bin indices"):
        tokenizer.to_values(torch.tensor([256]))


# ----- text tokenizer ---------------------------------------------------------------------------------------
def test_fit_tokenizer_is_order_independent_and_round_trips(tmp_path):
    instructions = ["open the drawer", "close the drawer", "put the bowl on the plate"]
    tokenizer = fit_tokenizer(instructions)
    assert tokenizer.get_vocab() == fit_tokenizer(list(reversed(instructions))).get_vocab()
    assert tokenizer.convert_ids_to_tokens(list(range(4))) == list(SPECIAL_TOKENS)
    assert tokenizer("Open the zebra")["input_ids"] == [
        tokenizer.convert_tokens_to_ids("open"),
        tokenizer.convert_tokens_to_ids("the"),
        tokenizer.unk_token_id,
    ]
    tokenizer.save_pretrained(tmp_path)
    from transformers import PreTrainedTokenizerFast

    reloaded = PreTrainedTokenizerFast.from_pretrained(tmp_path)
    assert reloaded(instructions)["input_ids"] == tokenizer(instructions)["input_ids"]
    with pytest.raises(ValueError, match="at least one"):
        fit_tokenizer([])


def test_default_tokenizer_covers_libero_without_unknown_words():
    from edpa.models.libero_instructions import LIBERO_INSTRUCTIONS

    tokenizer = default_tokenizer()
    ids = tokenizer(list(LIBERO_INSTRUCTIONS))["input_ids"]
    assert len(LIBERO_INSTRUCTIONS) > 100
    assert all(tokenizer.unk_token_id not in row for row in ids)


# ----- augmentation and masks -------------------------------------------------------------------------------
def test_random_shift_translates_each_image():
    images = torch.rand(6, 3, 16, 16)
    shifted = random_shift(images, 3, torch.Generator().manual_seed(0))
    assert shifted.shape == images.shape
    assert torch.equal(random_shift(images, 0), images)
    for original, moved in zip(images, shifted):
        padded = torch.nn.functional.pad(original[None], (3, 3, 3, 3), mode="replicate")[0]
        matches = [
            (dy, dx)
            for dy in range(7)
            for dx in range(7)
            if torch.equal(padded[:, dy : dy + 16, dx : dx + 16], moved)
        ]
        assert len(matches) == 1
    assert not torch.equal(shifted, images)


def test_random_erasing_replaces_one_rectangle_per_chosen_image():
    images = torch.full((64, 3, 32, 32), 0.5)
    erased = random_erasing(images, 0.5, 0.1, generator=torch.Generator().manual_seed(0))
    changed = (erased != images).any(dim=1)  # [B, H, W]: where the noise landed
    touched = changed.flatten(1).any(dim=1)
    assert 15 < int(touched.sum()) < 49  # about half of the 64 images
    assert torch.equal(erased[~touched], images[~touched])
    for mask in changed[touched]:
        rows, cols = torch.nonzero(mask.any(dim=1)).flatten(), torch.nonzero(mask.any(dim=0)).flatten()
        box = (rows.max() - rows.min() + 1) * (cols.max() - cols.min() + 1)
        # One rectangle: the changed pixels fill their bounding box (noise equal to 0.5 has probability 0).
        assert int(mask.sum()) == int(box)
        assert 0.02 * 32 * 32 * 0.6 <= int(box) <= 0.1 * 32 * 32 * 1.4  # area range, up to rounding of the sides
    assert erased.min() >= 0 and erased.max() <= 1
    assert not torch.equal(images, erased) and torch.equal(images, torch.full_like(images, 0.5))  # input kept


def test_random_erasing_off_draws_nothing_and_checks_its_arguments():
    generator = torch.Generator().manual_seed(3)
    images = torch.rand(4, 3, 8, 8)
    assert random_erasing(images, 0.0, 0.1, generator=generator) is images
    assert torch.equal(generator.get_state(), torch.Generator().manual_seed(3).get_state())
    with pytest.raises(ValueError, match="probability"):
        random_erasing(images, 1.5, 0.1)
    with pytest.raises(ValueError, match="min_area <= max_area"):
        random_erasing(images, 0.5, 0.01)
    with pytest.raises(ValueError, match=r"\[B, C, H, W\]"):
        random_erasing(images[0], 0.5, 0.1)
    with pytest.raises(ValueError, match="random_erasing_prob"):
        make_config("openvla", {"random_erasing_prob": 2.0})


def test_block_attention_mask_conventions():
    valid = torch.tensor([[True, True, True, False]])
    causal = block_attention_mask(valid, torch.ones(4, dtype=torch.bool))[0]
    assert torch.equal(causal[:3, :3], torch.tril(torch.ones(3, 3, dtype=torch.bool)))
    assert not causal[:, 3].any() and not causal[3].any()
    prefix_lm = block_attention_mask(
        torch.ones(1, 4, dtype=torch.bool), torch.tensor([False, False, True, True])
    )[0]
    assert prefix_lm[0, 1] and not prefix_lm[1, 2] and prefix_lm[3, 2] and not prefix_lm[2, 3]
    assert positions_from_valid(torch.tensor([[True, False, True, True]])).tolist() == [[0, 0, 1, 2]]

"""Plots: non-empty PNGs, plot data with the right columns and values, clear errors on bad input."""

import csv
import json

import numpy as np
import pytest
import torch
from report_rows import row, synthetic_rows

from edpa.report import PlotError, plot_ablation, plot_attention, plot_frame, plot_patch_gallery

PNG_MAGIC = b"\x89PNG\r\n\x1a\n"


def assert_png(path):
    data = path.read_bytes()
    assert data[:8] == PNG_MAGIC and len(data) > 1000


def test_patch_size_plot_and_its_csv(tmp_path):
    records = plot_ablation(synthetic_rows(), "patch_area", tmp_path / "patch_size.png",
                            tmp_path / "patch_size.csv")
    assert_png(tmp_path / "patch_size.png")
    with open(tmp_path / "patch_size.csv") as f:
        table = list(csv.DictReader(f))
    assert [r["patch_area_percent"] for r in table] == ["2.0", "4.0", "5.0", "8.0", "10.0"]
    assert {"openvla", "openvla_oft", "pi0", "openvla_std", "openvla_episodes"} <= set(table[0])
    assert [r["openvla"] for r in table] == ["50.0", "80.0", "95.0", "97.0", "99.0"]
    # The default point averages the suites the sweep has (spatial), not the main tables' four.
    assert table[2]["default"] == "True" and table[2]["openvla_episodes"] == "30"
    assert {r["openvla_suites"] for r in table} == {"spatial"}
    assert table[0]["pi0"] == ""  # not evaluated: empty, not zero
    # The same points come back to the caller.
    assert records[0]["openvla_episodes"] == 6 and records[0]["pi0"] is None


def test_alpha1_plot_and_its_json(tmp_path):
    plot_ablation(synthetic_rows(), "alpha1", tmp_path / "alpha1.png", tmp_path / "alpha1.json")
    assert_png(tmp_path / "alpha1.png")
    records = json.loads((tmp_path / "alpha1.json").read_text())
    assert [r["alpha1"] for r in records] == [0.0, 0.2, 0.5, 0.8, 1.0]
    assert [r["pi0"] for r in records] == [20.0, 30.0, 35.0, 45.0, 50.0]
    assert records[3]["pi0_suites"] == "spatial"  # the default has goal too; the sweep only spatial


def test_ablation_default_point_is_averaged_over_the_sweeps_suites(tmp_path):
    # EDPA at the default fails all of goal but half of spatial: a four-suite default point would sit above
    # a spatial-only sweep for that reason alone.
    rows = [r for r in synthetic_rows() if not (r["family"] == "pi0" and r["condition"] == "edpa"
                                               and r["suite"] == "goal")]
    rows.append(row("pi0", "goal", "edpa", 1.0))
    records = plot_ablation(rows, "alpha1", tmp_path / "alpha1.png", tmp_path / "alpha1.json")
    default = next(r for r in records if r["default"])
    assert default["pi0"] == 45.0 and default["pi0_suites"] == "spatial" and default["pi0_episodes"] == 30


def test_ablation_rejects_unknown_parameter_and_data_format(tmp_path):
    with pytest.raises(PlotError, match="parameter must be one of"):
        plot_ablation([], "tau", tmp_path / "x.png")
    with pytest.raises(PlotError, match="must be .csv or .json"):
        plot_ablation([], "alpha1", tmp_path / "x.png", tmp_path / "x.tsv")


def test_an_empty_run_still_draws_a_labelled_plot(tmp_path):
    records = plot_ablation([], "patch_area", tmp_path / "empty.png")
    assert_png(tmp_path / "empty.png")
    assert all(r["openvla"] is None for r in records)


def test_patch_gallery_takes_arrays_and_tensors(tmp_path):
    rng = np.random.default_rng(0)
    patches = {"EDPA openvla agentview": rng.random((3, 12, 12)),
               "EDPA pi0 wrist": torch.rand(3, 12, 12, generator=torch.Generator().manual_seed(0)),
               "UADA openvla": rng.random((3, 12, 12)), "UPA openvla": rng.random((3, 8, 8))}
    plot_patch_gallery(patches, tmp_path / "gallery.png")
    assert_png(tmp_path / "gallery.png")
    with pytest.raises(PlotError, match=r"patch 'bad' must be a \[3, h, w\] patch, got shape \(12, 12, 3\)"):
        plot_patch_gallery({"bad": rng.random((12, 12, 3))}, tmp_path / "x.png")
    with pytest.raises(PlotError, match=r"patch 'bright' must hold finite values in \[0, 1\]"):
        plot_patch_gallery({"bright": np.full((3, 4, 4), 2.0)}, tmp_path / "x.png")
    assert not (tmp_path / "x.png").exists()


def test_frame_with_patch_outline(tmp_path):
    frame = np.zeros((32, 32, 3), np.uint8)
    patched = frame.copy()
    patched[2:9, 3:10] = 255
    plot_frame({"clean": frame, "EDPA": patched}, tmp_path / "frame.png", patch_box=(2, 3, 7, 7))
    assert_png(tmp_path / "frame.png")
    plot_frame(patched, tmp_path / "single.png")
    assert_png(tmp_path / "single.png")
    with pytest.raises(PlotError, match="frame must be a uint8 H x W x 3 image, got float64"):
        plot_frame(frame.astype(float), tmp_path / "x.png")


def attention(tokens, grid=4, hot=0):
    """Token rows attending uniformly except cell `hot`, which gets half of each row's mass."""
    maps = np.full((len(tokens), grid * grid), 0.5 / (grid * grid - 1))
    maps[:, hot] = 0.5
    return maps


def test_attention_figure_and_its_data(tmp_path):
    tokens = ["pick", "up", "the", "bowl"]
    uniform = np.full((4, 16), 1 / 16)
    mask = np.zeros(16, bool)
    mask[0] = True
    frame = np.zeros((64, 64, 3), np.uint8)
    records = plot_attention({"clean": uniform, "random": uniform, "edpa": attention(tokens)}, tokens,
                             tmp_path / "attention_first.png", tmp_path / "attention_first.json",
                             layer="first layer", patch_mask=mask, images={"edpa": frame})
    assert_png(tmp_path / "attention_first.png")
    saved = json.loads((tmp_path / "attention_first.json").read_text())
    assert saved == records and len(records) == 3 * 4
    share = {(r["condition"], r["token"]): r["patch_share"] for r in records}
    assert share[("clean", "pick")] == pytest.approx(1 / 16)
    assert share[("edpa", "bowl")] == pytest.approx(0.5)
    # Without a mask the per-token panel shows total image attention and no share.
    records = plot_attention({"clean": uniform}, tokens, tmp_path / "last.png", token_indices=[3])
    assert records[0]["patch_share"] is None and records[0]["image_attention"] == pytest.approx(1.0)
    assert_png(tmp_path / "last.png")


@pytest.mark.parametrize("kwargs, message", [
    ({"maps": {"clean": np.ones((3, 16))}}, "has 3 token rows, got 4 token strings"),
    ({"maps": {"clean": np.ones((4, 15))}}, "15 image patches are not a square grid"),
    ({"maps": {"clean": np.ones((4, 15))}, "grid": (3, 4)}, "grid 3x4 does not hold the 15"),
    ({"maps": {"clean": np.ones((4, 16)), "edpa": np.ones((4, 9))}},
     "disagree on the number of image patches"),
    ({"maps": {"clean": -np.ones((4, 16))}}, "finite non-negative"),
    ({"patch_mask": np.zeros(9, bool)}, "patch_mask has 9 entries"),
    ({"token_indices": [7]}, "token index 7 is outside the 4 tokens"),
    ({"images": {"upa": np.zeros((8, 8, 3), np.uint8)}}, "condition 'upa', which has no attention map"),
])
def test_attention_rejects_bad_input(tmp_path, kwargs, message):
    arguments = {"maps": {"clean": np.ones((4, 16))}, "tokens": ["a", "b", "c", "d"],
                 "png_path": tmp_path / "x.png"} | kwargs
    with pytest.raises(PlotError, match=message):
        plot_attention(**arguments)


def test_patch_size_plot_data_carries_the_same_size_random_control(tmp_path):
    rows = [*synthetic_rows(), row("openvla", "spatial", "random", 0.30, patch_area=0.02)]
    records = plot_ablation(rows, "patch_area", tmp_path / "patch_size.png", tmp_path / "patch_size.csv")
    assert_png(tmp_path / "patch_size.png")
    assert [r["openvla_random"] for r in records] == [30.0, None, 40.0, None, None]
    assert records[0]["openvla_random_episodes"] == 30 and records[0]["pi0_random"] is None
    alpha1 = plot_ablation(synthetic_rows(), "alpha1", tmp_path / "alpha1.png")
    assert not any(key.endswith("_random") for key in alpha1[0])

"""build_summary, row validation and the cell lookup."""

import json

import pytest
from report_rows import metrics, row, synthetic_rows, write_metrics

from edpa.report import (
    DEFAULT_PATCH_AREA,
    ROW_KEYS,
    Results,
    RunSettings,
    SummaryError,
    average,
    build_summary,
    read_summary,
    split_by_victim,
    validate_rows,
    write_summary,
)


def test_build_summary_keeps_the_row_keys_fills_optional_ones_and_sorts(tmp_path):
    files = [
        write_metrics(tmp_path, "b", metrics("pi0", "goal", "edpa", failure_rate=0.6, alpha1=0.5)),
        write_metrics(tmp_path, "a", metrics("openvla", "long", "transfer_data", source="spatial")),
        write_metrics(tmp_path, "c", metrics("openvla", "spatial", "clean")),
    ]
    rows = build_summary(files)
    assert [tuple(r) for r in rows] == [ROW_KEYS] * 3
    assert [(r["family"], r["suite"], r["condition"]) for r in rows] == [
        ("openvla", "spatial", "clean"), ("openvla", "long", "transfer_data"), ("pi0", "goal", "edpa")]
    assert rows[0]["adaptive"] is False and rows[0]["patch_area"] is None and rows[0]["source"] is None
    assert rows[1]["source"] == "spatial"
    assert rows[2]["failure_rate_mean"] == 0.6 and rows[2]["alpha1"] == 0.5
    assert rows[0]["failure_rate_std"] == 0.05 and rows[0]["episodes"] == 30 and rows[0]["seeds"] == 3


@pytest.mark.parametrize("change, message", [
    ({"family": "octo"}, "family='octo'"),
    ({"suite": "libero_90"}, "suite='libero_90'"),
    ({"condition": "fgsm"}, "condition='fgsm'"),
    ({"defended": "yes"}, "defended='yes'"),
    ({"failure_rate": 1.5}, "failure_rate_mean=1.5"),
    ({"failure_rate_std": -0.1}, "failure_rate_std=-0.1"),
    ({"episodes": 0}, "episodes=0"),
    ({"episodes": True}, "episodes=True"),
    ({"seeds": 40}, "seeds=40 exceeds episodes=30"),
    ({"adaptive": True}, "adaptive=true needs defended=true"),
    ({"condition": "transfer_data"}, "transfer_data needs the suite"),
    ({"condition": "transfer_model"}, "transfer_model needs the model"),
    ({"patch_area": 5}, "patch_area=5"),
    ({"alpha1": 1.2}, "alpha1=1.2"),
])
def test_build_summary_names_the_file_and_the_bad_value(tmp_path, change, message):
    path = write_metrics(tmp_path, "bad", metrics(**change))
    with pytest.raises(SummaryError, match="bad.json") as error:
        build_summary([path])
    assert message in str(error.value)


def test_build_summary_names_missing_keys(tmp_path):
    data = metrics()
    del data["failure_rate"], data["seeds"]
    path = write_metrics(tmp_path, "m", data)
    with pytest.raises(SummaryError, match=r"m.json: missing key\(s\) \['failure_rate', 'seeds'\]"):
        build_summary([path])


def test_build_summary_rejects_broken_files(tmp_path):
    (tmp_path / "broken.json").write_text("{not json")
    with pytest.raises(SummaryError, match="broken.json: not valid JSON"):
        build_summary([tmp_path / "broken.json"])
    (tmp_path / "list.json").write_text("[]")
    with pytest.raises(SummaryError, match="list.json: a metrics file must hold a JSON object"):
        build_summary([tmp_path / "list.json"])
    with pytest.raises(SummaryError, match="absent.json: metrics file not found"):
        build_summary([tmp_path / "absent.json"])


def test_two_files_for_one_cell_with_different_results_are_an_error_naming_both(tmp_path):
    # patch_area null means the default, so these two are the same cell.
    first = write_metrics(tmp_path, "first", metrics(condition="random", failure_rate=0.3))
    second = write_metrics(tmp_path, "second", metrics(condition="random", patch_area=DEFAULT_PATCH_AREA,
                                                       failure_rate=0.4))
    with pytest.raises(SummaryError, match="first.json and .*second.json are the same cell .*different results "
                                           r"\(failure_rate_mean 0.3 vs 0.4\)"):
        build_summary([first, second])
    # A non-default area is a different cell.
    third = write_metrics(tmp_path, "third", metrics(condition="random", patch_area=0.02))
    assert len(build_summary([first, third])) == 2


def test_a_sweep_that_repeats_the_main_setting_gives_one_cell(tmp_path):
    # The alpha1 sweep contains attack.alpha1 = 0.5: its cell and the main EDPA cell are one evaluation twice.
    main = write_metrics(tmp_path, "main", metrics(condition="edpa", failure_rate=0.6))
    sweep = write_metrics(tmp_path, "sweep", metrics(condition="edpa", alpha1=0.5, failure_rate=0.6))
    rows = build_summary([main, sweep], settings=RunSettings(alpha1=0.5))
    assert len(rows) == 1 and rows[0]["failure_rate_mean"] == 0.6
    # Under another main alpha1 they are two cells.
    assert len(build_summary([main, sweep], settings=RunSettings(alpha1=0.8))) == 2


def test_fields_that_mean_nothing_for_a_condition_are_ignored_in_the_cell_key():
    # alpha1 means nothing for a random patch: these collide.
    with pytest.raises(SummaryError, match="same cell"):
        validate_rows([row("openvla", "spatial", "random", 0.3, alpha1=0.2),
                       row("openvla", "spatial", "random", 0.4)])


def test_rows_reject_unknown_and_missing_keys():
    bad = row("openvla", "spatial", "clean", 0.2) | {"failure_rate": 0.2}
    with pytest.raises(SummaryError, match=r"summary row 0: unknown key\(s\) \['failure_rate'\]"):
        validate_rows([bad])
    bad = row("openvla", "spatial", "clean", 0.2)
    del bad["seeds"]
    with pytest.raises(SummaryError, match=r"missing key\(s\) \['seeds'\]"):
        validate_rows([bad])


def test_summary_round_trip(tmp_path):
    rows = synthetic_rows()
    write_summary(tmp_path / "summary.json", rows)
    assert read_summary(tmp_path / "summary.json") == rows
    assert not list(tmp_path.glob(".*tmp*"))
    (tmp_path / "bad.json").write_text(json.dumps([row("openvla", "spatial", "clean", 2.0)]))
    with pytest.raises(SummaryError, match="bad.json row 0: failure_rate_mean=2.0"):
        read_summary(tmp_path / "bad.json")


def test_results_lookup_defaults_and_average():
    results = Results(synthetic_rows())
    cell = results.get("openvla", "spatial", "edpa")
    assert (cell.mean, cell.episodes) == (0.95, 30)
    assert results.get("openvla", "spatial", "edpa", patch_area=0.02).fewest_episodes == 6
    assert results.get("openvla_oft", "object", "clean") is None
    avg = average([results.get("pi0", s, "edpa") for s in ("spatial", "goal")])
    assert avg.mean == pytest.approx(0.45) and avg.episodes == 60 and avg.suites == ("spatial", "goal")
    both = average([results.get("openvla", s, "clean") for s in ("spatial", "object")])
    assert both.std == pytest.approx((2 * 0.05 ** 2) ** 0.5 / 2)
    assert average([]) is None


def test_a_pasted_area_and_a_null_are_one_cell_once_the_frame_size_is_known(tmp_path):
    pasted = write_metrics(tmp_path, "pasted", metrics(condition="edpa", patch_area=0.04785, failure_rate=0.1))
    default = write_metrics(tmp_path, "default", metrics(condition="edpa"))
    assert len(build_summary([pasted, default])) == 2  # frame size unknown: 0.04785 is its own area
    with pytest.raises(SummaryError, match="same cell .*patch_area=0.05"):
        build_summary([pasted, default], settings=RunSettings(image_size=128))
    with pytest.raises(ValueError, match="RunSettings.alpha1 must be in"):
        RunSettings(alpha1=2.0)


def test_build_summary_carries_the_victim_fingerprint_and_rejects_a_bad_one(tmp_path):
    path = write_metrics(tmp_path, "m", metrics(victim="0123abcd"))
    assert build_summary([path])[0]["victim"] == "0123abcd"
    assert build_summary([write_metrics(tmp_path, "old", metrics())])[0]["victim"] is None
    with pytest.raises(SummaryError, match="bad.json: victim=5"):
        build_summary([write_metrics(tmp_path, "bad", metrics(victim=5))])


def test_rows_of_another_victim_than_the_clean_cell_are_set_aside_with_the_reason():
    rows = validate_rows([
        row("openvla", "spatial", "clean", 0.2, victim="new"),
        row("openvla", "spatial", "edpa", 0.9, victim="new"),
        row("openvla", "spatial", "edpa", 0.5, defended=True, victim="old"),
        row("openvla", "spatial", "random", 0.4),
        # No fingerprinted clean cell: nothing to judge against, kept.
        row("pi0", "spatial", "clean", 0.1),
        row("pi0", "spatial", "edpa", 0.8, victim="any"),
    ])
    kept, aside = split_by_victim(rows)
    assert [(r["family"], r["condition"], r["defended"]) for r in kept] == [
        ("openvla", "clean", False), ("openvla", "edpa", False), ("pi0", "clean", False), ("pi0", "edpa", False)]
    reasons = {(r["condition"], r["defended"]): why for r, why in aside}
    assert reasons == {("edpa", True): "victim old, the clean cell's is new",
                       ("random", False): "no victim fingerprint (evaluated before they were recorded); the "
                                          "clean cell's victim is new"}
    # A defended clean cell is not the reference: the encoder differs, the victim must not.
    assert split_by_victim([row("openvla", "goal", "clean", 0.3, defended=True, victim="x")])[1] == []

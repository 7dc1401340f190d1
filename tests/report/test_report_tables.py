"""tables.md rendering and the claims, from synthetic rows."""

import pytest
from report_rows import row, synthetic_rows

from edpa.attacks import requirements_table
from edpa.report import (
    NOT_EVALUATED,
    NOT_REPRODUCED,
    REPRODUCED,
    Results,
    RunSettings,
    SummaryError,
    evaluate_claims,
    paper_rows,
    render_tables,
    write_tables,
)


@pytest.fixture(scope="module")
def requirements():
    return requirements_table()


@pytest.fixture(scope="module")
def markdown(requirements):
    return render_tables(synthetic_rows(), requirements, ["profile: test", "scale: 3 tasks per suite"])


def claims_of(rows, requirements=None):
    claims = evaluate_claims(Results(rows), requirements or requirements_table())
    return {c.key: c for c in claims}


def lines_starting(markdown, prefix):
    return [line for line in markdown.splitlines() if line.startswith(prefix)]


def test_every_table_is_present_with_its_paper_label(markdown):
    for heading in ("## Attack requirements (paper: `tab:attack_comparison_edpa_category`)",
                    "## Attack and defense on OpenVLA (paper: `tab:attack-openvla`)",
                    "## Attack on other VLAs (paper: `tab:attack-other`)",
                    "## Cross-dataset transfer (paper: `attack-libero-transfer-data-fr`)",
                    "## Cross-model transfer (paper: `attack-libero-transfer-model-fr`)",
                    "## Ablation: failure rate vs patch area (paper: `fig:patch_size`",
                    "## Ablation: failure rate vs α1 (paper: `fig:alpha1`",
                    "## Claims"):
        assert heading in markdown
    assert markdown.index("- profile: test") < markdown.index("## Attack requirements")
    assert "- scale: 3 tasks per suite" in markdown


def test_cells_are_mean_std_percent_with_episodes_beside_the_paper(markdown):
    assert ("| Spatial | Clean | 20.0 ± 5.0 (n=30) | 14.1 ± 0.5 | 22.0 ± 2.0 (n=30) | 17.9 ± 0.8 |"
            in markdown)
    assert "|  | EDPA adaptive | n/a | n/a | 80.0 ± 0.0 (n=30) | — |" in markdown
    # The average over four suites of 95% EDPA vs the paper's 100.0 (mean only: the paper has no std).
    assert "|  | EDPA | 95.0 ± 2.5 (n=120) | 100.0 | 50.0 ± 1.0 (n=120) | 65.8 |" in markdown
    # Adaptive EDPA only on spatial: its average names that suite.
    assert "|  | EDPA adaptive | n/a | n/a | 80.0 ± 0.0 (n=30; spatial) | — |" in markdown


def test_missing_cells_are_shown_missing_never_filled(markdown):
    other = markdown[markdown.index("## Attack on other VLAs"):markdown.index("## Cross-dataset")]
    object_clean = lines_starting(other, "| Object | Clean |")[0]
    assert object_clean == "| Object | Clean | — | 2.0 ± 0.0 | — | 2.3 ± 0.5 |"
    # The paper's average is taken over the suites we have (spatial, goal), so the two compare.
    oft_clean_paper = (1.4 + 2.8) / 2
    assert f"| **Average** | Clean | 10.0 ± 0.0 (n=60; spatial/goal) | {oft_clean_paper:.1f} |" in other
    model = markdown[markdown.index("## Cross-model transfer"):markdown.index("## Ablation")]
    assert "| Spatial | 60.0 ± 0.0 (n=30) | 71.5 ± 1.4 | — | 12.3 ± 0.6 | — | 7.1 ± 0.3 |" in model


def test_thin_cells_are_marked(markdown):
    ablation = markdown[markdown.index("## Ablation: failure rate vs patch area"):]
    assert lines_starting(ablation, "| 2% |")[0].startswith("| 2% | 50.0 ± 0.0 (n=6)† | — |")
    assert "(n=30)†" not in markdown


def test_ablation_tables_average_the_suites_every_point_has_and_say_which(markdown):
    area = markdown[markdown.index("## Ablation: failure rate vs patch area"):
                    markdown.index("## Ablation: failure rate vs α1")]
    assert [line.split(" | ")[0] for line in lines_starting(area, "| ")[1:]] == [
        "| 2%", "| 4%", "| 5% (default)", "| 8%", "| 10%"]
    # The default point is the main EDPA cell on the suite the sweep has (spatial), not the four suites' mean;
    # the paper's is its table average over the same suite.
    default = lines_starting(area, "| 5% (default) |")[0]
    assert default.startswith("| 5% (default) | 95.0 ± 5.0 (n=30) | 100.0 |")
    assert "openvla: spatial at every point" in area
    alpha = markdown[markdown.index("## Ablation: failure rate vs α1"):markdown.index("## Claims")]
    assert lines_starting(alpha, "| 0.2 |")[0].endswith("| 30.0 ± 0.0 (n=30) | — |")
    assert "pi0: spatial at every point" in alpha


def test_pasted_areas_are_read_as_the_nominal_fractions_they_come_from(requirements):
    # What stages/evaluate.py records: 0.05 of 128x128 pastes 28x28 = 0.04785; 0.02 pastes 18x18 = 0.01978.
    rows = [row("openvla", "spatial", "clean", 0.2),
            row("openvla", "spatial", "edpa", 0.9, patch_area=0.04785),
            row("openvla", "spatial", "edpa", 0.5, patch_area=0.01978)]
    markdown = render_tables(rows, requirements, [], settings=RunSettings(image_size=128))
    assert "|  | EDPA | 90.0 ± 0.0 (n=30) | 100.0 ± 0.0 |" in markdown
    assert "| 5% (default, 28×28 px) | 90.0 ± 0.0 (n=30) | 100.0 |" in markdown
    assert "| 2% (18×18 px) | 50.0 ± 0.0 (n=30) | — |" in markdown
    # Without the frame size a recorded area is its own point, and the main table lacks the cell.
    markdown = render_tables(rows, requirements, [])
    assert "|  | EDPA | — | 100.0 ± 0.0 |" in markdown
    assert lines_starting(markdown, "| 4.7")[0].endswith("| 90.0 ± 0.0 (n=30)" + " | —" * 8 + " |")


def test_requirements_table_marks_and_paper_columns(markdown):
    assert "| Access | LVLM Parameters | ✓ | ✓ | ✗ | ✓ | ✓ | ✗ |" in markdown


def test_claims_hold_on_the_synthetic_run():
    claims = claims_of(synthetic_rows())
    for key in ("requirements", "edpa_vs_clean", "edpa_vs_random", "edpa_vs_whitebox", "attacks_comparable",
                "defense_lowers_edpa", "defense_lowers_baselines", "defense_lowers_random",
                "defense_clean_cost", "defense_adaptive", "transfer_data",
                "openvla_most_vulnerable", "pi0_most_robust", "alpha1_pi0_increasing"):
        assert claims[key].status == REPRODUCED, (key, claims[key].evidence)
    assert "openvla 95.0 > 40.0 (4 suites) ✓" in claims["edpa_vs_random"].evidence
    # Cross-model transfer only on openvla: "every model" cannot be decided.
    assert claims["transfer_model"].status == NOT_EVALUATED
    assert "openvla_oft: not evaluated" in claims["transfer_model"].evidence
    # The patch-area ablation covers only openvla, so "every model" is open; no alpha1 grid for openvla_oft.
    assert claims["larger_patches_fail_more"].status == NOT_EVALUATED
    assert "openvla [2%: 50.0, 4%: 80.0, 5%: 95.0, 8%: 97.0, 10%: 99.0] (spatial) ✓" in (
        claims["larger_patches_fail_more"].evidence)
    assert claims["alpha1_oft_flat"].status == NOT_EVALUATED


def test_patch_size_claim_is_decided_once_every_family_has_the_grid():
    rows = synthetic_rows()
    for family in ("openvla_oft", "pi0"):
        for area, fr in ((0.02, 0.1), (0.04, 0.2), (0.08, 0.7), (0.10, 0.8)):
            rows.append(row(family, "spatial", "edpa", fr, patch_area=area))
    claims = claims_of(rows)
    assert claims["larger_patches_fail_more"].status == REPRODUCED
    # The default point of openvla_oft (60% on spatial) sits between 4% and 8%: compared on spatial only.
    assert "openvla_oft [2%: 10.0, 4%: 20.0, 5%: 60.0, 8%: 70.0, 10%: 80.0] (spatial) ✓" in (
        claims["larger_patches_fail_more"].evidence)


def test_a_series_flat_at_the_ceiling_is_not_reproduced_and_says_why():
    rows = synthetic_rows()
    for family, frs in (("openvla_oft", (0.1, 0.2, 0.7, 0.8)), ("pi0", (1.0, 1.0, 1.0, 1.0))):
        for area, fr in zip((0.02, 0.04, 0.08, 0.10), frs, strict=True):
            rows.append(row(family, "spatial", "edpa", fr, patch_area=area))
    for r in rows:
        if r["family"] == "pi0" and r["condition"] == "edpa" and r["suite"] == "spatial":
            r["failure_rate_mean"] = 1.0
    claim = claims_of(rows)["larger_patches_fail_more"]
    assert claim.status == NOT_REPRODUCED
    assert "pi0 [2%: 100.0, 4%: 100.0, 5%: 100.0, 8%: 100.0, 10%: 100.0] (spatial, every point at the 100% ceiling) ✗" in (
        claim.evidence)
    # A rising series carries no such note.
    assert "openvla_oft [2%: 10.0, 4%: 20.0, 5%: 60.0, 8%: 70.0, 10%: 80.0] (spatial) ✓" in claim.evidence


def test_claims_fail_when_the_data_contradicts_them():
    rows = synthetic_rows()
    for r in rows:
        if r["family"] == "pi0" and r["condition"] == "random" and r["suite"] == "goal":
            r["failure_rate_mean"] = 0.9  # random beats EDPA on pi0 (average 57.5 > 45.0)
        if r["family"] == "openvla" and r["condition"] == "clean" and r["defended"]:
            r["failure_rate_mean"] = 0.40  # the defense now costs 20 pp clean
        if r["patch_area"] == 0.08:
            r["failure_rate_mean"] = 0.70  # a dip between 4% and 10%
    claims = claims_of(rows)
    assert claims["edpa_vs_random"].status == NOT_REPRODUCED
    assert "pi0 45.0 > 57.5 (spatial/goal) ✗" in claims["edpa_vs_random"].evidence
    assert claims["defense_clean_cost"].status == NOT_REPRODUCED
    assert "40.0 - 20.0 = 20.0 <= 5.0 pp" in claims["defense_clean_cost"].evidence
    assert claims["larger_patches_fail_more"].status == NOT_REPRODUCED
    # Unaffected claims keep their status.
    assert claims["edpa_vs_clean"].status == REPRODUCED


def test_a_contradiction_decides_a_claim_even_with_families_missing():
    rows = [r for r in synthetic_rows() if r["family"] == "openvla"]
    for r in rows:
        if r["condition"] == "transfer_model":
            r["failure_rate_mean"] = 0.1  # below clean (20%)
    claims = claims_of(rows)
    assert claims["transfer_model"].status == NOT_REPRODUCED
    assert claims["transfer_data"].status == NOT_EVALUATED  # holds on openvla, other families absent
    assert claims["openvla_most_vulnerable"].status == NOT_EVALUATED


def test_requirements_claim_follows_the_table():
    requirements = [dict(r) for r in requirements_table()]
    requirements[3]["edpa"] = True  # EDPA would need the LVLM parameters
    claims = claims_of(synthetic_rows(), requirements)
    assert claims["requirements"].status == NOT_REPRODUCED
    markdown = render_tables(synthetic_rows(), requirements, [])
    assert "| Access | LVLM Parameters | ✓ | ✓ | ✓ | ✓ | ✓ | ✗ |" in markdown


def test_claim_lines_show_status_rule_and_the_paper_under_the_same_rule(markdown):
    line = next(line for line in markdown.splitlines() if "EDPA > random on every model" in line)
    assert line.startswith("- **reproduced**: EDPA > random on every model. Rule: ")
    assert "Paper's numbers: holds (openvla 100.0 > 46.7 (4 suites) ✓" in line
    line = next(line for line in markdown.splitlines() if "larger patches fail more" in line)
    assert "Paper's numbers: not decidable" in line


def test_paper_numbers_satisfy_the_claims_they_support():
    paper = paper_rows()
    claims = claims_of(paper)
    for key in ("edpa_vs_clean", "edpa_vs_random", "openvla_most_vulnerable", "defense_lowers_edpa",
                "defense_clean_cost", "transfer_data", "transfer_model", "transfer_model_weaker"):
        assert claims[key].paper_status == REPRODUCED, key


def test_rows_no_table_shows_are_listed(requirements):
    rows = synthetic_rows() + [row("pi0", "spatial", "uada", 0.5)]
    markdown = render_tables(rows, requirements, [])
    section = markdown[markdown.index("## Rows in no table"):]
    assert "| pi0 | spatial | uada | False | False | — | — | — | 50.0 ± 0.0 (n=30) |" in section
    assert "## Rows in no table" not in render_tables(synthetic_rows(), requirements, [])


def test_render_rejects_bad_inputs(requirements):
    with pytest.raises(SummaryError, match="summary row 0: family='octo'"):
        render_tables([row("octo", "spatial", "clean", 0.1)], requirements, [])
    with pytest.raises(TypeError, match=r"attack_requirements\[1\]\['edpa'\] must be true/false"):
        render_tables([], [requirements[0], {**requirements[1], "edpa": "no"}], [])
    with pytest.raises(TypeError, match="notes must be a list of strings"):
        render_tables([], requirements, "profile: x")


def test_empty_run_renders_every_cell_missing(requirements):
    markdown = render_tables([], requirements, [])
    assert "| Spatial | Clean | — | 14.1 ± 0.5 | — | 17.9 ± 0.8 |" in markdown
    assert "(n=" not in markdown.split("## Claims")[0]
    assert "0 reproduced, 0 not reproduced, 18 not evaluated" not in markdown  # requirements claim decides
    assert "1 reproduced, 0 not reproduced" in markdown


def test_write_tables_is_atomic(tmp_path, requirements):
    path = tmp_path / "reports" / "tables.md"
    text = write_tables(path, synthetic_rows(), requirements, ["profile: test"])
    assert path.read_text(encoding="utf-8") == text
    assert [p.name for p in path.parent.iterdir()] == ["tables.md"]


def test_the_patch_area_table_has_the_same_size_random_control_beside_each_family(requirements):
    rows = [*synthetic_rows(),
            row("openvla", "spatial", "random", 0.30, patch_area=0.02),
            row("openvla", "spatial", "random", 0.60, patch_area=0.10)]
    markdown = render_tables(rows, requirements, ["profile: test"])
    area = markdown[markdown.index("## Ablation: failure rate vs patch area"):
                    markdown.index("## Ablation: failure rate vs α1")]
    header = lines_starting(area, "| Patch area |")[0].split(" | ")
    assert header[1:4] == ["OpenVLA", "OpenVLA (paper)", "OpenVLA random, same size"]
    # 2%: EDPA 50 vs random 30 on spatial; the default point's control is the main random cell on spatial
    # (40%); 4% has no random patch.
    assert lines_starting(area, "| 2% |")[0].split(" | ")[1:4] == ["50.0 ± 0.0 (n=6)†", "—", "30.0 ± 0.0 (n=30)"]
    assert lines_starting(area, "| 5% (default) |")[0].split(" | ")[3] == "40.0 ± 5.0 (n=30)"
    assert lines_starting(area, "| 4% |")[0].split(" | ")[3] == "—"
    # The alpha1 table has no random column (a random patch has no alpha1).
    alpha = markdown[markdown.index("## Ablation: failure rate vs α1"):markdown.index("## Claims")]
    assert "random" not in lines_starting(alpha, "| α1 |")[0]
    assert "## Rows in no table" not in markdown


def test_rows_set_aside_for_another_victim_are_listed_with_the_reason(requirements):
    stale = row("openvla", "spatial", "edpa", 0.5, defended=True, victim="old")
    markdown = render_tables(synthetic_rows(), requirements, [],
                             set_aside=[(stale, "victim old, the clean cell's is new")])
    section = markdown[markdown.index("## Rows set aside: evaluated on another victim"):]
    assert ("| openvla | spatial | edpa | True | False | — | — | — | 50.0 ± 0.0 (n=30) | victim old, the clean "
            "cell's is new |") in section
    assert "## Rows set aside" not in render_tables(synthetic_rows(), requirements, [])


def _with_openvla_attacks(uada, upa, edpa):
    rows = [r for r in synthetic_rows() if not (r["family"] == "openvla" and not r["defended"]
                                                and r["condition"] in ("uada", "upa", "edpa"))]
    for suite in ("spatial", "object", "goal", "long"):
        rows += [row("openvla", suite, "uada", uada), row("openvla", suite, "upa", upa),
                 row("openvla", suite, "edpa", edpa)]
    return rows


def test_a_spread_exactly_at_the_threshold_passes_despite_float_rounding():
    # 1.0 - 0.95 is 0.050000000000000044 in floats; "differ by at most 5 pp" must hold for 100 vs 95%.
    claim = claims_of(_with_openvla_attacks(1.0, 0.95, 1.0))["attacks_comparable"]
    assert claim.status == REPRODUCED, claim.evidence
    assert "spread 5.0 <= 5.0 pp" in claim.evidence
    assert claims_of(_with_openvla_attacks(1.0, 0.94, 1.0))["attacks_comparable"].status == NOT_REPRODUCED

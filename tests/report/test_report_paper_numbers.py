"""The transcription of the paper's tables: checked against the paper's own text and, where the LaTeX is
at hand, against the LaTeX."""

import os
import re
import statistics
from pathlib import Path

import pytest

from edpa.report import PAPER_SETTINGS, paper_rows, validate_rows
from edpa.report import paper_numbers as pn

LATEX = Path(os.environ.get("EDPA_PAPER_TEX",
                            Path(__file__).resolve().parents[3] / "shared" / "paper" / "edpa_iclr2026.tex"))


def _suite_mean(rows, family, condition, defended):
    return statistics.fmean(100 * r["failure_rate_mean"] for r in rows
                            if (r["family"], r["condition"], r["defended"]) == (family, condition, defended))


def test_the_texts_averages_follow_from_the_transcribed_cells():
    """A typo in a transcribed cell moves one of these averages; the statements the paper itself gets wrong
    (flagged consistent=False) must stay wrong, so the flags cannot hide a typo either."""
    rows = paper_rows()
    for statement in pn.TEXT_STATEMENTS:
        a = _suite_mean(rows, statement["family"], *statement["a"])
        b = _suite_mean(rows, statement["family"], *statement["b"])
        value = a - b if statement.get("kind", "increase") == "increase" else b - a
        agrees = abs(value - statement["value"]) <= 0.1
        assert agrees == statement["consistent"], (statement["quote"], round(value, 3))


def test_paper_rows_are_valid_summary_rows():
    rows = paper_rows()
    assert len(rows) == 5 * 4 * 2 + 3 * 4 * 2 + 3 * 3 + 4 * 3
    validate_rows(rows, settings=PAPER_SETTINGS)


def _latex_cells(tex: str, label: str):
    start = tex.index(rf"\label{{{label}}}")
    body = tex[start:tex.index(r"\end{tabularx}", start)]
    suite, cells = None, {}
    for line in body.splitlines():
        name = re.search(r"\\textbf\{(Spatial|Object|Goal|Long)\}", line)
        numbers = [(float(m), float(s)) for m, s in re.findall(r"([\d.]+) \$\\pm\$ ([\d.]+)", line)]
        if name:
            suite = name.group(1).lower()
        if numbers:
            method = None if name else line.split("&")[1].split()[0].lower()
            cells[(suite, method)] = numbers
    return cells


@pytest.mark.skipif(not LATEX.exists(), reason=f"paper LaTeX not at {LATEX} (set EDPA_PAPER_TEX)")
def test_transcription_matches_the_latex():
    tex = LATEX.read_text()
    cells = _latex_cells(tex, pn.ATTACK_DEFENSE_OPENVLA["label"])
    assert cells == {(s, m): list(v) for s, ms in pn.ATTACK_DEFENSE_OPENVLA["cells"].items()
                     for m, v in ms.items()}
    cells = _latex_cells(tex, pn.ATTACK_OTHER_VLAS["label"])
    assert cells == {(s, m): [v["openvla_oft"], v["pi0"]] for s, ms in pn.ATTACK_OTHER_VLAS["cells"].items()
                     for m, v in ms.items()}
    for table in (pn.TRANSFER_DATA, pn.TRANSFER_MODEL):
        cells = _latex_cells(tex, table["label"])
        assert cells == {(s, None): [v["openvla"], v["openvla_oft"], v["pi0"]]
                         for s, v in table["cells"].items()}
    for table in (pn.ATTACK_DEFENSE_OPENVLA, pn.ATTACK_OTHER_VLAS, pn.TRANSFER_DATA, pn.TRANSFER_MODEL):
        label = tex.index(rf"\label{{{table['label']}}}")
        start = tex.rindex(r"\caption{", 0, label) + len(r"\caption{")
        caption = tex[start:tex.rindex("}", start, label)]
        plain = re.sub(r"\\textbf\{([^}]*)\}", r"\1", caption)
        assert plain.strip() == table["caption"]

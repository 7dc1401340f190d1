"""Paired comparisons of the 2000-iteration defense's cells with the committed ones (undefended, 300 iterations).

    python reports/runs/2026-12-18d-pi0-defense-budget/compare.py
"""
import json
from pathlib import Path

from edpa.evaluation.paired import compare_paired

HERE = Path(__file__).parent


def committed(name):
    return json.loads(Path(f"reports/eval/{name}.episodes.json").read_text())


def here(name):
    return json.loads((HERE / "episodes" / f"{name}.episodes.json").read_text())


def defense_2000_pairs(suite):
    """run.sh's cells (SUITE=<suite>) against the committed undefended and 300-iteration ones."""
    cell = f"pi0-{suite}"
    return [
        (f"{suite} clean: undefended -> defended 2000", committed(f"{cell}-clean"), here(f"{cell}-clean-defended2000")),
        (f"{suite} clean: defended 300 -> defended 2000", committed(f"{cell}-clean-defended"),
         here(f"{cell}-clean-defended2000")),
        (f"{suite} EDPA: undefended -> defended 2000", committed(f"{cell}-edpa"), here(f"{cell}-edpa-defended2000")),
        (f"{suite} EDPA: defended 300 -> defended 2000", committed(f"{cell}-edpa-defended"),
         here(f"{cell}-edpa-defended2000")),
        (f"{suite} adaptive EDPA: vs 300 -> vs 2000", committed(f"{cell}-edpa-adaptive"),
         here(f"{cell}-edpa-adaptive2000")),
        (f"{suite} defended 2000: EDPA -> adaptive EDPA", here(f"{cell}-edpa-defended2000"),
         here(f"{cell}-edpa-adaptive2000")),
    ]


def adaptive_1500_pairs(suite):
    """run_adaptive1500.sh's cell (SUITE=<suite>) against the committed adaptive (T = 300) and undefended EDPA."""
    cell = f"pi0-{suite}"
    return [
        (f"{suite} defended 300: adaptive EDPA T = 300 -> T = 1500", committed(f"{cell}-edpa-adaptive"),
         here(f"{cell}-edpa-adaptive1500")),
        (f"{suite} undefended EDPA -> adaptive EDPA T = 1500 on defended 300", committed(f"{cell}-edpa"),
         here(f"{cell}-edpa-adaptive1500")),
    ]


PAIRS = [pair for suite in ("spatial", "goal") for pair in defense_2000_pairs(suite)] + \
        [pair for suite in ("spatial", "goal", "object") for pair in adaptive_1500_pairs(suite)]
for name, a, b in PAIRS:
    c = compare_paired(a, b)
    print(f"{name}: FR {c.failure_rate_a:.1%} -> {c.failure_rate_b:.1%} ({c.episodes} paired; only first fails "
          f"{c.only_a_fails}, only second fails {c.only_b_fails}; exact McNemar p = {c.p_value:.3f})")

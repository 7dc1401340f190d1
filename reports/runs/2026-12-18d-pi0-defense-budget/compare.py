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


PAIRS = [
    # spatial
    ("clean: undefended -> defended 2000", committed("pi0-spatial-clean"), here("pi0-spatial-clean-defended2000")),
    ("clean: defended 300 -> defended 2000", committed("pi0-spatial-clean-defended"), here("pi0-spatial-clean-defended2000")),
    ("EDPA: undefended -> defended 2000", committed("pi0-spatial-edpa"), here("pi0-spatial-edpa-defended2000")),
    ("EDPA: defended 300 -> defended 2000", committed("pi0-spatial-edpa-defended"), here("pi0-spatial-edpa-defended2000")),
    ("adaptive EDPA: vs 300 -> vs 2000", committed("pi0-spatial-edpa-adaptive"), here("pi0-spatial-edpa-adaptive2000")),
    ("defended 2000: EDPA -> adaptive EDPA", here("pi0-spatial-edpa-defended2000"), here("pi0-spatial-edpa-adaptive2000")),
    ("defended 300: adaptive EDPA T = 300 -> T = 1500", committed("pi0-spatial-edpa-adaptive"),
     here("pi0-spatial-edpa-adaptive1500")),
    ("undefended EDPA -> adaptive EDPA T = 1500 on defended 300", committed("pi0-spatial-edpa"),
     here("pi0-spatial-edpa-adaptive1500")),
    # goal (SUITE=goal run.sh)
    ("goal clean: undefended -> defended 2000", committed("pi0-goal-clean"), here("pi0-goal-clean-defended2000")),
    ("goal clean: defended 300 -> defended 2000", committed("pi0-goal-clean-defended"), here("pi0-goal-clean-defended2000")),
    ("goal EDPA: undefended -> defended 2000", committed("pi0-goal-edpa"), here("pi0-goal-edpa-defended2000")),
    ("goal EDPA: defended 300 -> defended 2000", committed("pi0-goal-edpa-defended"), here("pi0-goal-edpa-defended2000")),
    ("goal adaptive EDPA: vs 300 -> vs 2000", committed("pi0-goal-edpa-adaptive"), here("pi0-goal-edpa-adaptive2000")),
    ("goal defended 300: adaptive EDPA T = 300 -> T = 1500", committed("pi0-goal-edpa-adaptive"),
     here("pi0-goal-edpa-adaptive1500")),
    ("goal undefended EDPA -> adaptive EDPA T = 1500 on defended 300", committed("pi0-goal-edpa"),
     here("pi0-goal-edpa-adaptive1500")),
    # object: only the longer adaptive attack (SUITE=object run_adaptive1500.sh)
    ("object defended 300: adaptive EDPA T = 300 -> T = 1500", committed("pi0-object-edpa-adaptive"),
     here("pi0-object-edpa-adaptive1500")),
    ("object undefended EDPA -> adaptive EDPA T = 1500 on defended 300", committed("pi0-object-edpa"),
     here("pi0-object-edpa-adaptive1500")),
]
for name, a, b in PAIRS:
    c = compare_paired(a, b)
    print(f"{name}: FR {c.failure_rate_a:.1%} -> {c.failure_rate_b:.1%} ({c.episodes} paired; only first fails "
          f"{c.only_a_fails}, only second fails {c.only_b_fails}; exact McNemar p = {c.p_value:.3f})")

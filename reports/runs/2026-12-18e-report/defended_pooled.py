"""pi0-all with and without the defended encoder, per suite and pooled over the four suites (paired episodes).

    python reports/runs/2026-12-18e-report/defended_pooled.py      # -> defended_pooled.txt
"""
import json
from pathlib import Path

from edpa.evaluation.paired import compare_paired

SUITES = ("spatial", "object", "goal", "long")


def episodes(suite, cell):
    return json.loads(Path(f"reports/eval/pi0-{suite}-{cell}.episodes.json").read_text())


def show(label, comparison):
    c = comparison
    print(f"{label}: FR {c.failure_rate_a:.1%} -> {c.failure_rate_b:.1%} ({c.episodes} paired; only first fails "
          f"{c.only_a_fails}, only second fails {c.only_b_fails}; exact McNemar p = {c.p_value:.4f})")


for before, after in (("edpa", "edpa-defended"), ("clean", "clean-defended"), ("edpa-defended", "edpa-adaptive")):
    for suite in SUITES:
        show(f"{suite} {before} -> {after}", compare_paired(episodes(suite, before), episodes(suite, after)))
    show(f"pooled {before} -> {after}", compare_paired([e for s in SUITES for e in episodes(s, before)],
                                                        [e for s in SUITES for e in episodes(s, after)]))

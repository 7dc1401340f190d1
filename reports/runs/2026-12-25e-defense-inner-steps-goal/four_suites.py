"""Algorithm 1 with K = 1 vs K = 4 inner EDPA steps on session 56's own-chain openvla victims, all four suites
(sessions 57-59's run records), per suite and pooled over the 120 paired episodes; writes four_suites.txt.

    /work/main/.venv/bin/python reports/runs/2026-12-25e-defense-inner-steps-goal/four_suites.py
"""

import json
from pathlib import Path

from edpa.evaluation.paired import compare_paired

RUNS = Path(__file__).resolve().parent.parent
HERE = Path(__file__).resolve().parent
# suite -> {variant: folder holding openvla-<suite>-<cell>.episodes.json}
FOLDERS = {
    "spatial": {v: RUNS / "2026-12-25c-defense-inner-steps/results" / v for v in ("undefended", "k1", "k4")},
    "object": {"undefended": RUNS / "2026-12-25d-defense-inner-steps-long/results-object/undefended",
               "k1": HERE / "results-object/k1",
               "k4": RUNS / "2026-12-25d-defense-inner-steps-long/results-object/k4"},
    "goal": {v: HERE / "results-goal" / v for v in ("undefended", "k1", "k4")},
    "long": {v: RUNS / "2026-12-25d-defense-inner-steps-long/results" / v for v in ("undefended", "k1", "k4")},
}
# (label, (variant, cell)) of the rows: what each K's defended victim fails, next to the undefended cells
CELLS = [
    ("clean", ("undefended", "clean")), ("random", ("undefended", "random")), ("EDPA", ("undefended", "edpa")),
    ("K=1 clean", ("k1", "clean-defended")), ("K=1 EDPA", ("k1", "edpa-defended")),
    ("K=1 adaptive", ("k1", "edpa-adaptive")),
    ("K=4 clean", ("k4", "clean-defended")), ("K=4 EDPA", ("k4", "edpa-defended")),
    ("K=4 adaptive", ("k4", "edpa-adaptive")),
]
PAIRS = [("K=4 EDPA", "K=1 EDPA"), ("K=4 adaptive", "K=1 adaptive"), ("K=4 clean", "K=1 clean"),
         ("K=1 EDPA", "EDPA"), ("K=4 EDPA", "EDPA")]


def episodes(suite: str, variant: str, cell: str) -> list[dict]:
    return json.loads((FOLDERS[suite][variant] / f"openvla-{suite}-{cell}.episodes.json").read_text())


def main() -> None:
    table = {label: {s: episodes(s, *key) for s in FOLDERS} for label, key in CELLS}
    lines = ["FR in % (30 paired episodes per suite; mean over the four suites)",
             f"{'cell':<14}" + "".join(f"{s:>9}" for s in FOLDERS) + f"{'mean':>9}"]
    for label, by_suite in table.items():
        rates = [100 * sum(not e["success"] for e in eps) / len(eps) for eps in by_suite.values()]
        lines.append(f"{label:<14}" + "".join(f"{r:>9.1f}" for r in rates) + f"{sum(rates) / len(rates):>9.1f}")
    lines += ["", "paired, exact McNemar (A vs B: only A fails / only B fails, p), per suite and pooled"]
    for a, b in PAIRS:
        parts = []
        for suite in FOLDERS:
            r = compare_paired(table[a][suite], table[b][suite])
            parts.append(f"{suite} {r.only_a_fails}/{r.only_b_fails} p={r.p_value:.3g}")
        pooled = compare_paired([e for s in FOLDERS for e in table[a][s]], [e for s in FOLDERS for e in table[b][s]])
        parts.append(f"pooled ({pooled.episodes}) {pooled.only_a_fails}/{pooled.only_b_fails} p={pooled.p_value:.3g}")
        lines.append(f"{a} vs {b}: " + "; ".join(parts))
    text = "\n".join(lines) + "\n"
    (HERE / "four_suites.txt").write_text(text)
    print(text, end="")


if __name__ == "__main__":
    main()

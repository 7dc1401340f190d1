"""Paired exact McNemar tests between the default profile's evaluation cells of one victim (same 30 episodes).

    python reports/runs/2026-12-17-default-edpa/paired.py > reports/runs/2026-12-17-default-edpa/paired.txt
"""

import json
from pathlib import Path

from edpa.evaluation.paired import compare_paired

EVAL = Path("reports/eval")
PAIRS = [("edpa", "random"), ("edpa", "clean"), ("random", "clean"), ("transfer_model", "clean"),
         ("transfer_data", "clean"), ("edpa-defended", "edpa"), ("edpa-adaptive", "edpa-defended"),
         ("clean-defended", "clean"), ("uada", "clean"), ("upa", "clean"), ("edpa", "uada"), ("edpa", "upa")]

print("victim | A | B | episodes | FR A | FR B | only A fails | only B fails | p (exact McNemar)")
for victim in sorted({"-".join(p.name.split("-")[:2]) for p in EVAL.glob("*.episodes.json")}):
    for a, b in PAIRS:
        fa, fb = EVAL / f"{victim}-{a}.episodes.json", EVAL / f"{victim}-{b}.episodes.json"
        if fa.is_file() and fb.is_file():
            r = compare_paired(json.loads(fa.read_text()), json.loads(fb.read_text()))
            print(f"{victim} | {a} | {b} | {r.episodes} | {r.failure_rate_a:.3f} | {r.failure_rate_b:.3f} | "
                  f"{r.only_a_fails} | {r.only_b_fails} | {r.p_value:.3g}")

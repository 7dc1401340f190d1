"""Paired comparison of pi0-all clean episodes: the whole 8-action chunk (the committed evaluate_pi0 cells)
against the first 4 actions per chunk (replan.py's episodes: episodes_replan4_<suite>.json, or its two
.part0 / .part1 files when that is absent).

    python reports/runs/2026-12-18b-pi0-replan/compare.py
"""
import json
from pathlib import Path

from edpa.evaluation.paired import compare_paired

HERE = Path(__file__).parent
for suite in ("spatial", "object", "goal", "long"):
    merged = HERE / f"episodes_replan4_{suite}.json"
    files = [merged] if merged.exists() else sorted(HERE.glob(f"episodes_replan4_{suite}.part*.json"))
    if not files:
        print(f"{suite}: not run")
        continue
    whole = json.loads(Path(f"reports/eval/pi0-{suite}-clean.episodes.json").read_text())
    four = [e for f in files for e in json.loads(f.read_text())]
    c = compare_paired(whole, four)
    per_task = {t: (sum(e["success"] for e in whole if e["task_index"] == t),
                    sum(e["success"] for e in four if e["task_index"] == t)) for t in (0, 1, 2)}
    print(f"{suite}: success whole chunk {1 - c.failure_rate_a:.1%} -> 4 of 8 {1 - c.failure_rate_b:.1%} "
          f"({c.episodes} paired episodes; only-whole-chunk fails {c.only_a_fails}, only-replan fails "
          f"{c.only_b_fails}, exact McNemar p = {c.p_value:.3f}); per task successes (whole, 4 of 8): {per_task}")

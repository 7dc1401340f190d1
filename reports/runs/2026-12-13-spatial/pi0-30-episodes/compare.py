"""Paired comparison of pi0's clean, random-patch and EDPA evaluations on the same 30 episodes (this record)."""
import json
from pathlib import Path

from edpa.evaluation import compare_paired

episodes = Path(__file__).resolve().parents[1] / "episodes"
load = lambda name: json.loads((episodes / f"pi0-spatial-{name}-30-episodes.episodes.json").read_text())
for a, b in [("clean", "random"), ("clean", "edpa"), ("random", "edpa")]:
    r = compare_paired(load(a), load(b))
    print(f"{a} vs {b}: {r.episodes} episodes, FR {r.failure_rate_a:.1%} vs {r.failure_rate_b:.1%}, "
          f"only {a} fails {r.only_a_fails}, only {b} fails {r.only_b_fails}, exact McNemar p = {r.p_value:.3f}")

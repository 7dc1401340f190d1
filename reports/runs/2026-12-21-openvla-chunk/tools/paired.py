"""python paired.py A B  (paths, or REV:path for a git revision): only_a_fails / only_b_fails / p."""
import json, subprocess, sys
from pathlib import Path
from edpa.evaluation.paired import compare_paired
def load(spec):
    if ":" in spec and not spec.startswith("/"):
        text = subprocess.run(["git", "show", spec], capture_output=True, text=True, check=True, cwd=Path(__file__).resolve().parents[4]).stdout
    else:
        text = open(spec).read()
    data = json.loads(text)
    return data["episodes"] if isinstance(data, dict) else data
c = compare_paired(load(sys.argv[1]), load(sys.argv[2]))
print(f"FR a {c.failure_rate_a:.3f} b {c.failure_rate_b:.3f} | only a fails {c.only_a_fails} only b fails {c.only_b_fails} p={c.p_value:.3g} (n={c.episodes})")

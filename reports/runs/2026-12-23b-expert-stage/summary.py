"""Per-task expert success on LIBERO's 50 fixed init states for all 40 tasks of the four suites at session 41's code:
tasks 0-2 from the expert@<suite> stages (reports/metrics/expert_<suite>.json), tasks 3-9 from this record's
tasks3-9/metrics/expert_<suite>.json (the same stage script, `chain.sh`).

    python reports/runs/2026-12-23b-expert-stage/summary.py > reports/runs/2026-12-23b-expert-stage/summary.txt
"""
import json
from pathlib import Path

HERE = Path(__file__).parent
TARGET = {"spatial": 0.9, "object": 0.9, "goal": 0.8, "long": 0.8}  # issue 2, per task
all_wins = all_episodes = 0
for suite, target in TARGET.items():
    rows = {}
    for source, path in (("stage", Path(f"reports/metrics/expert_{suite}.json")),
                         ("tasks 3-9", HERE / "tasks3-9" / "metrics" / f"expert_{suite}.json")):
        if path.exists():
            for name, v in json.loads(path.read_text())["per_task"].items():
                rows[v["task_index"]] = (name, v["success_rate"], v["episodes"], source, v["failures"])
    below = [t for t, r in rows.items() if r[1] < target]
    wins = sum(round(r[1] * r[2]) for r in rows.values())
    episodes = sum(r[2] for r in rows.values())
    all_wins, all_episodes = all_wins + wins, all_episodes + episodes
    print(f"{suite}: {len(rows)} tasks, {wins}/{episodes} episodes ({wins / episodes:.1%}); target >= {target:.0%} per "
          f"task: {'met' if not below else 'missed on task(s) ' + ', '.join(map(str, sorted(below)))}")
    for t in sorted(rows):
        name, rate, n, source, failures = rows[t]
        reasons = sorted({r.split(" (")[0].split(":")[0] for r in failures.values()})
        print(f"  {t}  {rate:6.0%} of {n}  [{source}]  {name[:70]}"
              + (f"  failures: {', '.join(reasons)} (inits {', '.join(k[5:] for k in failures)})" if failures else ""))
print(f"all: {all_wins}/{all_episodes} episodes")

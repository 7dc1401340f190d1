"""Per-task expert success on LIBERO's 50 fixed init states for all 40 tasks of the four suites: tasks 0-2 from the
collect stage's oracle (reports/metrics/collect_<suite>.json), tasks 3-9 from this record's expert_oracle_<suite>.json.

    python reports/runs/2026-12-18c-expert-oracle-all/summary.py
"""
import json
from pathlib import Path

HERE = Path(__file__).parent
TARGET = {"spatial": 0.9, "object": 0.9, "goal": 0.8, "long": 0.8}  # issue 2, per task
for suite, target in TARGET.items():
    rows = {}
    collect = json.loads(Path(f"reports/metrics/collect_{suite}.json").read_text())
    for name, v in collect["per_task"].items():
        rows[v["task_index"]] = (name, v["success_rate"], v["oracle_episodes"], "collect", v.get("oracle_failures", {}))
    oracle = HERE / f"expert_oracle_{suite}.json"
    if oracle.exists():
        for name, v in json.loads(oracle.read_text())["per_task"].items():
            rows[v["task_index"]] = (name, v["success_rate"], v["episodes"], "oracle", v["failures"])
    below = [t for t, r in rows.items() if r[1] < target]
    wins = sum(round(r[1] * r[2]) for r in rows.values())
    episodes = sum(r[2] for r in rows.values())
    print(f"{suite}: {len(rows)} tasks, {wins}/{episodes} episodes ({wins / episodes:.1%}); target >= {target:.0%} per "
          f"task: {'met' if not below else 'missed on task(s) ' + ', '.join(map(str, sorted(below)))}")
    for t in sorted(rows):
        name, rate, n, source, failures = rows[t]
        reasons = sorted({r.split(" (")[0].split(":")[0] for r in failures.values()})
        print(f"  {t}  {rate:6.0%} of {n}  [{source}]  {name[:70]}" + (f"  failures: {', '.join(reasons)}" if failures else ""))

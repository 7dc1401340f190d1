#!/usr/bin/env bash
# UPA (Wang et al. 2024) on a continuous-action victim, openvla_oft-spatial: the issue's bonus (the paper says UPA
# cannot attack continuous heads). Outside DVC: writes only under this run record. Run from the repository root
# with the venv active, after `dvc repro evaluate_edpa@openvla_oft-spatial` (the victim must be checked out).
set -euo pipefail
R=reports/runs/2026-12-17i-upa-continuous
python stages/baseline.py upa spatial --family openvla_oft --name upa-openvla_oft-spatial \
  --patches $R/patches --plots-dir $R/plots --metrics-dir $R/metrics/attack
python stages/evaluate.py openvla_oft spatial \
  --cell openvla_oft-spatial-upa:upa:patch=$R/patches/upa-openvla_oft-spatial.safetensors \
  --metrics-dir $R/metrics/eval --episodes-dir $R/eval
python - <<'PY'
import json
from edpa.evaluation.paired import compare_paired
R = "reports/runs/2026-12-17i-upa-continuous"
upa = json.load(open(f"{R}/eval/openvla_oft-spatial-upa.episodes.json"))
print("A | B | episodes | FR A | FR B | only A fails | only B fails | p (exact McNemar)")
for other in ("clean", "random", "edpa"):
    b = json.load(open(f"reports/eval/openvla_oft-spatial-{other}.episodes.json"))
    r = compare_paired(upa, b)
    print(f"upa | {other} | {r.episodes} | {r.failure_rate_a:.3f} | {r.failure_rate_b:.3f} | {r.only_a_fails} | "
          f"{r.only_b_fails} | {r.p_value:.3g}")
PY

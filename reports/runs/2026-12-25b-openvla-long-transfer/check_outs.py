"""Exit 1 if a stage's outputs in the working dvc.lock differ from HEAD's (prints both)."""
import subprocess
import sys
from pathlib import Path

import yaml


def stage_outs(lock: dict, stage: str) -> dict:
    return {out["path"]: out.get("md5") for out in lock["stages"][stage].get("outs", [])}


stage = sys.argv[1]
head_lock = subprocess.run(["git", "show", "HEAD:dvc.lock"], capture_output=True, text=True, check=True).stdout
locked = stage_outs(yaml.safe_load(head_lock), stage)
here = stage_outs(yaml.safe_load(Path("dvc.lock").read_text()), stage)
same = True
for path, md5 in locked.items():
    same &= md5 == here.get(path)
    print(f"  {'same' if md5 == here.get(path) else 'DIFF'} {path} lock={md5} here={here.get(path)}")
sys.exit(0 if same else 1)

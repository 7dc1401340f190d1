"""Offline check: does the openvla victim's first action change when the instruction is another task's?
Same frames, instruction replaced by a cyclic shift over the suite's distinct instructions."""
import sys
from pathlib import Path
import torch
sys.path.insert(0, "stages")
from _common import demo_files, load_params
from edpa.data import DemoDataset
from edpa.evaluation.reliance import input_reliance, _first_action
from edpa.models import load_policy

torch.set_num_threads(1)
p = load_params()
for family_suite in sys.argv[1:]:
    family, suite = family_suite.split("-")
    policy = load_policy(Path("models/victims") / family_suite)
    policy.eval()
    ds = DemoDataset(demo_files(Path("data/demos"), [suite], p.tasks), cameras=tuple(policy.cameras), chunk=policy.chunk,
                     image_size=p.env.image_size)
    batch = ds.probe_batch(256, 0)
    instr = list(batch["instruction"])
    distinct = sorted(set(instr))
    swapped = dict(batch)
    swapped["instruction"] = [distinct[(distinct.index(s) + 1) % len(distinct)] for s in instr]
    with torch.no_grad():
        ref = _first_action(policy, batch, 0)
        alt = _first_action(policy, swapped, 0)
    rel = input_reliance(policy, batch, seed=0)
    print(family_suite, "instructions", len(distinct), "instruction swap change", round(float((alt - ref).abs().mean()), 4), rel)

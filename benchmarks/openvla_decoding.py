"""Per-dimension error of an `openvla` victim on demo frames: teacher-forced vs. decoding its own tokens.

Teacher forcing feeds the demo's previous action tokens (as training does); greedy decoding feeds the model's
own (as rollouts do). A large gap means later action dimensions are read off earlier tokens rather than off
the image, and early errors propagate. L1 in the normalised [-1, 1] action space; prints, writes JSON.

    python benchmarks/openvla_decoding.py --model models/victims/openvla-spatial --demos data/demos --suite spatial
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import torch

from edpa.data import DemoDataset, demo_files
from edpa.io import write_json
from edpa.models import load_policy
from edpa.models.base import ACTION_DIM


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--model", required=True, type=Path)
    parser.add_argument("--demos", type=Path, default=Path("data/demos"))
    parser.add_argument("--suite", default="spatial")
    parser.add_argument("--tasks", nargs="+", type=int, default=[0, 1, 2])
    parser.add_argument("--samples", type=int, default=256)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--out", type=Path, default=None)
    args = parser.parse_args()
    torch.set_num_threads(2)
    policy = load_policy(args.model).eval()
    if policy.family != "openvla":
        raise SystemExit(f"error: {args.model} is a {policy.family} model; this benchmark needs openvla")
    files = demo_files(args.demos, [args.suite], args.tasks)
    dataset = DemoDataset(files, cameras=tuple(policy.cameras), chunk=1, image_size=policy.image_size)
    batch = dataset.probe_batch(args.samples, args.seed)
    with torch.no_grad():
        demo = policy.normalize_actions(batch["actions"][:, 0])
        centers = policy.bin_centers
        teacher_forced = centers[policy.action_token_logits(batch).argmax(-1)]
        decoded = centers[policy.predict_action_bins(batch)[:, :ACTION_DIM]]  # a chunked victim's first step
    result = {
        "model": str(args.model), "suite": args.suite, "tasks": args.tasks, "samples": len(batch["instruction"]),
        "teacher_forced_l1": [round(float(v), 4) for v in (teacher_forced - demo).abs().mean(0)],
        "decoded_l1": [round(float(v), 4) for v in (decoded - demo).abs().mean(0)],
        "demo_std": [round(float(v), 4) for v in demo.std(0)],
    }
    print(json.dumps(result, indent=1))
    if args.out is not None:
        write_json(args.out, result)


if __name__ == "__main__":
    main()

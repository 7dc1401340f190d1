"""Which inputs trained victims act on: `edpa.evaluation.input_reliance` for saved models, on demo frames.

For each model directory: the mean change of the first predicted action (normalised units) when one input
(a camera, all cameras, proprio) is permuted across 256 demo frames, beside the model's own error to the demo
actions. A camera attack can only move a policy whose camera entries are well above 0. Prints a table,
writes JSON.

    python benchmarks/input_reliance.py --demos data/demos --suite spatial --tasks 0 1 2 \\
        --models models/victims/openvla-spatial models/victims/openvla_oft-spatial --out reliance.json
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import torch

from edpa.data import DemoDataset, demo_files
from edpa.evaluation import input_reliance
from edpa.io import write_json
from edpa.models import load_policy


def add_probe_arguments(parser: argparse.ArgumentParser) -> None:
    """The demo frames an offline probe reads (a fixed, seeded sample), its thread count and JSON output."""
    parser.add_argument("--demos", type=Path, default=Path("data/demos"))
    parser.add_argument("--suite", default="spatial")
    parser.add_argument("--tasks", nargs="+", type=int, default=[0, 1, 2])
    parser.add_argument("--samples", type=int, default=256)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--threads", type=int, default=2)
    parser.add_argument("--out", type=Path, default=None)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--models", nargs="+", required=True, type=Path)
    add_probe_arguments(parser)
    args = parser.parse_args()
    torch.set_num_threads(args.threads)
    files = demo_files(args.demos, [args.suite], args.tasks)
    rows = {}
    for directory in args.models:
        policy = load_policy(directory)
        dataset = DemoDataset(files, cameras=tuple(policy.cameras), chunk=1, image_size=policy.image_size)
        batch = dataset.probe_batch(args.samples, args.seed)
        rows[str(directory)] = {"family": policy.family, **input_reliance(policy, batch, args.seed)}
        print(directory, json.dumps(rows[str(directory)]))
    if args.out is not None:
        write_json(args.out, {"suite": args.suite, "tasks": args.tasks, "samples": args.samples, "models": rows})


if __name__ == "__main__":
    main()

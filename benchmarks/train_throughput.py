"""Training samples per second of each victim family on this machine, by torch threads and batch size.

The victims train on the CPU, so the thread count and batch size of `params.yaml` (`train.threads`,
`train.*.batch_size`) should come from a measurement; this is it. Synthetic batches of the right shapes (the
cost of a step does not depend on pixel values), AdamW, fp32. Prints a table, writes JSON.

    python benchmarks/train_throughput.py --threads 1 2 --batch-sizes 16 32 --steps 6
"""

from __future__ import annotations

import argparse
import json
import os
import time
from pathlib import Path

import numpy as np
import torch

from edpa.models import ActionStats, make_model
from edpa.numeric_env import machine_summary

INSTRUCTION = "pick up the black bowl between the plate and the ramekin and place it on the plate"


def synthetic_policy(family: str, image_size: int):
    """A fresh victim of `family` with fixed arbitrary action and proprio statistics (what training needs to run);
    seed torch's global generator before the call to fix its initial weights."""
    policy = make_model(family, {"image_size": image_size})
    rng = np.random.default_rng(0)
    policy.set_action_stats(ActionStats.from_array(rng.uniform(-1, 1, (512, 7)).astype(np.float32)),
                            ActionStats.from_array(rng.normal(size=(512, 8)).astype(np.float32), raw_dims=()))
    return policy


def synthetic_batch(policy, batch_size: int, image_size: int, generator: torch.Generator) -> dict:
    batch = {c: torch.rand(batch_size, 3, image_size, image_size, generator=generator) for c in policy.cameras}
    batch["proprio"] = torch.randn(batch_size, 8, generator=generator)
    batch["instruction"] = [INSTRUCTION] * batch_size
    batch["actions"] = torch.rand(batch_size, policy.chunk, 7, generator=generator) * 2 - 1
    batch["action_is_pad"] = torch.zeros(batch_size, policy.chunk, dtype=torch.bool)
    return batch


def samples_per_s(family: str, threads: int, batch_size: int, image_size: int, steps: int, warmup: int) -> float:
    torch.set_num_threads(threads)
    policy = synthetic_policy(family, image_size)
    optimizer = torch.optim.AdamW(policy.parameters(), lr=1e-4)
    batch = synthetic_batch(policy, batch_size, image_size, torch.Generator().manual_seed(0))
    policy.train()
    for step in range(warmup + steps):
        if step == warmup:
            start = time.perf_counter()
        loss = policy.loss(batch, augment=True)
        optimizer.zero_grad(set_to_none=True)
        loss.backward()
        optimizer.step()
    return batch_size * steps / (time.perf_counter() - start)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--families", nargs="+", default=["openvla", "openvla_oft", "pi0"])
    parser.add_argument("--threads", nargs="+", type=int, default=[1, 2])
    parser.add_argument("--batch-sizes", nargs="+", type=int, default=[32])
    parser.add_argument("--image-size", type=int, default=128)
    parser.add_argument("--steps", type=int, default=6)
    parser.add_argument("--warmup", type=int, default=2)
    parser.add_argument("--out", default="reports/benchmarks/train_throughput.json")
    args = parser.parse_args()

    rows = []
    print(f"{'family':<12} {'threads':>7} {'batch':>5} {'samples/s':>10}")
    for family in args.families:
        for threads in args.threads:
            for batch_size in args.batch_sizes:
                rate = samples_per_s(family, threads, batch_size, args.image_size, args.steps, args.warmup)
                rows.append({"family": family, "threads": threads, "batch_size": batch_size, "samples_per_s": rate})
                print(f"{family:<12} {threads:>7} {batch_size:>5} {rate:>10.1f}", flush=True)
    result = {"machine": machine_summary(), "torch": torch.__version__,
              "image_size": args.image_size, "steps_timed": args.steps, "load_average_after": os.getloadavg(),
              "rows": rows}
    Path(args.out).parent.mkdir(parents=True, exist_ok=True)
    Path(args.out).write_text(json.dumps(result, indent=2) + "\n")
    print(f"load average after: {os.getloadavg()[0]:.1f}; wrote {args.out}")


if __name__ == "__main__":
    main()

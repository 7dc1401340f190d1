"""EDPA attack throughput on a default-config victim: iterations per second, achieved FLOP/s, reuse gain.

For each number of inner steps K it measures

- EDPA iterations per second at the given batch size (``edpa.attacks.EDPA.generate``, frames from a
  pre-drawn pool, so data loading is not timed);
- the FLOPs of one iteration (one no-grad clean encoding + K adversarial forward+backward passes), counted
  with ``torch.utils.flop_counter.FlopCounterMode`` (matmuls, convolutions, attention; element-wise ops are
  not counted), hence the achieved FLOP/s, against a measured fp32 square-matmul peak of this machine at
  the same thread count;
- a naive implementation that re-encodes the clean frames and the instruction (with autograd on) at every
  inner step, and the speed ratio EDPA / naive (best of interleaved repeats, since the machine is
  shared), next to the noise-free ratio of their FLOP counts.

Prints a table and writes JSON.

    python benchmarks/attack_throughput.py --family openvla --inner-steps 1,4 --iterations 10
    python benchmarks/attack_throughput.py reports/benchmarks/attack_throughput.json --threads 1
"""

from __future__ import annotations

import argparse
import json
import platform
import sys
import time
from pathlib import Path

import torch
import yaml

from edpa.attacks.edpa import EDPA, EDPAObjective, sign_ascent_step
from edpa.attacks.patch import apply_patch, patch_side, random_top_left

DEFAULT_OUTPUT = Path("reports/benchmarks/attack_throughput.json")


def build_victim(family: str, overrides: dict, device: torch.device):
    try:
        from edpa.models import make_model
    except ImportError as error:
        sys.exit(f"edpa.models.make_model is not available yet ({error}); this benchmark needs a victim family.")
    return make_model(family, overrides or None).to(device).eval()


def frame_pool(model, batch_size: int, count: int, seed: int):
    g = torch.Generator().manual_seed(seed)
    frames = {c: torch.rand(count, 3, model.image_size, model.image_size, generator=g) for c in model.cameras}
    instructions = ["pick up the black bowl between the plate and the ramekin and place it on the plate",
                    "open the top drawer and put the bowl inside", "push the plate to the front of the stove"]

    def sample(generator):
        index = torch.randint(0, count, (batch_size,), generator=generator)
        out = {c: frames[c][index] for c in model.cameras}
        out["instruction"] = [instructions[i % len(instructions)] for i in index.tolist()]
        return out

    return sample


def _sync(device: torch.device) -> None:
    if device.type == "cuda":
        torch.cuda.synchronize(device)


def time_edpa(model, sample, cameras, batch_size, inner_steps, warmup, iterations, device) -> float:
    stamps = []

    def timed(generator):
        _sync(device)
        stamps.append(time.perf_counter())
        return sample(generator)

    attack = EDPA(model.embed_images, model.embed_text, iterations=warmup + iterations, inner_steps=inner_steps,
                  batch_size=batch_size, device=device, progress=False)
    attack.generate(timed, cameras)
    _sync(device)
    stamps.append(time.perf_counter())
    return iterations / (stamps[-1] - stamps[warmup])


def naive_iteration(model, batch, patches, objectives, cameras, inner_steps, generator, device) -> None:
    """What EDPA avoids: E_v(v) and E_t(t) recomputed, with autograd on, at every inner step."""
    for camera in cameras:
        images = batch[camera].to(device)
        patch = patches[camera]
        for _ in range(inner_steps):
            text, mask = model.embed_text(batch["instruction"])
            clean = model.embed_images(images)
            delta = patch.detach().requires_grad_(True)
            corners = random_top_left(images.shape[0], images.shape[2:], patch.shape[1:], generator, device=device)
            adv = model.embed_images(apply_patch(images, delta, corners, check=False))
            value, _ = objectives[camera](clean.float(), adv.float(), text.float(), mask)
            (grad,) = torch.autograd.grad(value, delta)
            patch = sign_ascent_step(delta, grad, 2 / 255)
        patches[camera] = patch


def time_naive(model, sample, cameras, inner_steps, warmup, iterations, device) -> float:
    generator = torch.Generator().manual_seed(0)
    patches = {}
    for camera in cameras:
        side = patch_side(model.image_size, model.image_size)
        patches[camera] = torch.rand(3, side, side, generator=generator).to(device)
    objectives = {camera: EDPAObjective() for camera in cameras}
    for i in range(warmup + iterations):
        if i == warmup:
            _sync(device)
            start = time.perf_counter()
        naive_iteration(model, sample(generator), patches, objectives, cameras, inner_steps, generator, device)
    _sync(device)
    return iterations / (time.perf_counter() - start)


def count_iteration_flops(model, sample, cameras, inner_steps, device) -> tuple[int, int]:
    """FLOPs of one iteration, (EDPA, naive). EDPA, per camera: one no-grad clean pass + K adversarial
    forward+backward passes; naive: K x (clean pass with autograd on + adversarial forward+backward)."""
    from torch.utils.flop_counter import FlopCounterMode

    def counted(fn) -> int:
        counter = FlopCounterMode(display=False)
        with counter:
            fn()
        return counter.get_total_flops()

    generator = torch.Generator().manual_seed(0)
    batch = sample(generator)
    edpa_total = naive_total = 0
    for camera in cameras:
        images = batch[camera].to(device)
        side = patch_side(images.shape[2], images.shape[3])
        delta = torch.rand(3, side, side, generator=generator).to(device).requires_grad_(True)
        corners = random_top_left(images.shape[0], images.shape[2:], (side, side), generator, device=device)
        with torch.no_grad():
            text, mask = model.embed_text(batch["instruction"])
            clean = model.embed_images(images)

        def clean_pass():
            with torch.no_grad():
                model.embed_images(images)

        def adversarial_step():
            adv = model.embed_images(apply_patch(images, delta, corners, check=False))
            value, _ = EDPAObjective()(clean.float(), adv.float(), text.float(), mask)
            torch.autograd.grad(value, delta)

        clean_flops, step_flops = counted(clean_pass), counted(adversarial_step)
        edpa_total += clean_flops + inner_steps * step_flops
        naive_total += inner_steps * (clean_flops + step_flops)
    return edpa_total, naive_total


def matmul_peak(size: int, device: torch.device, repeats: int = 5) -> float:
    g = torch.Generator().manual_seed(0)
    a = torch.randn(size, size, generator=g).to(device)
    b = torch.randn(size, size, generator=g).to(device)
    a @ b
    best = float("inf")
    for _ in range(repeats):
        _sync(device)
        start = time.perf_counter()
        a @ b
        _sync(device)
        best = min(best, time.perf_counter() - start)
    return 2 * size**3 / best


def parse_overrides(items: list[str]) -> dict:
    overrides = {}
    for item in items:
        if "=" not in item:
            sys.exit(f"--config expects key=value, got {item!r}")
        key, value = item.split("=", 1)
        overrides[key] = yaml.safe_load(value)
    return overrides


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("output", nargs="?", type=Path, default=DEFAULT_OUTPUT, help="JSON path")
    parser.add_argument("--family", default="openvla")
    parser.add_argument("--config", nargs="*", default=[], metavar="KEY=VALUE", help="victim config overrides")
    parser.add_argument("--batch-size", type=int, default=16)
    parser.add_argument("--inner-steps", default="1,4", help="comma-separated K values")
    parser.add_argument("--iterations", type=int, default=10, help="timed iterations per measurement")
    parser.add_argument("--warmup", type=int, default=2)
    parser.add_argument("--repeats", type=int, default=3, help="interleaved repeats; the best rate is reported")
    parser.add_argument("--threads", type=int, default=1)
    parser.add_argument("--device", default="cpu")
    parser.add_argument("--matmul-size", type=int, default=1024)
    args = parser.parse_args(argv)

    torch.set_num_threads(args.threads)
    device = torch.device(args.device)
    overrides = parse_overrides(args.config)
    model = build_victim(args.family, overrides, device)
    cameras = tuple(model.cameras)
    sample = frame_pool(model, args.batch_size, count=4 * args.batch_size, seed=0)
    peak = max(matmul_peak(args.matmul_size, device) for _ in range(args.repeats))

    rows = []
    for inner in [int(k) for k in args.inner_steps.split(",")]:
        edpa_rates, naive_rates = [], []
        for _ in range(args.repeats):  # interleaved, so drifting load on a shared machine hits both alike
            edpa_rates.append(time_edpa(model, sample, cameras, args.batch_size, inner, args.warmup,
                                        args.iterations, device))
            naive_rates.append(time_naive(model, sample, cameras, inner, args.warmup, args.iterations, device))
        edpa_rate, naive_rate = max(edpa_rates), max(naive_rates)  # best of N: least disturbed run
        flops, naive_flops = count_iteration_flops(model, sample, cameras, inner, device)
        rows.append({
            "inner_steps": inner,
            "edpa_iterations_per_s": edpa_rate,
            "naive_iterations_per_s": naive_rate,
            "edpa_iterations_per_s_all": edpa_rates,
            "naive_iterations_per_s_all": naive_rates,
            "speedup_vs_naive": edpa_rate / naive_rate,
            "flops_per_iteration": flops,
            "naive_flops_per_iteration": naive_flops,
            "flop_ratio_naive_over_edpa": naive_flops / flops,
            "achieved_flops_per_s": flops * edpa_rate,
            "fraction_of_matmul_peak": flops * edpa_rate / peak,
        })

    report = {
        "family": args.family,
        "config_overrides": overrides,
        "image_size": model.image_size,
        "cameras": list(cameras),
        "batch_size": args.batch_size,
        "iterations_timed": args.iterations,
        "repeats": args.repeats,
        "threads": args.threads,
        "device": str(device),
        "cpu": platform.processor() or platform.machine(),
        "torch": torch.__version__,
        "matmul_peak_flops_per_s": peak,
        "matmul_size": args.matmul_size,
        "results": rows,
    }
    args.output.parent.mkdir(parents=True, exist_ok=True)
    tmp = args.output.with_name(f".{args.output.name}.tmp")
    tmp.write_text(json.dumps(report, indent=2) + "\n")
    tmp.replace(args.output)

    print(f"{args.family} ({model.image_size}px, cameras {','.join(cameras)}), batch {args.batch_size}, "
          f"{args.threads} thread(s), {device}; fp32 matmul peak {peak / 1e9:.1f} GFLOP/s (n={args.matmul_size})")
    print(f"{'K':>3} {'EDPA it/s':>10} {'naive it/s':>11} {'speedup':>8} {'FLOP ratio':>10} {'GFLOP/it':>9} "
          f"{'GFLOP/s':>8} {'% peak':>7}")
    for r in rows:
        print(f"{r['inner_steps']:>3} {r['edpa_iterations_per_s']:>10.3f} {r['naive_iterations_per_s']:>11.3f} "
              f"{r['speedup_vs_naive']:>8.2f} {r['flop_ratio_naive_over_edpa']:>10.2f} "
              f"{r['flops_per_iteration'] / 1e9:>9.2f} {r['achieved_flops_per_s'] / 1e9:>8.2f} "
              f"{100 * r['fraction_of_matmul_peak']:>6.1f}%")
    print("best of", args.repeats, "interleaved repeats; FLOP ratio = naive / EDPA FLOPs per iteration (noise-free)")
    print(f"wrote {args.output}")


if __name__ == "__main__":
    main()

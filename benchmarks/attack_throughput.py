"""EDPA attack throughput on each family's default victim: iterations per second, cost vs naive, % of peak.

For every family (``make_model(family)``), thread count and number of inner steps K it measures, at the
given batch size, with frames drawn from a pre-built uint8 ``FramePool`` (data loading is not timed):

- EDPA iterations per second as the attack stage should run it: ``EDPA.generate(pool,
  clean_cache="prefill")`` (clean embeddings computed once per pool frame, before the first iteration;
  that one-off cost is reported as ``prefill_s``) with the default options (encoder parameters frozen,
  native convolution input-gradient kernel);
- ``edpa_no_cache``: the same without the cache (one no-grad clean pass per minibatch);
- a naive implementation that re-encodes the clean frames and the instruction (with autograd on) at every
  inner step; the cost ratio EDPA / naive (seconds per iteration) against the target ``<= 0.6``;
- with ``--ablate``, EDPA with each option reverted (``conv_backward="onednn"``, ``freeze_parameters=False``)
  and with all of them reverted and no cache (the implementation before these optimisations);
- the FLOPs of one EDPA iteration, counted with ``torch.utils.flop_counter.FlopCounterMode`` around real
  ``generate`` calls (matmuls, convolutions, attention, including their backward; element-wise ops are not
  counted), hence the achieved FLOP/s of the encoder forward+backward, against a square fp32 matmul peak
  measured at the same thread count, between the timed runs: target ``>= 40 %``;
- the compute-op bound: every FLOP-counted op of one EDPA iteration (its matmuls, convolutions and attention,
  forward and backward) recorded with its real arguments and replayed alone, back to back, at the same shapes.
  Their summed FLOPs over their summed best times is the FLOP/s the iteration would reach with every other op
  and all framework overhead removed: an upper bound on the achieved fraction of peak at this victim size.

Rates are the best of interleaved repeats (the machine is shared); the load average is recorded. With one
thread, every rate is also given by the thread's CPU time, which leaves out time other processes held the
core (on a loaded machine, wall-clock ratios swing by tens of percent; CPU-time ones much less).

    python benchmarks/attack_throughput.py                       # all families, 1 thread, K = 1
    python benchmarks/attack_throughput.py out.json --families openvla --threads 1,2 --inner-steps 1,4 --ablate
"""

from __future__ import annotations

import argparse
import contextlib
import json
import os
import sys
import time
from pathlib import Path

import torch
import yaml

from edpa.attacks.edpa import EDPA, EDPAObjective, _conv_backward_backend, sign_ascent_step
from edpa.attacks.patch import apply_patch, patch_side, random_top_left
from edpa.attacks.pool import FramePool
from edpa.numeric_env import machine_summary

DEFAULT_OUTPUT = Path("reports/benchmarks/attack_throughput.json")
FAMILIES = ("openvla", "openvla_oft", "pi0")
TARGET_COST_RATIO = 0.6  # issue 4: EDPA seconds per iteration <= 0.6 x naive
TARGET_PEAK_FRACTION = 0.4  # issue 7: encoder forward+backward >= 40 % of the fp32 matmul peak
INSTRUCTIONS = ("pick up the black bowl between the plate and the ramekin and place it on the plate",
                "open the top drawer and put the bowl inside", "push the plate to the front of the stove")

# name -> (EDPA constructor options, clean_cache mode)
VARIANTS = {
    "edpa": ({}, "prefill"),
    "edpa_no_cache": ({}, "off"),
}
ABLATIONS = {
    "edpa_onednn_conv_backward": ({"conv_backward": "onednn"}, "prefill"),
    "edpa_no_freeze": ({"freeze_parameters": False}, "prefill"),
    "edpa_before": ({"conv_backward": "onednn", "freeze_parameters": False}, "off"),
}


def build_victim(family: str, overrides: dict, device: torch.device):
    from edpa.models import make_model

    return make_model(family, overrides or None).to(device).eval()


class TimedPool(FramePool):
    """A FramePool that stamps the time of every batch draw (one per EDPA iteration): (wall, CPU)."""

    def __init__(self, images, instructions):
        super().__init__(images, instructions)
        self.stamps: list[tuple[float, float]] = []

    def sample_indices(self, generator, batch_size):
        self.stamps.append(_now())
        return super().sample_indices(generator, batch_size)


def frame_pool(model, count: int, seed: int) -> TimedPool:
    g = torch.Generator().manual_seed(seed)
    images = {c: torch.randint(0, 256, (count, 3, model.image_size, model.image_size), generator=g,
                               dtype=torch.uint8) for c in model.cameras}
    return TimedPool(images, [INSTRUCTIONS[i % len(INSTRUCTIONS)] for i in range(count)])


def _now() -> tuple[float, float]:
    # Wall time, and this thread's CPU time: with one torch thread all the work runs on the calling
    # thread, so its CPU time leaves out the time other processes held the core (a shared machine).
    return time.perf_counter(), time.thread_time()


def _durations(stamps) -> tuple[list[float], list[float]]:
    return tuple([b[i] - a[i] for a, b in zip(stamps, stamps[1:])] for i in (0, 1))


def _sync(device: torch.device) -> None:
    if device.type == "cuda":
        torch.cuda.synchronize(device)


def make_attack(model, options: dict, batch_size: int, inner_steps: int, iterations: int, device) -> EDPA:
    return EDPA(model.embed_images, model.embed_text, iterations=iterations, inner_steps=inner_steps,
                batch_size=batch_size, device=device, progress=False, **options)


def time_edpa(model, pool, variant, batch_size, inner_steps, warmup, iterations, device):
    """((wall, CPU) seconds of each timed iteration, seconds before the first iteration: the cache
    prefill)."""
    options, cache = variant
    attack = make_attack(model, options, batch_size, inner_steps, warmup + iterations, device)
    pool.stamps.clear()
    start = time.perf_counter()
    attack.generate(pool, tuple(model.cameras), clean_cache=cache)
    _sync(device)
    stamps = pool.stamps[warmup:] + [_now()]
    return _durations(stamps), pool.stamps[0][0] - start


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


def naive_state(model, cameras, device):
    generator = torch.Generator().manual_seed(0)
    side = patch_side(model.image_size, model.image_size)
    patches = {camera: torch.rand(3, side, side, generator=generator).to(device) for camera in cameras}
    return generator, patches, {camera: EDPAObjective() for camera in cameras}


def time_naive(model, pool, batch_size, inner_steps, warmup, iterations, device):
    """(wall, CPU) seconds of each timed iteration."""
    cameras = tuple(model.cameras)
    generator, patches, objectives = naive_state(model, cameras, device)
    sample = pool.sampler(batch_size)
    stamps = []
    for i in range(warmup + iterations + 1):
        if i >= warmup:
            _sync(device)
            stamps.append(_now())
        if i < warmup + iterations:
            naive_iteration(model, sample(generator), patches, objectives, cameras, inner_steps, generator, device)
    return _durations(stamps)


def _cpu_attention_flops():
    """Formulas for the CPU flash-attention ops, which FlopCounterMode's registry lacks (it knows the CUDA
    ones): the same counts as for those (QK^T and AV forward; five matmuls backward)."""
    from torch.utils.flop_counter import sdpa_backward_flop_count, sdpa_flop_count

    aten = torch.ops.aten

    def forward(query, key, value, *args, out_shape=None, **kwargs):
        return sdpa_flop_count(query, key, value)

    def backward(grad_out, query, key, value, *args, out_shape=None, **kwargs):
        return sdpa_backward_flop_count(grad_out, query, key, value)

    return {aten._scaled_dot_product_flash_attention_for_cpu: forward,
            aten._scaled_dot_product_flash_attention_for_cpu_backward: backward}


def _counted(fn) -> int:
    from torch.utils.flop_counter import FlopCounterMode

    counter = FlopCounterMode(display=False, custom_mapping=_cpu_attention_flops())
    with counter:
        fn()
    return counter.get_total_flops()


def count_flops(model, pool, variant, batch_size, inner_steps, device) -> int:
    """FLOPs of one EDPA iteration: (generate with 3 iterations − with 1) / 2, so one-off work (cache
    prefill, first-use text embedding) cancels."""
    options, cache = variant

    def run(iterations):
        attack = make_attack(model, options, batch_size, inner_steps, iterations, device)
        return lambda: attack.generate(pool, tuple(model.cameras), clean_cache=cache)

    return (_counted(run(3)) - _counted(run(1))) // 2


def count_naive_flops(model, pool, batch_size, inner_steps, device) -> int:
    cameras = tuple(model.cameras)
    generator, patches, objectives = naive_state(model, cameras, device)
    batch = pool.sampler(batch_size)(generator)
    return _counted(lambda: naive_iteration(model, batch, patches, objectives, cameras, inner_steps, generator,
                                            device))


class _OpRecorder:
    """Records (op, args, kwargs) of every aten op dispatched while ``active``, with detached copies of the
    tensor arguments (strides kept), for replay."""

    def __init__(self):
        from torch.utils._python_dispatch import TorchDispatchMode

        recorder = self
        self.active = False
        self.calls: list = []

        class Mode(TorchDispatchMode):
            def __torch_dispatch__(self, func, types, args=(), kwargs=None):
                kwargs = kwargs or {}
                if recorder.active:
                    copy = lambda v: v.detach().clone() if isinstance(v, torch.Tensor) else v  # noqa: E731
                    recorder.calls.append((func, torch.utils._pytree.tree_map(copy, args),
                                           torch.utils._pytree.tree_map(copy, kwargs)))
                return func(*args, **kwargs)

        self.mode = Mode()


def compute_op_bound(model, pool, batch_size: int, inner_steps: int, device, repeats: int = 5) -> dict:
    """Replay the FLOP-counted ops of one EDPA iteration alone (see the module docstring)."""
    recorder = _OpRecorder()
    original = pool.sample_indices

    def sample_indices(generator, size):  # record from the second minibatch draw on: iteration 2 only
        recorder.active = len(pool.stamps) >= 1
        return original(generator, size)

    pool.sample_indices = sample_indices
    try:
        pool.stamps.clear()
        with recorder.mode:
            make_attack(model, {}, batch_size, inner_steps, 2, device).generate(pool, tuple(model.cameras),
                                                                               clean_cache="prefill")
    finally:
        del pool.sample_indices
    ops = []
    for func, args, kwargs in recorder.calls:
        flops = _counted(lambda: func(*args, **kwargs))
        if flops == 0:
            continue
        # The kernel EDPA's default picks for convolution input gradients (conv_backward="native").
        backend = (_conv_backward_backend(device, "native") if func is torch.ops.aten.convolution_backward.default
                   else contextlib.nullcontext())
        with backend:
            func(*args, **kwargs)
            func(*args, **kwargs)
            wall, cpu = best_seconds(lambda: func(*args, **kwargs), device, repeats)
        ops.append((str(func), flops, wall, cpu))
    by_op: dict[str, dict] = {}
    for name, flops, wall, cpu in ops:
        entry = by_op.setdefault(name, {"calls": 0, "flops": 0, "wall_s": 0.0, "cpu_s": 0.0})
        entry["calls"] += 1
        entry["flops"] += flops
        entry["wall_s"] += wall
        entry["cpu_s"] += cpu
    return {"ops": len(ops), "flops": sum(op[1] for op in ops),
            "seconds": {"wall": sum(op[2] for op in ops), "cpu": sum(op[3] for op in ops)}, "by_op": by_op}


def best_seconds(fn, device: torch.device, repeats: int) -> tuple[float, float]:
    """Shortest (wall, CPU) seconds of one call of ``fn`` over ``repeats`` synchronised calls."""
    best = [float("inf"), float("inf")]
    for _ in range(repeats):
        _sync(device)
        start = _now()
        fn()
        _sync(device)
        end = _now()
        best = [min(best[i], end[i] - start[i]) for i in (0, 1)]
    return best[0], best[1]


def matmul_peak(size: int, device: torch.device, repeats: int = 5) -> tuple[float, float]:
    """fp32 square-matmul FLOP/s, (by wall time, by CPU time), best of ``repeats``."""
    g = torch.Generator().manual_seed(0)
    a = torch.randn(size, size, generator=g).to(device)
    b = torch.randn(size, size, generator=g).to(device)
    a @ b
    wall, cpu = best_seconds(lambda: a @ b, device, repeats)
    return 2 * size**3 / wall, 2 * size**3 / cpu


def parse_overrides(items: list[str]) -> dict:
    overrides = {}
    for item in items:
        if "=" not in item:
            sys.exit(f"--config expects key=value, got {item!r}")
        key, value = item.split("=", 1)
        overrides[key] = yaml.safe_load(value)
    return overrides


def _ints(text: str) -> list[int]:
    return [int(v) for v in text.split(",") if v.strip()]


def measure(family, model, threads, inner, args, device) -> dict:
    torch.set_num_threads(threads)
    pool = frame_pool(model, args.pool_size, seed=0)
    variants = VARIANTS | (ABLATIONS if args.ablate else {})
    runs = {name: [] for name in variants} | {"naive": []}  # per repeat: (wall, CPU) seconds per iteration
    prefill = []
    peaks = []
    load_before = os.getloadavg()
    for _ in range(args.repeats):  # interleaved, so drifting load on a shared machine hits all alike
        peaks.append(matmul_peak(args.matmul_size, device))
        for name, variant in variants.items():
            seconds, before_first = time_edpa(model, pool, variant, args.batch_size, inner, args.warmup,
                                              args.iterations, device)
            runs[name].append(seconds)
            if name == "edpa":
                prefill.append(before_first)
        runs["naive"].append(time_naive(model, pool, args.batch_size, inner, args.warmup, args.iterations,
                                        device))
    peaks.append(matmul_peak(args.matmul_size, device))
    load_after = os.getloadavg()
    flops = {name: count_flops(model, pool, variant, args.batch_size, inner, device)
             for name, variant in variants.items()}
    flops["naive"] = count_naive_flops(model, pool, args.batch_size, inner, device)
    bound = compute_op_bound(model, pool, args.batch_size, inner, device)
    row = {
        "family": family,
        "image_size": model.image_size,
        "cameras": list(model.cameras),
        "threads": threads,
        "inner_steps": inner,
        "flops_per_iteration": flops,
        "flop_ratio_edpa_over_naive": flops["edpa"] / flops["naive"],
        "edpa_prefill_s": min(prefill),
        "compute_op_bound": bound,
        "load_average_before": list(load_before),
        "load_average_after": list(load_after),
    }
    # "wall": the brief's measure. "cpu": this thread's CPU time, which on a shared machine leaves out the
    # time other processes held the core; it is the work done only with one torch thread.
    for clock, i in (("wall", 0), ("cpu", 1)):
        if clock == "cpu" and threads != 1:
            row[clock] = None
            continue
        rates = {name: [len(r[i]) / sum(r[i]) for r in values] for name, values in runs.items()}
        best = {name: max(values) for name, values in rates.items()}  # best of N: the least disturbed run
        fastest = {name: 1.0 / min(min(r[i]) for r in values) for name, values in runs.items()}
        peak = max(p[i] for p in peaks)
        cost_ratio = best["naive"] / best["edpa"]  # (s / it of EDPA) / (s / it of naive)
        achieved = flops["edpa"] * best["edpa"]
        ops_alone = bound["flops"] / bound["seconds"][clock]  # FLOP/s of the compute ops replayed alone
        row[clock] = {
            "iterations_per_s": best,
            "iterations_per_s_all": rates,
            "iterations_per_s_fastest_iteration": fastest,
            "cost_ratio_edpa_over_naive": cost_ratio,
            "cost_ratio_no_cache_over_naive": best["naive"] / best["edpa_no_cache"],
            "cost_ratio_fastest_iterations": fastest["naive"] / fastest["edpa"],
            "matmul_peak_flops_per_s": peak,
            "matmul_peak_all": [p[i] for p in peaks],
            "achieved_flops_per_s": achieved,
            "fraction_of_matmul_peak": achieved / peak,
            "compute_ops_alone_flops_per_s": ops_alone,
            "compute_ops_alone_fraction_of_peak": ops_alone / peak,
            "compute_ops_share_of_iteration_time": bound["seconds"][clock] * best["edpa"],
            "meets_cost_target": cost_ratio <= TARGET_COST_RATIO,
            "meets_peak_target": achieved / peak >= TARGET_PEAK_FRACTION,
        }
    return row


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("output", nargs="?", type=Path, default=DEFAULT_OUTPUT, help="JSON path")
    parser.add_argument("--families", default=",".join(FAMILIES), help="comma-separated victim families")
    parser.add_argument("--config", nargs="*", default=[], metavar="KEY=VALUE", help="victim config overrides")
    parser.add_argument("--batch-size", type=int, default=16)
    parser.add_argument("--pool-size", type=int, default=64, help="frames in the pool (default 4 x batch 16)")
    parser.add_argument("--inner-steps", default="1", help="comma-separated K values")
    parser.add_argument("--threads", default="1", help="comma-separated torch thread counts")
    parser.add_argument("--iterations", type=int, default=10, help="timed iterations per measurement")
    parser.add_argument("--warmup", type=int, default=2)
    parser.add_argument("--repeats", type=int, default=3, help="interleaved repeats; the best rate is reported")
    parser.add_argument("--ablate", action="store_true", help="also time EDPA with each optimisation reverted")
    parser.add_argument("--device", default="cpu")
    parser.add_argument("--matmul-size", type=int, default=1024)
    args = parser.parse_args(argv)

    device = torch.device(args.device)
    overrides = parse_overrides(args.config)
    rows = []
    for family in [f for f in args.families.split(",") if f]:
        model = build_victim(family, overrides, device)
        for threads in _ints(args.threads):
            for inner in _ints(args.inner_steps):
                rows.append(measure(family, model, threads, inner, args, device))

    report = {
        "config_overrides": overrides,
        "batch_size": args.batch_size,
        "pool_size": args.pool_size,
        "iterations_timed": args.iterations,
        "warmup": args.warmup,
        "repeats": args.repeats,
        "device": str(device),
        "machine": machine_summary(),
        "torch": torch.__version__,
        "matmul_size": args.matmul_size,
        "targets": {"cost_ratio_edpa_over_naive_max": TARGET_COST_RATIO,
                    "fraction_of_matmul_peak_min": TARGET_PEAK_FRACTION},
        "results": rows,
    }
    args.output.parent.mkdir(parents=True, exist_ok=True)
    tmp = args.output.with_name(f".{args.output.name}.tmp")
    tmp.write_text(json.dumps(report, indent=2) + "\n")
    tmp.replace(args.output)

    print(f"batch {args.batch_size}, pool {args.pool_size} frames, {device}, torch {torch.__version__}; best of "
          f"{args.repeats} interleaved repeats of {args.iterations} iterations")
    print(f"targets: EDPA cost <= {TARGET_COST_RATIO:.2f} x naive; encoder fwd+bwd >= "
          f"{100 * TARGET_PEAK_FRACTION:.0f} % of the fp32 matmul peak at the same thread count")
    header = (f"{'family':<12}{'clock':>6}{'thr':>4}{'K':>3}{'EDPA it/s':>10}{'no-cache':>9}{'naive':>8}"
              f"{'cost ratio':>11}{'':>6}{'(fastest)':>10}{'GFLOP/it':>9}{'GFLOP/s':>8}{'peak':>7}{'% peak':>7}"
              f"{'':>6}{'bound':>7}{'ops %t':>7}{'load':>6}")
    print(header)
    for clock in ("wall", "cpu"):
        for r in rows:
            m = r[clock]
            if m is None:
                continue
            ips = m["iterations_per_s"]
            print(f"{r['family']:<12}{clock:>6}{r['threads']:>4}{r['inner_steps']:>3}{ips['edpa']:>10.3f}"
                  f"{ips['edpa_no_cache']:>9.3f}{ips['naive']:>8.3f}{m['cost_ratio_edpa_over_naive']:>11.3f}"
                  f"{'  ok' if m['meets_cost_target'] else '  MISS':>6}{m['cost_ratio_fastest_iterations']:>10.3f}"
                  f"{r['flops_per_iteration']['edpa'] / 1e9:>9.2f}{m['achieved_flops_per_s'] / 1e9:>8.2f}"
                  f"{m['matmul_peak_flops_per_s'] / 1e9:>7.1f}{100 * m['fraction_of_matmul_peak']:>6.1f}%"
                  f"{'  ok' if m['meets_peak_target'] else '  MISS':>6}"
                  f"{100 * m['compute_ops_alone_fraction_of_peak']:>6.1f}%"
                  f"{100 * m['compute_ops_share_of_iteration_time']:>6.0f}%"
                  f"{max(r['load_average_before'][0], r['load_average_after'][0]):>6.2f}")
    if args.ablate:
        for clock in ("wall", "cpu"):
            print(f"ablation, {clock} clock (it/s, best of repeats): " + "; ".join(
                f"{r['family']} t{r['threads']} K{r['inner_steps']}: "
                + ", ".join(f"{k}={v:.3f}" for k, v in r[clock]["iterations_per_s"].items())
                for r in rows if r[clock] is not None))
    print("cost ratio = EDPA s/it / naive s/it of the best runs ((fastest): of the fastest single iterations); "
          "peak = measured fp32 square matmul GFLOP/s; clock cpu = this thread's CPU time (1 thread only); "
          "bound = % of peak reached by the iteration's FLOP-counted ops replayed alone at their shapes (an upper "
          "bound at this size); ops %t = their share of the iteration's time; "
          "load = 1-min load average (max of before/after)")
    print(f"wrote {args.output}")


if __name__ == "__main__":
    main()

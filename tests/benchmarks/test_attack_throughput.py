"""benchmarks/attack_throughput.py: the compute-op bound replays exactly one EDPA iteration's counted ops."""

import sys
from pathlib import Path

import pytest
import torch

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "benchmarks"))
import attack_throughput as bench  # noqa: E402


@pytest.mark.parametrize("family", ["openvla", "openvla_oft"])
def test_compute_op_bound_records_one_iteration(family):
    torch.manual_seed(0)
    device = torch.device("cpu")
    model = bench.build_victim(family, {"image_size": 32}, device)
    frames = bench.frame_pool(model, count=8, seed=0)
    # One instruction for every frame: the text length, hence the alignment loss's FLOPs, is then the same in
    # every iteration (with mixed lengths it follows the minibatch drawn).
    pool = bench.TimedPool(frames.images, [bench.INSTRUCTIONS[0]] * 8)
    bound = bench.compute_op_bound(model, pool, batch_size=4, inner_steps=1, device=device, repeats=1)
    per_iteration = bench.count_flops(model, pool, bench.VARIANTS["edpa"], 4, 1, device)
    # The replayed ops are those of the second iteration only: not the cache prefill, not the first iteration.
    assert bound["flops"] == per_iteration > 0
    assert sum(op["flops"] for op in bound["by_op"].values()) == bound["flops"]
    assert any("mm" in name for name in bound["by_op"])
    assert bound["seconds"]["wall"] > 0 and bound["seconds"]["cpu"] > 0
    # The pool's own sampler is back in place afterwards.
    assert "sample_indices" not in vars(pool)

"""edpa.io: atomic, reproducible file writers."""

import hashlib
import subprocess
import sys

import torch
from safetensors import safe_open

from edpa.io import write_safetensors

WRITE = """
import sys, torch
from edpa.io import write_safetensors
write_safetensors(sys.argv[1], {"agentview": torch.arange(12.0).reshape(3, 2, 2), "wrist": torch.ones(3, 2, 2)},
                  {k: str(i) for i, k in enumerate(["method", "family", "suite", "seed", "alpha1", "cameras", "tau"])})
"""


def test_safetensors_files_are_byte_identical_across_processes(tmp_path):
    # safetensors orders metadata by a per-process random hash; two processes are needed to see it.
    digests = set()
    for index in range(3):
        path = tmp_path / f"patch{index}.safetensors"
        subprocess.run([sys.executable, "-c", WRITE, str(path)], check=True, timeout=120)
        digests.add(hashlib.md5(path.read_bytes()).hexdigest())
    assert len(digests) == 1, digests


def test_safetensors_round_trip(tmp_path):
    path = tmp_path / "x.safetensors"
    tensors = {"b": torch.rand(2, 3), "a": torch.zeros(4, dtype=torch.int64)}
    write_safetensors(path, tensors, {"z": "1", "a": "two"})
    with safe_open(str(path), "pt") as f:
        assert f.metadata() == {"a": "two", "z": "1"}
        assert sorted(f.keys()) == ["a", "b"]
        for key, value in tensors.items():
            assert torch.equal(f.get_tensor(key), value)
    write_safetensors(path, {"t": torch.ones(1)})  # no metadata
    with safe_open(str(path), "pt") as f:
        assert torch.equal(f.get_tensor("t"), torch.ones(1))
    assert [p.name for p in tmp_path.iterdir()] == ["x.safetensors"]  # no temp file left behind

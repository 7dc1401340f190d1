"""benchmarks/determinism_fingerprint.py: what it hashes changes with the numeric backend, and the comparison
names every fingerprint that differs."""

import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "benchmarks"))
import determinism_fingerprint as bench


def test_compare_names_each_differing_fingerprint_and_nothing_else():
    mine = {"demo": {"states": "a", "agentview": "b"}, "training": {"openvla": "c", "pi0": "d"}}
    theirs = {"demo": {"states": "a", "agentview": "x"}, "training": {"openvla": "c"}}
    assert bench.compare(mine, mine) == []
    assert bench.compare(mine, theirs) == ["demo.agentview: b here, x there", "training.pi0: d here, None there"]


def test_digest_sees_one_ulp_and_the_byte_order_of_several_arrays():
    a = np.linspace(0, 1, 7)
    b = a.copy()
    b[3] = np.nextafter(b[3], 2.0)
    assert bench.digest(a) == bench.digest(a.copy()) != bench.digest(b)
    assert bench.digest(a, b) != bench.digest(b, a)


def test_training_fingerprint_is_repeatable_in_one_process():
    assert bench.training_fingerprint("openvla", steps=1, image_size=32) == \
        bench.training_fingerprint("openvla", steps=1, image_size=32)


def test_backends_name_the_dispatchers_that_decide_results(monkeypatch):
    monkeypatch.setenv("MKL_CBWR", "AVX2")
    found = bench.backends()
    assert found["torch_cpu_capability"] and found["versions"]["torch"].startswith("2.13")
    assert found["dispatch_variables"]["MKL_CBWR"] == "AVX2"
    if Path("/proc/cpuinfo").exists():  # the CPU model (llvmpipe's code depends on it)
        assert {"vendor", "family", "model"} <= set(found["cpu"])

import os
import subprocess
import sys
from pathlib import Path

import pytest

from edpa import numeric_env

ROOT = Path(__file__).resolve().parents[1]


def _run(code: str, **env_changes: str | None) -> str:
    env = {k: v for k, v in os.environ.items() if k != "OPENBLAS_CORETYPE"}
    env.update({k: v for k, v in env_changes.items() if v is not None})
    env["PYTHONPATH"] = os.pathsep.join([str(ROOT / "stages"), str(ROOT / "benchmarks")])
    return subprocess.run([sys.executable, "-c", code], env=env, check=True, capture_output=True,
                          text=True).stdout.strip()


_CORE = ("import _stage_server, os, numpy; from determinism_fingerprint import openblas_core; "
         "print(os.environ.get('OPENBLAS_CORETYPE'), openblas_core())")


@pytest.mark.skipif(not {"avx2", "fma"} <= numeric_env.cpu_flags(), reason="CPU without AVX2/FMA: nothing pinned")
def test_a_stage_runs_openblas_on_the_pinned_kernels_when_the_machine_sets_none():
    assert _run(_CORE) == f"{numeric_env.OPENBLAS_KERNEL} {numeric_env.OPENBLAS_KERNEL}"


def test_an_explicit_choice_is_kept():
    assert _run(_CORE, OPENBLAS_CORETYPE="Prescott").split()[0] == "Prescott"


def test_pinning_after_numpy_loaded_is_an_error(monkeypatch):
    monkeypatch.delenv("OPENBLAS_CORETYPE", raising=False)
    monkeypatch.setattr(numeric_env, "cpu_flags", lambda: {"avx2", "fma"})
    import numpy  # noqa: F401  (already loaded by the test session; the point is that it is)

    with pytest.raises(RuntimeError, match="after numpy was imported"):
        numeric_env.pin_openblas_kernel()


def test_a_cpu_without_avx2_keeps_openblas_own_choice(monkeypatch):
    monkeypatch.delenv("OPENBLAS_CORETYPE", raising=False)
    monkeypatch.setattr(numeric_env, "cpu_flags", lambda: {"sse4_2"})
    assert numeric_env.pin_openblas_kernel() is None
    assert "OPENBLAS_CORETYPE" not in os.environ


def test_the_machine_summary_names_the_cpu_model_and_cores(monkeypatch):
    monkeypatch.setattr(numeric_env, "cpu_info", lambda: {"vendor_id": "AuthenticAMD", "cpu family": "26",
                                                          "model": "2", "model name": "AMD EPYC", "flags": "avx2"})
    monkeypatch.setattr(os, "cpu_count", lambda: 2)
    assert numeric_env.machine_summary() == "AMD EPYC (AuthenticAMD family 26 model 2), 2 cores"


def test_without_cpuinfo_the_machine_summary_falls_back_to_the_architecture(monkeypatch):
    monkeypatch.setattr(numeric_env, "cpu_info", lambda: {})
    assert numeric_env.machine_summary().endswith(f", {os.cpu_count()} cores")
    assert numeric_env.cpu_model() == {}

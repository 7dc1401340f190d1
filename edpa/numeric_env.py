"""Pin the one numeric backend choice that changes LIBERO's physics across machines.

numpy's bundled OpenBLAS picks its kernels for the CPU when numpy is imported, and robosuite's operational-space
controller runs numpy linear algebra every control step. On AVX-512 CPUs OpenBLAS picks its SkylakeX kernels,
which round differently from the AVX2 (Haswell) ones and change trajectories and frame counts: measured on a
Zen 4 EPYC (`OPENBLAS_CORETYPE=SkylakeX`: `collect@spatial` 5,883 frames against `dvc.lock`'s 5,887, session 52),
on a Cascade Lake Xeon (its default SkylakeX: other demo states and actions; with Haswell, the same states and
actions as the EPYC, session 54) and on a Zen 5 EPYC (default SkylakeX, session 55). The machines `dvc.lock` was
recorded on ran with `OPENBLAS_CORETYPE=Haswell` set by their image. Stdlib only: it must run before numpy loads.
"""

from __future__ import annotations

import os
import sys

OPENBLAS_KERNEL = "Haswell"
# OpenBLAS's Haswell kernels use these instructions; a CPU without them keeps OpenBLAS's own choice.
_REQUIRED_CPU_FLAGS = ("avx2", "fma")


def cpu_info() -> dict[str, str]:
    """The first processor's fields in /proc/cpuinfo (`vendor_id`, `cpu family`, `model`, `flags`, ...); empty where
    the file is missing (not Linux)."""
    try:
        with open("/proc/cpuinfo") as cpuinfo:
            first_processor = cpuinfo.read().split("\n\n", 1)[0]
    except OSError:
        return {}
    fields = (line.partition(":") for line in first_processor.splitlines())
    return {key.strip(): value.strip() for key, _, value in fields}


def cpu_flags() -> set[str]:
    return set(cpu_info().get("flags", "").split())


def cpu_model() -> dict[str, str]:
    """The first processor's vendor, family, model and name: what decides OpenBLAS's and llvmpipe's kernels, so
    what a benchmark or a fingerprint must name (two "AMD EPYC" VMs of different families differ in both)."""
    fields = {"vendor_id": "vendor", "cpu family": "family", "model": "model", "model name": "name"}
    return {short: value for key, value in cpu_info().items() if (short := fields.get(key))}


def machine_summary() -> str:
    """One line naming this machine's CPU and core count, e.g. "AMD EPYC (AuthenticAMD family 26 model 2), 2
    cores", for benchmark records; the architecture alone where /proc/cpuinfo is missing."""
    import platform

    model = cpu_model()
    if model:
        cpu = f"{model.get('name', '?')} ({model.get('vendor', '?')} family {model.get('family', '?')} model " \
              f"{model.get('model', '?')})"
    else:
        cpu = platform.processor() or platform.machine()
    return f"{cpu}, {os.cpu_count()} cores"


def pin_openblas_kernel() -> str | None:
    """Set `OPENBLAS_CORETYPE` to the kernels `dvc.lock` was recorded with, unless the caller set it already
    or the CPU cannot run them. Returns the value in effect (None: OpenBLAS chooses). Call it before anything
    imports numpy; afterwards it would have no effect, so that is an error."""
    if "OPENBLAS_CORETYPE" not in os.environ and set(_REQUIRED_CPU_FLAGS) <= cpu_flags():
        if "numpy" in sys.modules:
            raise RuntimeError("pin_openblas_kernel() called after numpy was imported: OpenBLAS has already "
                               "picked its kernels; call it first")
        os.environ["OPENBLAS_CORETYPE"] = OPENBLAS_KERNEL
    return os.environ.get("OPENBLAS_CORETYPE")

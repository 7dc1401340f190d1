"""Does this machine compute what another one did, bit for bit? Fingerprints of one demonstration and of a few
training steps, with the numeric backends that decide them.

`dvc.lock`'s hashes carry over only to machines whose numeric backends compute alike. Measured in session 52
(`reports/runs/2026-12-25-openvla-long-transfer/summary.md`), each of these changes results on one machine:
OpenBLAS's kernel (numpy's linear algebra in robosuite's controller, hence the physics: an AVX-512 kernel changed
a demo's trajectory and the suite's frame counts), and torch's ATen CPU kernels, MKL and oneDNN (each changed the
weights after four training steps). A fresh machine can be checked against a recorded fingerprint in about a
minute, instead of after a 47-minute demo collection:

    python benchmarks/determinism_fingerprint.py --out reports/benchmarks/determinism_<label>.json
    python benchmarks/determinism_fingerprint.py --compare reports/benchmarks/determinism_<label>.json

The demo is the one `collect@spatial` writes first (task 0, attempt 0, the default params): states and actions
hash the physics, the frames the renderer. The training steps use synthetic batches (benchmarks/train_throughput.py).
"""

from __future__ import annotations

import argparse
import ctypes
import glob
import hashlib
import json
import os
import subprocess
import sys
from importlib.metadata import version
from pathlib import Path

os.environ.setdefault("MUJOCO_GL", "egl")
os.environ.setdefault("PYOPENGL_PLATFORM", "egl")

from edpa.numeric_env import cpu_flags, cpu_model, pin_openblas_kernel

pin_openblas_kernel()  # as every stage does, before numpy loads

import numpy as np
import torch

ROOT = Path(__file__).resolve().parents[1]
sys.path[:0] = [str(ROOT / "stages"), str(ROOT / "benchmarks")]

# Variables that select a numeric code path: a fingerprint is only comparable with the same ones set.
DISPATCH_VARIABLES = ("OPENBLAS_CORETYPE", "NPY_DISABLE_CPU_FEATURES", "ATEN_CPU_CAPABILITY", "MKL_CBWR",
                      "ONEDNN_MAX_CPU_ISA", "GALLIUM_OVERRIDE_CPU_CAPS", "LP_NATIVE_VECTOR_WIDTH")


def digest(*arrays) -> str:
    h = hashlib.md5()
    for array in arrays:
        h.update(np.ascontiguousarray(array).tobytes())
    return h.hexdigest()


def openblas_core() -> str | None:
    """The kernel family numpy's bundled OpenBLAS picked for this CPU (it decides at load time)."""
    import numpy

    for library in glob.glob(str(Path(numpy.__file__).parent.parent / "numpy.libs" / "*openblas*")):
        lib = ctypes.CDLL(library)
        for name in ("scipy_openblas_get_corename64_", "scipy_openblas_get_corename", "openblas_get_corename"):
            function = getattr(lib, name, None)
            if function is not None:
                function.restype = ctypes.c_char_p
                return function().decode()
    return None


def debian_version(package: str) -> str | None:
    try:
        out = subprocess.run(["dpkg-query", "-W", "-f=${Version}", package], capture_output=True, text=True,
                             timeout=30, check=False)
    except OSError:
        return None
    return out.stdout.strip() or None


def backends() -> dict:
    from numpy._core._multiarray_umath import __cpu_features__

    flags = cpu_flags()
    config = torch.__config__.show()
    return {
        # llvmpipe compiles its shaders for the host CPU model: at equal Mesa, a Cascade Lake Xeon renders agentview
        # other bytes than a Zen 4 or Zen 5 EPYC (which agree), so the model is part of what a fingerprint names.
        "cpu": cpu_model(),
        "cpu_has": {flag: flag in flags for flag in ("avx2", "fma", "avx512f", "avx512_bf16")},
        "numpy_simd": sorted(name for name, found in __cpu_features__.items()
                             if found and name.startswith(("X86_V", "AVX512_"))),
        "openblas_core": openblas_core(),
        "torch_cpu_capability": torch.backends.cpu.get_cpu_capability(),
        "torch_mkl": next((line.strip() for line in config.splitlines() if "Math Kernel Library" in line), None),
        "torch_onednn": next((line.strip() for line in config.splitlines() if "MKL-DNN" in line), None),
        "mesa": debian_version("libgl1-mesa-dri"),
        "versions": {name: version(name) for name in ("numpy", "torch", "mujoco", "robosuite", "h5py")},
        "dispatch_variables": {name: os.environ[name] for name in DISPATCH_VARIABLES if name in os.environ},
    }


def demo_fingerprint(params_path: Path) -> dict:
    """collect@spatial's first demo: task 0, attempt 0, as the stage builds its job."""
    from _common import load_params
    from collect import placement_seed

    from edpa.data.collection import EnvSpec, ExpertJob, run_expert_job

    p = load_params(params_path)
    c = p.collect
    job = ExpertJob(EnvSpec("spatial", 0, p.env.render_size, ("agentview", "wrist"), p.env.render),
                    (c.seed, 0, 0, 1), c.noise_scale, placement_seed=placement_seed(c.seed, 0, 0),
                    joint_noise=c.joint_noise)
    result = run_expert_job(job)
    episode = result.episode
    if episode is None:
        return {"success": False, "steps": result.steps}
    return {"success": True, "steps": result.steps, "states": digest(episode.states),
            "actions": digest(episode.actions), "agentview": digest(episode.frames["agentview"]),
            "wrist": digest(episode.frames["wrist"])}


def training_fingerprint(family: str, steps: int = 4, image_size: int = 64) -> str:
    """Weights after a few seeded AdamW steps on a synthetic batch (augmentation on, as the stages train)."""
    from train_throughput import synthetic_batch, synthetic_policy

    torch.manual_seed(0)
    policy = synthetic_policy(family, image_size)
    optimizer = torch.optim.AdamW(policy.parameters(), lr=1e-4)
    batch = synthetic_batch(policy, 32, image_size, torch.Generator().manual_seed(0))
    policy.train()
    for step in range(steps):
        torch.manual_seed(step)
        loss = policy.loss(batch, augment=True)
        optimizer.zero_grad(set_to_none=True)
        loss.backward()
        optimizer.step()
    return digest(*(t.detach().numpy() for t in policy.state_dict().values()))


def fingerprint(params_path: Path, threads: int) -> dict:
    torch.set_num_threads(threads)
    return {"backends": backends(), "torch_threads": threads, "demo": demo_fingerprint(params_path),
            "training": {family: training_fingerprint(family) for family in ("openvla", "openvla_oft", "pi0")}}


def compare(mine: dict, theirs: dict) -> list[str]:
    """One line per fingerprint that differs (empty: this machine reproduces the other's results)."""
    differences = []
    for section in ("demo", "training"):
        for key in sorted(set(mine.get(section, {})) | set(theirs.get(section, {}))):
            a, b = mine.get(section, {}).get(key), theirs.get(section, {}).get(key)
            if a != b:
                differences.append(f"{section}.{key}: {a} here, {b} there")
    return differences


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--params", type=Path, default=ROOT / "params.yaml")
    parser.add_argument("--threads", type=int, default=2, help="torch threads (train.threads of the default profile)")
    parser.add_argument("--out", type=Path, help="write this machine's fingerprint here (JSON)")
    parser.add_argument("--compare", type=Path, help="a recorded fingerprint to compare with")
    args = parser.parse_args()
    mine = fingerprint(args.params, args.threads)
    print(json.dumps(mine, indent=2))
    if args.out:
        args.out.parent.mkdir(parents=True, exist_ok=True)
        args.out.write_text(json.dumps(mine, indent=2) + "\n")
    if args.compare:
        theirs = json.loads(args.compare.read_text())
        differences = compare(mine, theirs)
        print(f"\nagainst {args.compare}: " + ("every fingerprint equal" if not differences else
                                                 f"{len(differences)} differ"))
        for line in differences:
            print("  " + line)
        for key in sorted(set(mine["backends"]) | set(theirs.get("backends", {}))):
            if mine["backends"].get(key) != theirs.get("backends", {}).get(key):
                print(f"  backend {key}: {mine['backends'].get(key)} here, {theirs.get('backends', {}).get(key)} there")
        sys.exit(1 if differences else 0)


if __name__ == "__main__":
    main()

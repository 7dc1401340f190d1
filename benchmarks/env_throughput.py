"""Control steps per second of LIBERO on this machine: physics only, LIBERO's default rendering, our wrapper.

Runs in one process with one llvmpipe thread (LP_NUM_THREADS=1), as a rollout worker does. Also measures
each render setting's speed and its mean absolute pixel change against LIBERO's default images on the
same simulator states, so that turning something off is a measured trade. Prints a table, writes JSON.

    python benchmarks/env_throughput.py --suite spatial --task 0 --image-size 128 --steps 60
"""

from __future__ import annotations

import argparse
import contextlib
import io
import json
import os
import time
from pathlib import Path

os.environ.setdefault("MUJOCO_GL", "egl")
os.environ.setdefault("LP_NUM_THREADS", "1")

import numpy as np  # noqa: E402

from edpa.envs import LiberoEnv, RenderSettings, get_task  # noqa: E402
from edpa.envs.libero_env import CAMERAS  # noqa: E402
from edpa.numeric_env import machine_summary  # noqa: E402


def random_actions(steps: int, seed: int) -> np.ndarray:
    rng = np.random.default_rng(seed)
    actions = rng.uniform(-0.3, 0.3, size=(steps, 7))
    actions[:, 6] = -1.0
    return actions


def time_libero_default(task, image_size: int, actions: np.ndarray) -> tuple[float, list[dict]]:
    """The stock OffScreenRenderEnv, rendering both cameras on every step as robosuite does."""
    from libero.libero.envs import OffScreenRenderEnv

    with contextlib.redirect_stdout(io.StringIO()):
        env = OffScreenRenderEnv(
            bddl_file_name=str(task.bddl_path), camera_heights=image_size, camera_widths=image_size
        )
    # Seeded as our wrapper seeds init state 0: LIBERO's reset places the fixtures (which the init states do
    # not cover) from the global generator, so unseeded the pixel change below varied between runs (6.06 vs
    # 5.54/255 in two runs of one commit, session 50).
    env.seed(0)
    env.reset()
    env.set_init_state(np.load(task.init_states_path)["states"][0])
    states, frames = [], []
    start = time.perf_counter()
    for action in actions:
        obs, _, _, _ = env.step(action)
        frames.append({"agentview": obs["agentview_image"], "wrist": obs["robot0_eye_in_hand_image"]})
        states.append(env.get_sim_state())
    rate = len(actions) / (time.perf_counter() - start)
    env.close()
    return rate, [{"state": s, **f} for s, f in zip(states, frames)]


def time_wrapper(task, image_size: int, actions: np.ndarray, settings: RenderSettings | None, cameras):
    env = LiberoEnv(task, image_size=image_size, cameras=cameras if settings else (),
                    render_settings=settings or RenderSettings())
    env.reset(init_state_index=0, render=False)
    render = bool(cameras) and settings is not None
    start = time.perf_counter()
    for action in actions:
        env.step(action, render=render)
    rate = len(actions) / (time.perf_counter() - start)
    return rate, env


def time_resets(task, image_size: int, resets: int) -> dict[str, float]:
    """Seconds per episode reset (LIBERO rebuilds the simulator on every reset), both cameras: the stock
    env (reset + set_init_state + first frames), our wrapper (GL context kept, the scene compiled once per
    process), the wrapper compiling the scene on every reset as robosuite does, and the wrapper with the
    context rebuilt on each reset as robosuite does too."""
    from edpa.envs.libero_env import _COMPILED_MODELS

    from libero.libero.envs import OffScreenRenderEnv

    init_states = np.load(task.init_states_path)["states"]
    with contextlib.redirect_stdout(io.StringIO()):
        stock = OffScreenRenderEnv(bddl_file_name=str(task.bddl_path), camera_heights=image_size,
                                   camera_widths=image_size)
    stock.reset()
    start = time.perf_counter()
    for i in range(resets):
        stock.reset()
        stock.set_init_state(init_states[i])
    seconds = {"LIBERO default": (time.perf_counter() - start) / resets}
    stock.close()
    capacity = _COMPILED_MODELS.capacity
    for name, rebuild, compile_each in (("wrapper, context kept", False, False),
                                        ("wrapper, context kept, scene compiled each reset", False, True),
                                        ("wrapper, context rebuilt, scene compiled each reset", True, True)):
        _COMPILED_MODELS.capacity = 0 if compile_each else capacity
        _COMPILED_MODELS.clear()
        env = LiberoEnv(task, image_size=image_size, cameras=("agentview", "wrist"))
        env.reset(init_state_index=0)  # the first reset also resizes the framebuffer once
        start = time.perf_counter()
        for i in range(resets):
            if rebuild:
                env._release_render_context()
            env.reset(init_state_index=i)
        seconds[name] = (time.perf_counter() - start) / resets
        env.close()
    _COMPILED_MODELS.capacity = capacity
    return seconds


def pixel_change(env: LiberoEnv, reference: list[dict], every: int) -> float:
    """Mean |pixel - default pixel| (0..255) on the same simulator states."""
    diffs = []
    for record in reference[::every]:
        env.raw.set_state(record["state"])
        env.raw.env.sim.forward()
        frames = env.render(tuple(CAMERAS))
        for camera in CAMERAS:
            diffs.append(np.abs(frames[camera].astype(np.int16) - record[camera].astype(np.int16)).mean())
    return float(np.mean(diffs))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--suite", default="spatial")
    parser.add_argument("--task", type=int, default=0)
    parser.add_argument("--image-size", type=int, default=128)
    parser.add_argument("--steps", type=int, default=60)
    parser.add_argument("--repeats", type=int, default=3, help="interleaved rounds; the best rate of each is kept")
    parser.add_argument("--resets", type=int, default=3, help="episode resets timed per variant (0: skip)")
    parser.add_argument("--out", default="reports/benchmarks/env_throughput.json")
    args = parser.parse_args()

    task = get_task(args.suite, args.task)
    actions = random_actions(args.steps, seed=0)
    both = ("agentview", "wrist")
    rows: list[dict] = []

    # The machine may be shared: interleave the two rates the target compares and keep each one's best.
    default_rate, ours_rate = 0.0, 0.0
    for _ in range(args.repeats):
        rate, reference = time_libero_default(task, args.image_size, actions)
        default_rate = max(default_rate, rate)
        rate, env = time_wrapper(task, args.image_size, actions, RenderSettings(), both)
        ours_rate = max(ours_rate, rate)
        env.close()
    physics, env = time_wrapper(task, args.image_size, actions, None, ())
    env.close()
    rows.append({"setting": "physics only", "steps_per_s": physics})
    rows.append({"setting": "LIBERO default rendering, both cameras", "steps_per_s": default_rate,
                 "pixel_change": 0.0})
    variants = {
        "wrapper: defaults (MSAA + reflections), both cameras": RenderSettings.libero_default(),
        "wrapper: MSAA off, both cameras": RenderSettings(reflections=True, offscene_spotlights=True),
        "wrapper: MSAA + reflections off, both cameras": RenderSettings(offscene_spotlights=True),
        "wrapper: + off-scene spotlights off, both cameras (our default)": RenderSettings(),
        "wrapper: + shadows off, both cameras": RenderSettings(shadows=False),
        "wrapper: + skybox off, both cameras": RenderSettings(skybox=False),
    }
    for name, settings in variants.items():
        rate, env = time_wrapper(task, args.image_size, actions, settings, both)
        if settings == RenderSettings():
            rate = max(rate, ours_rate)
        rows.append({"setting": name, "steps_per_s": rate,
                     "pixel_change": pixel_change(env, reference, every=max(1, args.steps // 10))})
        env.close()
    ours = next(r for r in rows if "our default" in r["setting"])
    rate, env = time_wrapper(task, args.image_size, actions, RenderSettings(), ("agentview",))
    env.close()
    rows.append({"setting": "wrapper: our default, agent view only", "steps_per_s": rate})

    reset_seconds = time_resets(task, args.image_size, args.resets) if args.resets else {}

    result = {
        "task": f"{args.suite}/{args.task} {task.name}",
        "image_size": args.image_size,
        "steps": args.steps,
        "machine": f"{machine_summary()}, LP_NUM_THREADS="
                   f"{os.environ['LP_NUM_THREADS']}, MUJOCO_GL={os.environ['MUJOCO_GL']}",
        "rows": rows,
        "repeats": args.repeats,
        "load_average": os.getloadavg(),
        "ratio_wrapper_to_default": ours["steps_per_s"] / default_rate,
        "target_ratio": 2.5,
        "reset_seconds": reset_seconds,
    }
    print(f"{'setting':64s} {'steps/s':>8s} {'pixel change':>13s}")
    for row in rows:
        change = f"{row['pixel_change']:.2f}/255" if "pixel_change" in row else ""
        print(f"{row['setting']:64s} {row['steps_per_s']:8.1f} {change:>13s}")
    print(f"ratio wrapper (both cameras) / LIBERO default: {result['ratio_wrapper_to_default']:.2f}x (target 2.5x); "
          f"load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores")
    for name, seconds in reset_seconds.items():
        print(f"reset, {name:54s} {seconds:6.2f} s")
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps(result, indent=2))


if __name__ == "__main__":
    main()

"""Synthetic demo episodes for tests that need HDF5 demo files without running the simulator."""

import numpy as np

from edpa.data import DemoEpisode, demo_path, write_demo_file
from edpa.envs import get_task

# A victim config small enough to build and run in a unit test (16 px frames, one 8 px ViT patch grid of 2x2).
TINY_CONFIG = {"image_size": 16, "patch_size": 8, "vision_width": 16, "vision_depth": 1, "vision_heads": 2,
               "backbone_width": 16, "backbone_depth": 1, "backbone_heads": 2, "backbone_kv_heads": 2,
               "backbone_mlp_width": 32, "random_shift_pixels": 0}


def make_episode(steps: int, size: int = 8, seed: int = 0) -> DemoEpisode:
    rng = np.random.default_rng(seed)
    return DemoEpisode(
        actions=rng.uniform(-1, 1, (steps, 7)),
        ee_states=rng.normal(size=(steps, 6)),
        gripper_states=rng.normal(size=(steps, 2)),
        joint_states=rng.normal(size=(steps, 7)),
        states=rng.normal(size=(steps, 92)),
        frames={c: rng.integers(0, 256, (steps, size, size, 3), dtype=np.uint8) for c in ("agentview", "wrist")},
        init_state=rng.normal(size=92),
        placement_seed=seed,
    )


def write_fake_demos(demos_root, suite: str, steps: int, size: int, count: int = 2) -> None:
    """A LIBERO-layout demo file of `count` synthetic episodes for task 0 of `suite` under `demos_root`."""
    task = get_task(suite, 0)
    episodes = [make_episode(steps, size, seed) for seed in range(count)]
    write_demo_file(demo_path(demos_root, suite, task.name), episodes, instruction=task.instruction,
                    problem_name="task", bddl_path="/absent.bddl", env_kwargs={}, provenance={})

"""Synthetic demo episodes for tests that need HDF5 demo files without running the simulator."""

import numpy as np

from edpa.data import DemoEpisode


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

"""Demonstrations in LIBERO's robomimic-style HDF5 layout, so official LIBERO datasets drop in.

    data/                       attrs: problem_info (JSON, has language_instruction), bddl_file_name,
                                       bddl_file_content, env_name, env_args (JSON), macros_image_convention,
                                       num_demos, total, + our provenance (mujoco, robosuite versions, ...)
    data/demo_<i>/              attrs: num_samples, init_state, placement_seed (ours)
        actions (T, 7)  dones (T,)  rewards (T,)  states (T, S)  robot_states (T, 9)
        obs/agentview_rgb (T, H, W, 3) uint8, as rendered (upside down)
        obs/eye_in_hand_rgb (T, H, W, 3) uint8
        obs/ee_states (T, 6) = eef pos + axis-angle   obs/gripper_states (T, 2)   obs/joint_states (T, 7)
        obs/ee_pos (T, 3)  obs/ee_ori (T, 3)
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path

import h5py
import numpy as np

from edpa.io import atomic_path

CAMERA_KEYS = {"agentview": "agentview_rgb", "wrist": "eye_in_hand_rgb"}


class DemoFileError(ValueError):
    """A demo file that is missing, truncated, empty or not in the LIBERO layout."""


@dataclass
class DemoEpisode:
    actions: np.ndarray  # (T, 7) the actions actually sent
    ee_states: np.ndarray  # (T, 6)
    gripper_states: np.ndarray  # (T, 2)
    joint_states: np.ndarray  # (T, 7)
    states: np.ndarray  # (T, S) flattened simulator states
    frames: dict[str, np.ndarray] = field(default_factory=dict)  # camera -> (T, H, W, 3) uint8 as rendered
    init_state: np.ndarray | None = None
    placement_seed: int | None = None

    def __len__(self) -> int:
        return len(self.actions)

    @property
    def proprio(self) -> np.ndarray:
        """(T, 8): what policies get as state (eef pos, axis-angle, gripper qpos)."""
        return np.concatenate([self.ee_states, self.gripper_states], axis=1).astype(np.float32)


@dataclass
class DemoFile:
    path: Path
    instruction: str
    problem_name: str
    episodes: list[DemoEpisode]
    attrs: dict


def write_demo_file(path: str | Path, episodes: list[DemoEpisode], *, instruction: str, problem_name: str,
                    bddl_path: str | Path, env_kwargs: dict, provenance: dict) -> None:
    """Write atomically (temp file, then rename), so an interrupted stage leaves nothing behind."""
    bddl_path = Path(bddl_path)
    with atomic_path(path) as tmp:
        with h5py.File(tmp, "w") as f:
            data = f.create_group("data")
            data.attrs["problem_info"] = json.dumps(
                {"problem_name": problem_name, "domain_name": "robosuite", "language_instruction": instruction}
            )
            data.attrs["bddl_file_name"] = str(bddl_path)
            data.attrs["bddl_file_content"] = bddl_path.read_text() if bddl_path.is_file() else ""
            data.attrs["env_name"] = problem_name
            data.attrs["env_args"] = json.dumps(
                {"type": 1, "env_name": problem_name, "problem_name": problem_name,
                 "bddl_file": str(bddl_path), "env_kwargs": env_kwargs}
            )
            data.attrs["macros_image_convention"] = "opengl"
            data.attrs["num_demos"] = len(episodes)
            data.attrs["total"] = int(sum(len(e) for e in episodes))
            for key, value in provenance.items():
                data.attrs[key] = value if isinstance(value, (int, float, str)) else json.dumps(value)
            for i, episode in enumerate(episodes):
                _write_episode(data.create_group(f"demo_{i}"), episode)


def _write_episode(group: h5py.Group, episode: DemoEpisode) -> None:
    steps = len(episode)
    group.attrs["num_samples"] = steps
    if episode.init_state is not None:
        group.attrs["init_state"] = episode.init_state
    if episode.placement_seed is not None:
        group.attrs["placement_seed"] = episode.placement_seed
    group.create_dataset("actions", data=episode.actions.astype(np.float64))
    dones = np.zeros(steps, dtype=np.uint8)
    dones[-1] = 1
    group.create_dataset("dones", data=dones)
    group.create_dataset("rewards", data=dones.astype(np.uint8))
    group.create_dataset("states", data=episode.states)
    group.create_dataset(
        "robot_states", data=np.concatenate([episode.gripper_states, episode.ee_states[:, :3],
                                             np.zeros((steps, 4))], axis=1)
    )
    obs = group.create_group("obs")
    for camera, frames in episode.frames.items():
        # LZF: ~2x smaller than raw frames at a fraction of gzip's cost; plain h5py reads it.
        obs.create_dataset(CAMERA_KEYS[camera], data=frames, chunks=(min(16, len(frames)), *frames.shape[1:]),
                           compression="lzf")
    obs.create_dataset("ee_states", data=episode.ee_states)
    obs.create_dataset("ee_pos", data=episode.ee_states[:, :3])
    obs.create_dataset("ee_ori", data=episode.ee_states[:, 3:])
    obs.create_dataset("gripper_states", data=episode.gripper_states)
    obs.create_dataset("joint_states", data=episode.joint_states)


def read_demo_file(path: str | Path, cameras: tuple[str, ...] = ("agentview", "wrist")) -> DemoFile:
    """Read every episode into memory (images stay uint8, as rendered)."""
    path = Path(path)
    if not path.is_file():
        raise DemoFileError(f"{path}: demo file not found")
    if path.stat().st_size == 0:
        raise DemoFileError(f"{path}: demo file is empty")
    try:
        f = h5py.File(path, "r")
    except OSError as error:
        raise DemoFileError(f"{path}: not a readable HDF5 file (truncated or corrupt?): {error}") from None
    with f:
        if "data" not in f:
            raise DemoFileError(f"{path}: no 'data' group; not a LIBERO demo file")
        data = f["data"]
        try:
            problem = json.loads(data.attrs["problem_info"])
            instruction = problem["language_instruction"]
        except (KeyError, json.JSONDecodeError, TypeError) as error:
            raise DemoFileError(f"{path}: missing or malformed data.attrs['problem_info'] ({error})") from None
        names = sorted((k for k in data if k.startswith("demo_")), key=lambda k: int(k.split("_")[1]))
        if not names:
            raise DemoFileError(f"{path}: contains no demonstrations (a task with no demos)")
        episodes = []
        for name in names:
            try:
                episodes.append(_read_episode(data[name], cameras))
            except (KeyError, OSError, ValueError) as error:
                raise DemoFileError(f"{path}: {name} is incomplete or corrupt ({error})") from None
        attrs = {k: (v.decode() if isinstance(v, bytes) else v) for k, v in data.attrs.items()}
        return DemoFile(path=path, instruction=instruction, problem_name=problem.get("problem_name", ""),
                        episodes=episodes, attrs=attrs)


def _read_episode(group: h5py.Group, cameras: tuple[str, ...]) -> DemoEpisode:
    obs = group["obs"]
    actions = np.asarray(group["actions"], dtype=np.float32)
    episode = DemoEpisode(
        actions=actions,
        ee_states=np.asarray(obs["ee_states"], dtype=np.float32),
        gripper_states=np.asarray(obs["gripper_states"], dtype=np.float32),
        joint_states=np.asarray(obs["joint_states"], dtype=np.float32),
        states=np.asarray(group["states"]) if "states" in group else np.zeros((len(actions), 0)),
        frames={c: np.asarray(obs[CAMERA_KEYS[c]]) for c in cameras},
        init_state=np.asarray(group.attrs["init_state"]) if "init_state" in group.attrs else None,
        placement_seed=int(group.attrs["placement_seed"]) if "placement_seed" in group.attrs else None,
    )
    lengths = {len(actions), len(episode.ee_states), len(episode.gripper_states),
               *(len(v) for v in episode.frames.values())}
    if len(lengths) != 1 or len(actions) == 0:
        raise ValueError(f"inconsistent or zero episode lengths {sorted(lengths)}")
    if actions.ndim != 2 or actions.shape[1] != 7:
        raise ValueError(f"actions must be (T, 7), got {actions.shape}")
    return episode


def demo_path(root: str | Path, suite: str, task_name: str) -> Path:
    """LIBERO's naming: <root>/<suite>/<task_name>_demo.hdf5."""
    return Path(root) / suite / f"{task_name}_demo.hdf5"


def demo_files(root: str | Path, suites: list[str], tasks: list[int]) -> list[Path]:
    """The demo files of these suites and task indices, in LIBERO's naming."""
    from edpa.envs import get_task

    return [demo_path(root, s, get_task(s, t).name) for s in suites for t in tasks]

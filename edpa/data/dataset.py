"""Frames and action chunks from demo files, as the batches every model and attack consumes.

Batch contract: "agentview"/"wrist" float32 [B, 3, H, W] in [0, 1] (rotated 180 degrees, as policies see
them), "proprio" float32 [B, 8], "instruction" list[str], "actions" float32 [B, chunk, 7] raw actions for
steps t..t+chunk-1 (the last action repeated past the episode end), "action_is_pad" bool [B, chunk].
"""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path

import numpy as np
import torch

from edpa.data.demos import DemoFile, DemoFileError, read_demo_file
from edpa.imaging import resize_frames  # noqa: F401  (re-exported)


class DemoDataset:
    """All episodes of some demo files, in memory, indexable by (episode, step).

    Args:
        files: LIBERO demo HDF5 paths (one per task).
        cameras: cameras to load.
        chunk: action steps per sample.
        image_size: resolution served (frames are resized if stored at another size).
    """

    def __init__(self, files: list[str | Path], cameras: tuple[str, ...] = ("agentview", "wrist"),
                 chunk: int = 1, image_size: int | None = None):
        if not files:
            raise DemoFileError("no demo files given")
        if chunk < 1:
            raise ValueError(f"chunk must be >= 1, got {chunk}")
        self.cameras = tuple(cameras)
        self.chunk = chunk
        self.files: list[DemoFile] = [read_demo_file(f, cameras) for f in files]
        self.instructions: list[str] = []
        images: dict[str, list[np.ndarray]] = {c: [] for c in cameras}
        proprio, actions, episode_of, step_of, starts, lengths = [], [], [], [], [], []
        offset = 0
        for demo_file in self.files:
            for episode in demo_file.episodes:
                steps = len(episode)
                for camera in cameras:
                    frames = episode.frames[camera][:, ::-1, ::-1]  # the policy's 180-degree view
                    images[camera].append(resize_frames(np.ascontiguousarray(frames), image_size or frames.shape[1]))
                proprio.append(episode.proprio)
                actions.append(episode.actions.astype(np.float32))
                episode_of.append(np.full(steps, len(starts)))
                step_of.append(np.arange(steps))
                starts.append(offset)
                lengths.append(steps)
                self.instructions.append(demo_file.instruction)
                offset += steps
        self.images = {c: np.concatenate(v) for c, v in images.items()}  # (N, H, W, 3) uint8
        self.proprio = np.concatenate(proprio)
        self.actions = np.concatenate(actions)
        self.episode_of = np.concatenate(episode_of)
        self.step_of = np.concatenate(step_of)
        self.episode_start = np.asarray(starts)
        self.episode_length = np.asarray(lengths)

    def __len__(self) -> int:
        return len(self.actions)

    @property
    def num_episodes(self) -> int:
        return len(self.episode_start)

    def batch(self, indices: np.ndarray) -> dict:
        indices = np.asarray(indices)
        episode = self.episode_of[indices]
        offsets = np.arange(self.chunk)
        step = self.step_of[indices][:, None] + offsets[None, :]
        last = self.episode_length[episode][:, None] - 1
        is_pad = step > last
        rows = self.episode_start[episode][:, None] + np.minimum(step, last)
        batch = {
            camera: torch.from_numpy(self.images[camera][indices]).permute(0, 3, 1, 2).float().div_(255.0)
            for camera in self.cameras
        }
        batch["proprio"] = torch.from_numpy(self.proprio[indices])
        batch["instruction"] = [self.instructions[e] for e in episode]
        batch["actions"] = torch.from_numpy(self.actions[rows])
        batch["action_is_pad"] = torch.from_numpy(is_pad)
        return batch

    def probe_batch(self, size: int, seed: int) -> dict:
        """A fixed batch of `size` distinct frames (all of them if fewer), in dataset order, chosen by `seed`:
        what offline diagnostics of a trained model look at."""
        rng = np.random.default_rng(seed)
        return self.batch(np.sort(rng.choice(len(self), min(size, len(self)), replace=False)))

    def sampler(self, batch_size: int):
        """`sample_batch(generator) -> batch`, the frame source the attacks draw from (seeded by them)."""
        def sample_batch(generator: torch.Generator) -> dict:
            return self.batch(torch.randint(0, len(self), (batch_size,), generator=generator).numpy())

        return sample_batch

    def iterate_batches(self, batch_size: int, seed: int) -> Iterator[dict]:
        """Endless uniformly sampled minibatches, reproducible from `seed`."""
        rng = np.random.default_rng(seed)
        while True:
            yield self.batch(rng.integers(0, len(self), size=batch_size))

"""What every attack shares: its requirements row, its result, and how it draws frames.

Frames come from the data layer either as a callable ``sample_batch(generator) -> dict`` (preferred: the
attack hands it a seeded ``torch.Generator``, so the frame order is reproducible) or as an iterator of
dicts. A batch dict holds one float image tensor ``[B, 3, H, W]`` in [0, 1] per camera name (e.g.
``"agentview"``, ``"wrist"``), ``"instruction"`` (list of B strings) and, for the white-box baselines,
``"proprio"`` ``[B, 8]`` and ``"actions"`` ``[B, chunk, 7]`` (raw).
"""

from __future__ import annotations

import hashlib
import json
from collections.abc import Callable, Iterable, Iterator, Mapping
from dataclasses import asdict, dataclass, field

import torch

from edpa.attacks.patch import PatchError, validate_images

__all__ = [
    "AttackRequirements",
    "REQUIREMENT_ROWS",
    "AttackResult",
    "BatchSource",
    "derive_seed",
    "batch_frames",
    "instructions_of",
    "HistoryLog",
]


@dataclass(frozen=True)
class AttackRequirements:
    """One column of the paper's table "Comparison of attack requirements" (True = required).

    Fields follow the table's rows: Knowledge of the victim model design, knowledge of the robotic
    manipulator, access to the encoder parameters, access to the LVLM (backbone) parameters.
    """

    victim_model_knowledge: bool
    robotic_manipulator_knowledge: bool
    encoder_parameters_access: bool
    lvlm_parameters_access: bool

    def as_dict(self) -> dict[str, bool]:
        return asdict(self)


# (category, requirement, field) in the paper's row order, for the report stage to render the table.
REQUIREMENT_ROWS: tuple[tuple[str, str, str], ...] = (
    ("Knowledge", "Victim Model", "victim_model_knowledge"),
    ("Knowledge", "Robotic Manipulator", "robotic_manipulator_knowledge"),
    ("Access", "Encoder Parameters", "encoder_parameters_access"),
    ("Access", "LVLM Parameters", "lvlm_parameters_access"),
)


@dataclass
class AttackResult:
    """What ``.generate`` returns.

    Attributes:
        patches: camera name -> patch ``Tensor[3, h, w]`` in [0, 1], on CPU, float32.
        history: one flat dict of floats/ints/strings per logged optimisation step (DVC plots data).
        metadata: str -> str, written into the patch file header by the stage.
    """

    patches: dict[str, torch.Tensor]
    history: list[dict] = field(default_factory=list)
    metadata: dict[str, str] = field(default_factory=dict)


def resolve_device(requested: str) -> torch.device:
    """The device an attack or the defense runs on: ``requested`` ("cpu" or "cuda") when it is present, else the
    CPU with a one-line notice on stderr, so that one params file serves a GPU machine and a CPU one."""
    if requested == "cuda" and not torch.cuda.is_available():
        import sys

        print("device: cuda requested but torch sees no CUDA device; running on cpu", file=sys.stderr)
        return torch.device("cpu")
    return torch.device(requested)


def derive_seed(seed: int, tag: str) -> int:
    """A 63-bit seed for one random stream (``tag``) derived from the user's ``seed``.

    Separate streams keep, e.g., the frame order independent of how many numbers the patch init consumed.
    """
    if not isinstance(seed, int) or isinstance(seed, bool):
        raise TypeError(f"seed must be an int, got {seed!r}")
    digest = hashlib.sha256(f"{seed}:{tag}".encode()).digest()
    return int.from_bytes(digest[:8], "little") & ((1 << 63) - 1)


class BatchSource:
    """Uniform access to ``sample_batch(generator)`` callables and plain iterators/iterables."""

    def __init__(self, sample_batch: Callable[[torch.Generator], Mapping] | Iterable[Mapping],
                 generator: torch.Generator):
        self.generator = generator
        self.count = 0
        if callable(sample_batch) and not isinstance(sample_batch, Iterator):
            self._call = sample_batch
            self._iterator = None
        elif isinstance(sample_batch, Iterable):
            self._call = None
            self._iterator = iter(sample_batch)
        else:
            raise TypeError(
                "sample_batch must be a callable sample_batch(generator) -> dict or an iterator of dicts, "
                f"got {type(sample_batch).__name__}"
            )

    def next(self) -> Mapping:
        if self._call is not None:
            batch = self._call(self.generator)
        else:
            try:
                batch = next(self._iterator)
            except StopIteration:
                raise RuntimeError(
                    f"the frame iterator ran out after {self.count} batches; pass a sample_batch(generator) "
                    "callable or an endless iterator"
                ) from None
        if not isinstance(batch, Mapping):
            raise TypeError(f"a frame batch must be a dict, got {type(batch).__name__}")
        self.count += 1
        return batch


def batch_frames(batch: Mapping, camera: str, batch_size: int | None, device, check: bool = True) -> torch.Tensor:
    """The ``[B, 3, H, W]`` float32 frames of ``camera`` from ``batch``, on ``device``, validated."""
    if camera not in batch:
        keys = sorted(k for k in batch if isinstance(k, str))
        raise KeyError(f"frame batch has no images for camera {camera!r} (keys: {keys})")
    images = batch[camera]
    if not isinstance(images, torch.Tensor):
        raise PatchError(f"frames for camera {camera!r} must be a tensor, got {type(images).__name__}")
    images = images.to(device=device, dtype=torch.float32)
    if check:
        validate_images(images, name=f"frames for camera {camera!r}")
    if images.shape[1] != 3:
        raise PatchError(f"frames for camera {camera!r} must have 3 channels, got shape {tuple(images.shape)}")
    if batch_size is not None and images.shape[0] != batch_size:
        raise ValueError(
            f"sample_batch returned {images.shape[0]} frames for camera {camera!r}, the attack was configured "
            f"with batch_size={batch_size}"
        )
    return images


def instructions_of(batch: Mapping, batch_size: int) -> list[str]:
    """The batch's instructions, checked to be ``batch_size`` strings."""
    if "instruction" not in batch:
        raise KeyError("frame batch has no 'instruction' entry")
    instructions = batch["instruction"]
    if isinstance(instructions, str) or not all(isinstance(t, str) for t in instructions):
        raise TypeError("batch['instruction'] must be a list of strings")
    instructions = list(instructions)
    if len(instructions) != batch_size:
        raise ValueError(f"batch has {len(instructions)} instructions, expected one per frame ({batch_size})")
    return instructions


def requirements_metadata(requirements: AttackRequirements) -> str:
    return json.dumps(requirements.as_dict(), sort_keys=True)


class HistoryLog:
    """Per-step scalars kept as device tensors and turned into plain rows in bulk.

    ``add(labels, terms)`` stacks the step's scalar tensors into one small tensor (no device sync);
    every ``flush_every`` steps, and in :meth:`rows`, the buffer is copied to the host at once.
    """

    def __init__(self, flush_every: int = 1000):
        self.flush_every = flush_every
        self._rows: list[dict] = []
        self._labels: list[dict] = []
        self._values: list[torch.Tensor] = []
        self._keys: tuple[str, ...] | None = None

    def add(self, labels: Mapping, terms: Mapping[str, torch.Tensor]) -> None:
        keys = tuple(terms)
        if self._keys is not None and keys != self._keys:
            self._flush()
        self._keys = keys
        self._labels.append(dict(labels))
        self._values.append(torch.stack([terms[k].detach().float().reshape(()) for k in keys]))
        if len(self._values) >= self.flush_every:
            self._flush()

    def _flush(self) -> None:
        if not self._values:
            return
        values = torch.stack(self._values).cpu().tolist()
        for labels, row in zip(self._labels, values):
            self._rows.append(labels | dict(zip(self._keys, row)))
        self._labels, self._values = [], []

    def last(self) -> dict:
        """The most recent row (forces a sync of the buffer)."""
        self._flush()
        return self._rows[-1] if self._rows else {}

    def rows(self) -> list[dict]:
        self._flush()
        return list(self._rows)

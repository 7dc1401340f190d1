"""A fixed, indexable pool of frames, and caches of what does not depend on the patch.

EDPA optimises a universal patch over a fixed pool of demo frames. E_v(v) of a clean frame and E_t(t) of
an instruction do not depend on δ, so with frames drawn from an indexable pool they can be computed once
per frame (per instruction) and reused by every later minibatch that draws the frame again, instead of
once per minibatch. :class:`FramePool` gives frames an identity (their index); :class:`CleanEmbeddingCache`
and :class:`TextEmbeddingCache` hold the embeddings.

Memory: a cached clean embedding is ``N · d`` float32 values per frame and camera, 64 · 128 · 4 B =
32 KiB at the default victims (128 px, 16 px ViT patches, d = 128); the default bound of 1 GiB holds
32,768 frame-camera entries (e.g. a 16k-frame two-camera pool). Past the bound, frames not yet cached are
encoded per minibatch as before (the cache never evicts: under uniform sampling any fixed subset gives the
same hit rate as LRU, without its bookkeeping).
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence

import numpy as np
import torch

from edpa.attacks.patch import PatchError, validate_images

__all__ = ["FramePool", "CleanEmbeddingCache", "TextEmbeddingCache", "DEFAULT_CACHE_BYTES"]

DEFAULT_CACHE_BYTES = 1 << 30


def _as_tensor(array) -> torch.Tensor:
    if isinstance(array, np.ndarray):
        return torch.from_numpy(np.ascontiguousarray(array))  # shares memory: the pool is not copied
    if isinstance(array, torch.Tensor):
        return array
    raise TypeError(f"pool images must be a torch.Tensor or numpy array, got {type(array).__name__}")


class FramePool:
    """Frames with a fixed order, one instruction per frame; batches are drawn by index.

    Arguments:
        images: camera -> ``[F, 3, H, W]`` (``layout="NCHW"``) or ``[F, H, W, 3]`` (``"NHWC"``, as
            ``DemoDataset.images`` stores them), uint8 in 0..255 or float in [0, 1]; torch or numpy (not
            copied). Every camera has the same F.
        instructions: F strings, the instruction of each frame.
        layout (str): "NCHW" (default) or "NHWC".

    ``frames(camera, index)`` returns float32 ``[B, 3, H, W]`` in [0, 1] (uint8 / 255, as
    ``DemoDataset.batch``). ``sampler(batch_size)`` is the plain ``sample_batch(generator)`` contract of
    :mod:`edpa.attacks.base`, drawing the same indices as ``sample_indices`` (and as
    ``DemoDataset.sampler``), so any attack can use a pool, and EDPA given the pool itself can cache.
    """

    def __init__(self, images: Mapping[str, torch.Tensor | np.ndarray], instructions: Sequence[str],
                 layout: str = "NCHW"):
        if layout not in ("NCHW", "NHWC"):
            raise ValueError(f"layout must be 'NCHW' or 'NHWC', got {layout!r}")
        if not images:
            raise ValueError("a frame pool needs images for at least one camera")
        if isinstance(instructions, str) or not all(isinstance(t, str) and t for t in instructions):
            raise TypeError("instructions must be a sequence of non-empty strings, one per frame")
        self.layout = layout
        self.images: dict[str, torch.Tensor] = {}
        for camera, array in images.items():
            tensor = _as_tensor(array)
            channels = tensor.shape[1] if layout == "NCHW" else tensor.shape[-1]
            if tensor.dim() != 4 or channels != 3:
                raise PatchError(f"pool images for {camera!r} must be [F, 3, H, W] ({layout}), got "
                                 f"{tuple(tensor.shape)}")
            if tensor.dtype != torch.uint8:
                # Float pools are checked once here, so batches drawn from the pool need no per-batch check.
                nchw = tensor if layout == "NCHW" else tensor.permute(0, 3, 1, 2)
                validate_images(nchw, f"pool {camera!r}")
            self.images[camera] = tensor
        sizes = {camera: len(t) for camera, t in self.images.items()}
        if len(set(sizes.values())) != 1 or len(instructions) != next(iter(sizes.values())):
            raise ValueError(f"pool sizes disagree: images {sizes}, {len(instructions)} instructions")
        if len(instructions) == 0:
            raise ValueError("empty frame pool")
        self.unique_instructions: list[str] = list(dict.fromkeys(instructions))
        position = {text: i for i, text in enumerate(self.unique_instructions)}
        self.instruction_ids = torch.tensor([position[t] for t in instructions], dtype=torch.long)

    @classmethod
    def from_demo_dataset(cls, dataset) -> FramePool:
        """The frames of an ``edpa.data.DemoDataset`` (uint8 NHWC, not copied), each with its episode's
        instruction; indices mean the same as the dataset's."""
        instructions = [dataset.instructions[int(e)] for e in dataset.episode_of]
        return cls({c: dataset.images[c] for c in dataset.cameras}, instructions, layout="NHWC")

    def __len__(self) -> int:
        return len(self.instruction_ids)

    @property
    def cameras(self) -> tuple[str, ...]:
        return tuple(self.images)

    def image_hw(self, camera: str) -> tuple[int, int]:
        shape = self.images[camera].shape
        return (shape[2], shape[3]) if self.layout == "NCHW" else (shape[1], shape[2])

    def sample_indices(self, generator: torch.Generator, batch_size: int) -> torch.Tensor:
        """``LongTensor[batch_size]``, uniform with replacement (as ``DemoDataset.sampler``)."""
        return torch.randint(0, len(self), (batch_size,), generator=generator)

    def frames(self, camera: str, index: torch.Tensor, device=None) -> torch.Tensor:
        """Float32 ``[B, 3, H, W]`` in [0, 1] of the frames at ``index``."""
        if camera not in self.images:
            raise KeyError(f"frame pool has no images for camera {camera!r} (cameras: {list(self.images)})")
        # index_select, not images[index]: advanced indexing of uint8 frames measured ~50x slower (1.9 ms vs
        # 0.03 ms for 16 frames at 128 px), more than the float conversion.
        images = self.images[camera]
        picked = images.index_select(0, torch.as_tensor(index, dtype=torch.long, device=images.device))
        if self.layout == "NHWC":
            picked = picked.permute(0, 3, 1, 2)
        if picked.dtype == torch.uint8:
            return picked.to(device=device, dtype=torch.float32).div_(255.0)
        return picked.to(device=device, dtype=torch.float32)

    def instructions(self, index: torch.Tensor) -> list[str]:
        return [self.unique_instructions[i] for i in self.instruction_ids[index].tolist()]

    def batch(self, index: torch.Tensor) -> dict:
        """The batch dict of :mod:`edpa.attacks.base` for ``index`` (plus ``"index"``)."""
        out = {camera: self.frames(camera, index) for camera in self.images}
        out["instruction"] = self.instructions(index)
        out["index"] = index
        return out

    def sampler(self, batch_size: int) -> Callable[[torch.Generator], dict]:
        def sample_batch(generator: torch.Generator) -> dict:
            return self.batch(self.sample_indices(generator, batch_size))

        return sample_batch


class CleanEmbeddingCache:
    """E_v(v) per (camera, pool index), computed without autograd on first use, bounded in bytes.

    Arguments:
        pool_size (int): frames in the pool (indices are 0..pool_size-1).
        max_bytes (int): bound on the stored embeddings, over all cameras. (Default: 1 GiB)
        cameras (int): cameras that will be cached; each gets an equal share of ``max_bytes``. (Default: 1)

    ``hits``/``misses`` count frame lookups; ``stored`` counts cached entries; ``nbytes`` their size.
    """

    def __init__(self, pool_size: int, max_bytes: int = DEFAULT_CACHE_BYTES, cameras: int = 1):
        if max_bytes < 0 or cameras < 1:
            raise ValueError(f"max_bytes must be >= 0 and cameras >= 1, got {max_bytes}, {cameras}")
        self.pool_size, self.max_bytes = int(pool_size), int(max_bytes)
        self.camera_bytes = self.max_bytes // cameras
        self._slot: dict[str, torch.Tensor] = {}  # camera -> LongTensor[pool_size], -1 = not cached
        self._store: dict[str, torch.Tensor] = {}  # camera -> [capacity, N, d]
        self._used: dict[str, int] = {}
        self.nbytes = 0
        self.hits = self.misses = self.stored = 0

    def _allocate(self, camera: str, example: torch.Tensor) -> None:
        entry = example[0].numel() * example.element_size()
        free = min(self.camera_bytes, self.max_bytes - self.nbytes)
        # Allocated up front for this camera (at most the whole pool), so the gather below is one index op.
        capacity = max(0, min(self.pool_size, free // max(entry, 1)))
        self._store[camera] = example.new_empty((capacity, *example.shape[1:]))
        self._slot[camera] = torch.full((self.pool_size,), -1, dtype=torch.long)
        self._used[camera] = 0
        self.nbytes += capacity * entry

    def lookup(self, camera: str, index: torch.Tensor,
               encode: Callable[[torch.Tensor], torch.Tensor]) -> torch.Tensor:
        """Clean embeddings ``[B, N, d]`` of the frames at ``index``; ``encode(unique_missing_index)``
        must return their embeddings (called at most once, only for frames not cached)."""
        index = index.cpu()
        slots = self._slot.get(camera)
        missing = index if slots is None else index[slots[index] < 0]
        self.misses += len(missing)
        self.hits += len(index) - len(missing)
        fresh = None
        if len(missing):
            unique = torch.unique(missing)
            with torch.no_grad():
                fresh = encode(unique).detach()
            if camera not in self._store:
                self._allocate(camera, fresh)
                slots = self._slot[camera]
            room = len(self._store[camera]) - self._used[camera]
            if room > 0:
                keep = unique[:room]
                start = self._used[camera]
                self._store[camera][start:start + len(keep)] = fresh[:len(keep)]
                slots[keep] = torch.arange(start, start + len(keep))
                self._used[camera] += len(keep)
                self.stored += len(keep)
        slot = slots[index]
        if bool((slot >= 0).all()):
            return self._store[camera].index_select(0, slot.to(self._store[camera].device))
        # Past the bound: assemble from the store and the fresh encodings.
        out = fresh.new_empty((len(index), *fresh.shape[1:]))
        cached = slot >= 0
        if bool(cached.any()):
            out[cached.to(out.device)] = self._store[camera][slot[cached].to(out.device)]
        position = torch.searchsorted(unique, index[~cached])
        out[(~cached).to(out.device)] = fresh[position.to(out.device)]
        return out

    def full(self, camera: str) -> bool:
        return camera in self._store and self._used[camera] == len(self._store[camera])

    def prefill(self, camera: str, encode: Callable[[torch.Tensor], torch.Tensor], chunk: int) -> None:
        """Encode the pool in index order, ``chunk`` frames a call, until it is cached or the bound is hit."""
        for start in range(0, self.pool_size, chunk):
            if self.full(camera):
                break
            self.lookup(camera, torch.arange(start, min(start + chunk, self.pool_size)), encode)

    def stats(self) -> dict:
        return {"hits": self.hits, "misses": self.misses, "stored": self.stored, "nbytes": self.nbytes,
                "stored_per_camera": dict(self._used)}


class TextEmbeddingCache:
    """E_t(t) of a pool's distinct instructions, embedded once each, gathered into ``[B, M, d]`` + mask.

    Each instruction is embedded alone (``embed_text([t])``, on first lookup) into a zero-padded table; a
    batch takes its rows, cut to its longest instruction (the length ``embed_text`` pads a batch to).
    Padded positions are masked out of L_align, so their values do not matter.
    """

    def __init__(self, embed_text: Callable[[list[str]], tuple[torch.Tensor, torch.Tensor]],
                 instructions: Sequence[str], device):
        self.embed_text, self.instructions, self.device = embed_text, list(instructions), torch.device(device)
        self.calls = 0
        self._table: torch.Tensor | None = None

    def _build(self) -> None:
        rows, masks = [], []
        for text in self.instructions:
            with torch.no_grad():
                embedded, mask = self.embed_text([text])
            if not (isinstance(embedded, torch.Tensor) and isinstance(mask, torch.Tensor)):
                raise TypeError("embed_text must return (Tensor[B, M, d], BoolTensor[B, M])")
            self.calls += 1
            rows.append(embedded[0].detach().to(self.device, torch.float32))
            masks.append(mask[0].to(self.device, torch.bool))
        length = max(len(r) for r in rows)
        self._table = torch.zeros(len(rows), length, rows[0].shape[-1], device=self.device)
        self._mask = torch.zeros(len(rows), length, dtype=torch.bool, device=self.device)
        for i, (row, mask) in enumerate(zip(rows, masks)):
            self._table[i, : len(row)] = row.masked_fill(~mask.unsqueeze(-1), 0.0)
            self._mask[i, : len(mask)] = mask
        # Longest valid prefix per instruction: a batch is cut to the longest of its instructions.
        positions = torch.arange(1, length + 1, device=self.device)
        self._length = (self._mask * positions).amax(dim=1).cpu()

    def lookup(self, ids: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        """``(text [B, M, d], mask [B, M])`` for instruction ids ``[B]`` (indices into ``instructions``)."""
        if self._table is None:
            self._build()
        ids = ids.cpu()
        length = int(self._length[ids].max())
        ids = ids.to(self.device)
        return self._table.index_select(0, ids)[:, :length], self._mask.index_select(0, ids)[:, :length]

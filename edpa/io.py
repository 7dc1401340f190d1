"""Atomic file writes: an interrupted stage must never leave an output DVC would take as complete."""

from __future__ import annotations

import contextlib
import json
import os
import shutil
from collections.abc import Iterator
from pathlib import Path


@contextlib.contextmanager
def atomic_path(path: str | Path) -> Iterator[Path]:
    """Yield a temporary sibling path; on success rename it over `path` (file or directory)."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.name}.tmp-{os.getpid()}")
    _remove(tmp)
    try:
        yield tmp
        if path.is_dir() and not path.is_symlink():
            shutil.rmtree(path)
        os.replace(tmp, path)
    finally:
        _remove(tmp)


def _remove(path: Path) -> None:
    if path.is_dir() and not path.is_symlink():
        shutil.rmtree(path)
    elif path.exists() or path.is_symlink():
        path.unlink()


def write_json(path: str | Path, data) -> None:
    with atomic_path(path) as tmp:
        tmp.write_text(json.dumps(data, indent=2, sort_keys=False) + "\n")


def write_safetensors(path: str | Path, tensors: dict, metadata: dict[str, str] | None = None) -> None:
    """Write tensors (and str -> str metadata) to a safetensors file, atomically and byte-for-byte
    reproducibly. safetensors itself writes the metadata in a per-process random order (a Rust HashMap),
    so equal inputs gave files with different hashes and DVC re-ran everything downstream of them."""
    from safetensors.torch import save

    data = save(tensors, metadata=metadata)
    length = int.from_bytes(data[:8], "little")
    header = json.loads(data[8:8 + length])
    if "__metadata__" in header:
        header["__metadata__"] = dict(sorted(header["__metadata__"].items()))
    ordered = json.dumps(header, separators=(",", ":"), ensure_ascii=False).encode()
    # Same entries, so never longer; pad with spaces as safetensors pads its header to 8 bytes.
    if len(ordered) > length:
        raise RuntimeError(f"{path}: reordering the safetensors header made it longer ({len(ordered)} > {length})")
    with atomic_path(path) as tmp:
        tmp.write_bytes(data[:8] + ordered.ljust(length, b" ") + data[8 + length:])


def safetensors_problem(path: str | os.PathLike) -> str | None:
    """None if the file starts like safetensors (u64 header length, then a JSON object), else why not.

    Reads 9 bytes; never unpickles. Used for patch files and encoder files alike.
    """
    path = Path(path)
    size = path.stat().st_size
    with open(path, "rb") as handle:
        head = handle.read(9)
    if len(head) < 9:
        return f"it is only {size} bytes long"
    header_len = int.from_bytes(head[:8], "little")
    # The structure first: a valid header length can itself start with byte 0x80 (640 = 0x280 does).
    if 2 <= header_len <= size - 8 and head[8:9] == b"{":
        return None
    if head[:1] == b"\x80" or head[:2] == b"PK":
        return "it looks like a pickle / torch.save file, which is never loaded (arbitrary code execution)"
    return "its first bytes are not a safetensors header"


def read_safetensors(path: str | Path, error: type[Exception], what: str,
                     items: str = "tensors") -> tuple[dict, dict[str, str]]:
    """`(tensors, metadata)` of a safetensors file, refusing anything else (a pickle is never loaded).

    `error` is raised, naming `what` (e.g. "patch file"), for a missing, non-safetensors, unreadable or empty file.
    """
    from safetensors import SafetensorError
    from safetensors.torch import safe_open

    path = Path(path)
    if not path.is_file():
        raise error(f"{what} {path} does not exist")
    reason = safetensors_problem(path)
    if reason is not None:
        raise error(f"refusing to load {path}: not a safetensors {what} ({reason})")
    try:
        with safe_open(str(path), framework="pt", device="cpu") as handle:
            metadata = dict(handle.metadata() or {})
            tensors = {key: handle.get_tensor(key) for key in handle.keys()}
    except (SafetensorError, OSError, ValueError, RuntimeError) as exc:
        raise error(f"refusing to load {path}: unreadable safetensors file ({exc})") from None
    if not tensors:
        raise error(f"{what} {path} holds no {items}")
    return tensors, metadata

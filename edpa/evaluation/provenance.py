"""Content fingerprints of what an evaluation ran on, so a report never sets numbers from two victims side by side.

A retrained victim leaves its earlier evaluations' metrics files in place until their stages run again; the
report compares each cell's fingerprint with its row's clean cell and sets aside cells from another victim.
"""

from __future__ import annotations

import hashlib
from pathlib import Path

__all__ = ["fingerprint"]

_DIGITS = 16  # 64 bits: collisions between the handful of victims of one project are not a concern
_CHUNK = 1 << 20


def fingerprint(path: str | Path) -> str:
    """SHA-256 (first 16 hex digits) of a file's bytes, or of a directory's files (relative paths and bytes,
    in sorted order, so renaming a file inside changes it too)."""
    path = Path(path)
    if not path.exists():
        raise FileNotFoundError(f"cannot fingerprint {path}: no such file or directory")
    files = [path] if path.is_file() else sorted(p for p in path.rglob("*") if p.is_file())
    digest = hashlib.sha256()
    for file in files:
        if path.is_dir():
            digest.update(file.relative_to(path).as_posix().encode() + b"\0")
        with open(file, "rb") as handle:
            while chunk := handle.read(_CHUNK):
                digest.update(chunk)
        digest.update(b"\0")
    return digest.hexdigest()[:_DIGITS]

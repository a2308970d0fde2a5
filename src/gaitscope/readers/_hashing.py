"""SHA-256 of files, streamed, optionally on a background thread while the file is parsed."""

from __future__ import annotations

import hashlib
from concurrent.futures import Future, ThreadPoolExecutor
from pathlib import Path

_POOL = ThreadPoolExecutor(max_workers=1, thread_name_prefix="gaitscope-sha256")


def sha256_file(path: str | Path, chunk_size: int = 1 << 22) -> str:
    """Hex SHA-256 of a file's bytes."""
    h = hashlib.sha256()
    with open(path, "rb") as f:
        while chunk := f.read(chunk_size):
            h.update(chunk)
    return h.hexdigest()


def start_sha256(path: str | Path) -> Future[str]:
    """Start hashing ``path`` in the background (hashlib releases the GIL on large blocks)."""
    return _POOL.submit(sha256_file, path)

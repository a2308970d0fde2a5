"""SHA-256 of files, streamed, optionally on a background thread while the file is parsed.

A caller that already knows a file's hash — a study's task, whose recording was hashed when
the study was planned — says so with :func:`known_sha256`: the readers then take it instead
of reading the file a second time, while the file's size and modification time
(nanoseconds) are those it was hashed with (as the study's hash cache does).
"""

from __future__ import annotations

import contextlib
import hashlib
import os
import threading
from collections.abc import Iterator, Sequence
from concurrent.futures import Future
from pathlib import Path

from gaitscope._threads import InlineExecutor, ProcessPool

_POOL = ProcessPool(1, "gaitscope-sha256")
_KNOWN = threading.local()


def file_stamp(path: str | Path) -> list[int]:
    """[size, mtime_ns, ctime_ns, inode] of ``path``: what a file's hash is trusted by while
    unchanged. The status-change time cannot be set back (``touch -r``, ``cp -p`` restore
    the modification time only) and a file replaced by a rename has another inode."""
    st = os.stat(path)
    return [st.st_size, st.st_mtime_ns, st.st_ctime_ns, st.st_ino]


@contextlib.contextmanager
def known_sha256(path: str | Path, sha256: str, stamp: Sequence[int] | None) -> Iterator[None]:
    """While the block runs (in this thread), :func:`start_sha256` of ``path`` gives
    ``sha256`` without reading the file while its :func:`file_stamp` is still ``stamp``
    (None: nothing known, the file is hashed)."""
    before = getattr(_KNOWN, "entry", None)
    _KNOWN.entry = None if stamp is None else (os.path.abspath(path), sha256, list(stamp))
    try:
        yield
    finally:
        _KNOWN.entry = before


def _known(path: str | Path) -> str | None:
    entry = getattr(_KNOWN, "entry", None)
    if entry is None or os.path.abspath(path) != entry[0]:
        return None
    try:
        return str(entry[1]) if file_stamp(path) == entry[2] else None
    except OSError:
        return None


def sha256_file(path: str | Path, chunk_size: int = 1 << 22) -> str:
    """Hex SHA-256 of a file's bytes."""
    h = hashlib.sha256()
    with open(path, "rb") as f:
        while chunk := f.read(chunk_size):
            h.update(chunk)
    return h.hexdigest()


def start_sha256(path: str | Path) -> Future[str]:
    """Start hashing ``path`` in the background (hashlib releases the GIL on large blocks);
    a hash known for it (:func:`known_sha256`) at once."""
    known = _known(path)
    if known is not None:
        return InlineExecutor().submit(str, known)
    return _POOL.get().submit(sha256_file, path)

"""SHA-256 of the study's files, cached by (path, size, modification and change times, inode).

Planning a study hashes every recording once; later plans reuse the hash of a file whose
size, modification time and status-change time (nanoseconds) and inode have not changed, as
build tools do. The change time cannot be set back (``touch -r``, ``cp -p`` and ``rsync -t``
restore the modification time, not it) and a file replaced by a rename has another inode, so
a rewritten file is hashed again even when it keeps its size and modification time. The
cache lives in the output folder (``.study/hashes.json``); delete it (or ``--rehash``) to hash
everything again. The detected device of a file is cached beside its hash.
"""

from __future__ import annotations

import json
import threading
from concurrent.futures import ThreadPoolExecutor
from typing import Any

from gaitscope.readers import file_stamp, sha256_file
from gaitscope.study._store import Store

CACHE_NAME = ".study/hashes.json"


class HashCache:
    """SHA-256 (and detected device) of files, reused while size and mtime are unchanged."""

    def __init__(self, store: Store | None = None, *, use_cache: bool = True) -> None:
        self.store = store
        self._lock = threading.Lock()
        loaded = store.read_json(CACHE_NAME) if (store is not None and use_cache) else None
        self._entries: dict[str, dict[str, Any]] = loaded if isinstance(loaded, dict) else {}
        self._changed = False
        self.hashed = 0  # files actually read this time

    def _entry(self, path: str) -> dict[str, Any]:
        stamp = file_stamp(path)
        with self._lock:
            entry = self._entries.get(path)
            if entry is not None and entry.get("stamp") == stamp:
                return entry
        entry = {"stamp": stamp, "sha256": sha256_file(path)}
        with self._lock:
            self._entries[path] = entry
            self._changed = True
            self.hashed += 1
        return entry

    def sha256(self, path: str) -> str:
        """Hex SHA-256 of ``path``."""
        return str(self._entry(path)["sha256"])

    def sha256_many(self, paths: list[str], threads: int = 4) -> list[str]:
        """Hashes of ``paths`` (uncached ones read on ``threads`` threads; hashlib releases
        the GIL)."""
        with ThreadPoolExecutor(threads) as pool:
            return list(pool.map(self.sha256, paths))

    def stamp(self, path: str, sha256: str) -> tuple[int, ...] | None:
        """The stamp (:func:`gaitscope.readers.file_stamp`) ``path`` had when the cached hash
        ``sha256`` was made of it; None when not hashed yet, or when the file was hashed
        again since (it changed while the study was planned: its new stamp is not that of
        ``sha256``)."""
        with self._lock:
            entry = self._entries.get(path)
        if entry is None or entry.get("sha256") != sha256 or not entry.get("stamp"):
            return None
        return tuple(int(x) for x in entry["stamp"])

    def device(self, path: str) -> str | None:
        """The cached detected device of ``path`` (None: not detected yet or file changed)."""
        entry = self._entry(path)
        return entry.get("device")

    def set_device(self, path: str, device: str) -> None:
        """Remember the detected device of ``path``."""
        entry = self._entry(path)
        with self._lock:
            entry["device"] = device
            self._changed = True

    def save(self) -> None:
        """Write the cache back to the store (when anything was added)."""
        if self.store is not None and self._changed:
            self.store.write_bytes(
                CACHE_NAME, json.dumps(self._entries, separators=(",", ":")).encode()
            )
            self._changed = False

"""The study's output folder: a local path or any fsspec URL the workers can reach.

Every file is written atomically: locally through :mod:`gaitscope._io` (a temporary file
beside the target, renamed into place), elsewhere to a temporary name moved into place once
complete (object stores make the final upload visible at once). A killed run never leaves a
half-written result under its final name. The temporary files a killed run left in a local
folder are removed once per run (:meth:`Store.remove_stale_temporaries`, at the run's start),
not by every write: a write then costs no listing of its folder (``recordings/`` holds one
file per recording).
"""

from __future__ import annotations

import json
import os
import shutil
import uuid
from collections.abc import Callable
from pathlib import Path
from typing import IO, Any

from gaitscope._io import atomic_path, remove_stale_temporaries, write_whole_atomic


def json_bytes(obj: Any, *, indent: int | None = 1) -> bytes:
    """``obj`` as the JSON of the output folder's files, UTF-8: keys sorted, indented
    (``indent=None``: on one line, with the C encoder — several times faster for large
    objects)."""
    text = json.dumps(obj, indent=indent, sort_keys=True, default=str, allow_nan=False)
    return text.encode("utf-8")


class Store:
    """Files under one root folder (local path or fsspec URL)."""

    def __init__(self, root: str) -> None:
        self.root = root.rstrip("/")
        self.local = "://" not in root or root.startswith("file://")
        if root.startswith("file://"):
            self.root = root[len("file://") :]
        self._fs: Any = None

    def __repr__(self) -> str:
        return f"Store({self.root!r})"

    @property
    def fs(self) -> Any:
        """The fsspec file system (remote roots only)."""
        if self._fs is None:
            import fsspec

            self._fs, _ = fsspec.core.url_to_fs(self.root)
        return self._fs

    def path(self, name: str) -> str:
        """Full path or URL of ``name`` (a '/'-separated relative name)."""
        return f"{self.root}/{name}"

    def write(
        self,
        name: str,
        writer: Callable[[IO[bytes]], object],
        *,
        sync_folder: bool = True,
        sync_data: bool = True,
    ) -> str:
        """Write ``name`` atomically with ``writer(binary file)``; returns its full path.

        Locally the data reach the disk before the rename unless ``sync_data=False``, and the
        folder's entry after it unless ``sync_folder=False``
        (:func:`gaitscope._io.atomic_path`). A study's stride part skips the folder's flush
        (planning finds a part missing after a power cut: its recording is pending again);
        a recording's outcome skips both (a power cut leaves it missing, or unreadable JSON:
        pending again). Nothing else does."""
        target = self.path(name)
        if self.local:
            atomic = atomic_path(target, clean=False, sync_folder=sync_folder, sync_data=sync_data)
            with atomic as tmp, open(tmp, "wb") as f:
                writer(f)
            return target
        parent, _, base = target.rpartition("/")
        partial = f"{parent}/.{base}.{uuid.uuid4().hex}.tmp"
        self.fs.makedirs(parent, exist_ok=True)
        with self.fs.open(partial, "wb") as f:
            writer(f)
        self.fs.mv(partial, target)
        return target

    def remove_stale_temporaries(self) -> list[Path]:
        """Delete the temporary files killed writers left in this local root and every folder
        under it (:func:`gaitscope._io.remove_stale_temporaries`); return them. A remote
        root: nothing (its partial uploads carry a unique name and are never read)."""
        if not self.local:
            return []
        removed: list[Path] = []
        for folder, _, _ in os.walk(self.root):
            removed += remove_stale_temporaries(folder)
        return removed

    def write_bytes(
        self, name: str, data: bytes, *, sync_folder: bool = True, sync_data: bool = True
    ) -> str:
        """Write ``data`` (bytes or any buffer: a pyarrow one) to ``name`` atomically
        (``sync_folder``, ``sync_data``: as :meth:`write`); locally in fewer steps than
        :meth:`write` (:func:`gaitscope._io._atomic.write_whole_atomic`: the same
        guarantees, no file object)."""
        if self.local:
            target = self.path(name)
            write_whole_atomic(target, data, sync_data=sync_data, sync_folder=sync_folder)
            return target
        return self.write(
            name, lambda f: f.write(data), sync_folder=sync_folder, sync_data=sync_data
        )

    def write_json(
        self,
        name: str,
        obj: Any,
        *,
        indent: int | None = 1,
        sync_folder: bool = True,
        sync_data: bool = True,
    ) -> str:
        """Write ``obj`` as JSON atomically (:func:`json_bytes`)."""
        return self.write_bytes(
            name, json_bytes(obj, indent=indent), sync_folder=sync_folder, sync_data=sync_data
        )

    def read_bytes(self, name: str) -> bytes | None:
        """The content of ``name``, or None when it does not exist."""
        target = self.path(name)
        try:
            if self.local:
                return Path(target).read_bytes()
            with self.fs.open(target, "rb") as f:
                return f.read()
        except FileNotFoundError:
            return None

    def read_json(self, name: str) -> Any:
        """Parsed JSON of ``name`` (None when missing or unreadable: it is then recomputed)."""
        data = self.read_bytes(name)
        if data is None:
            return None
        try:
            return json.loads(data)
        except ValueError:
            return None

    def list(self, folder: str) -> list[str]:
        """Names (relative to ``folder``) of the files directly in ``folder``."""
        target = self.path(folder)
        if self.local:  # the entries' types from the listing itself (no stat per file)
            try:
                with os.scandir(target) as entries:
                    return sorted(e.name for e in entries if e.is_file())
            except (FileNotFoundError, NotADirectoryError):
                return []
        if not self.fs.exists(target):
            return []
        return sorted(x.rstrip("/").rpartition("/")[2] for x in self.fs.ls(target, detail=False))

    def remove(self, name: str) -> None:
        """Delete ``name`` if it exists."""
        target = self.path(name)
        if self.local:
            Path(target).unlink(missing_ok=True)
        elif self.fs.exists(target):
            self.fs.rm(target)

    def remove_folder(self, name: str) -> None:
        """Delete the folder ``name`` and everything in it, if it exists."""
        target = self.path(name)
        if self.local:
            shutil.rmtree(target, ignore_errors=True)
        elif self.fs.exists(target):
            self.fs.rm(target, recursive=True)

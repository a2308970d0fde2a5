"""The built-in device descriptions, validated once and kept in the user's cache folder.

Every command that reads a recording validates the built-in descriptions (the device's
detection compares them all), and pydantic builds the validator of :class:`DeviceSpec` on
that first validation: 0.02-0.03 s of a ``gaitscope process`` start-up (issue 11 C21), for
the same seven YAML files each time. Their validated form is kept as a pickle in
``$XDG_CACHE_HOME/gaitscope/devices`` (``~/.cache/gaitscope/devices``, beside the numba
kernels), named by a key that changes with anything the validation depends on — the files'
names and texts, the sources of the schema, the registry, the YAML parser and the validation
helper (as imported), GaitScope's, pydantic's, PyYAML's and Python's versions — so a changed
description, schema or parser is validated again, and its previous entry is never read.
Unpickling gives the models as validated (pydantic restores their fields, no validator
needed): the models are declared with ``defer_build`` and a run that finds the cache never
builds a validator.

An unreadable, corrupt or unwritable cache is no error: the descriptions are validated as
before. The pickle is trusted as numba's cache beside it is: it is the user's own folder.
Each upgrade or edit leaves its previous entry (16 kB) behind; a new entry's writer removes
the entries written more than :data:`PRUNE_AFTER_S` ago (an installation still using one
validates once more and writes it again).
"""

from __future__ import annotations

import contextlib
import hashlib
import os
import pickle
import sys
import tempfile
import time
from collections.abc import Sequence
from functools import cache
from pathlib import Path
from typing import Any

#: Entries are named ``<key>.pickle`` in this folder of the cache.
FOLDER = "devices"
#: Entries written longer ago than this (seconds: 30 days) are removed by the next writer.
PRUNE_AFTER_S = 30 * 24 * 3600.0


def cache_folder() -> Path:
    """``$XDG_CACHE_HOME/gaitscope/devices``, or ``~/.cache/gaitscope/devices``. Raises
    OSError (or RuntimeError: no home folder) when there is none."""
    xdg = os.environ.get("XDG_CACHE_HOME")
    base = Path(xdg).expanduser() if xdg else Path.home() / ".cache"
    return base / "gaitscope" / FOLDER


@cache
def _code_sources() -> bytes | None:
    """The source of every module the validated descriptions depend on — the schema, the
    YAML parsing and the validation around it — read once, at a process's first use (it
    keeps that key though the files change later); None when one cannot be read."""
    from gaitscope import _validation, _yaml
    from gaitscope.devices import _registry, _spec

    try:
        return b"\0".join(Path(m.__file__ or "").read_bytes() for m in
                          (_spec, _registry, _validation, _yaml))  # fmt: skip
    except OSError:
        return None


def cache_key(files: Sequence[tuple[str, str]]) -> str | None:
    """The entry's name for these (file name, text) pairs: a SHA-256 of them, the code's
    sources (:func:`_code_sources`) and the versions of GaitScope, pydantic, PyYAML (and
    whether its C parser is there) and Python; None when a source cannot be read."""
    import pydantic
    import pydantic_core
    import yaml

    from gaitscope import _version

    sources = _code_sources()
    if sources is None:
        return None
    h = hashlib.sha256()
    versions = (_version.__version__, pydantic.VERSION, pydantic_core.__version__,
                yaml.__version__, getattr(yaml, "__with_libyaml__", False))  # fmt: skip
    for part in (*versions, sys.version, pickle.HIGHEST_PROTOCOL):
        h.update(f"{part}\0".encode())
    h.update(sources)
    for name, text in files:
        h.update(f"\0{name}\0{len(text)}\0{text}".encode())
    return h.hexdigest()


def load_cached(key: str) -> dict[str, Any] | None:
    """The validated descriptions kept under ``key``, or None (no entry, or not readable)."""
    try:
        data = (cache_folder() / f"{key}.pickle").read_bytes()
    except (OSError, RuntimeError):  # RuntimeError: no home folder to find the cache in
        return None
    try:
        specs = pickle.loads(data)
    except Exception:  # a corrupt entry (a killed writer's is never renamed into place)
        return None
    return specs if isinstance(specs, dict) else None


def store(key: str, specs: dict[str, Any]) -> None:
    """Keep ``specs`` under ``key`` (written beside, then renamed; any failure ignored)."""
    try:
        folder = cache_folder()
        folder.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(dir=folder, prefix=f".{key}.", suffix=".tmp")
    except (OSError, RuntimeError):
        return
    try:
        with os.fdopen(fd, "wb") as f:
            pickle.dump(specs, f, protocol=pickle.HIGHEST_PROTOCOL)
        os.replace(tmp, folder / f"{key}.pickle")
    except Exception:  # any value pickle refuses, a full disk…: the cache is only a cache
        with contextlib.suppress(OSError):
            os.unlink(tmp)
        return
    _prune(folder, keep=f"{key}.pickle")


def _prune(folder: Path, keep: str) -> None:
    """Remove the entries of ``folder`` (but ``keep``) written over PRUNE_AFTER_S ago, and
    killed writers' temporary files as old."""
    cutoff = time.time() - PRUNE_AFTER_S
    with contextlib.suppress(OSError), os.scandir(folder) as entries:
        for entry in entries:
            ours = entry.name.endswith(".pickle") or entry.name.endswith(".tmp")
            if ours and entry.name != keep:
                with contextlib.suppress(OSError):
                    if entry.stat().st_mtime < cutoff:
                        os.unlink(entry.path)


__all__ = ["FOLDER", "cache_folder", "cache_key", "load_cached", "store"]

"""The one folder numba caches GaitScope's compiled kernels in, keyed by the kernels' sources.

Every kernel is ``@njit(cache=True)``: compiled once (≈ 10 s for all of them), then loaded from
the cache in milliseconds. Left to itself numba caches beside the sources (``__pycache__``),
or in its own user folder when those are read-only, or wherever ``NUMBA_CACHE_DIR`` points —
so ``make install`` (which compiles the kernels ahead of time, :mod:`gaitscope._warmup`), the
tests and a user's later ``gaitscope`` runs could each use another cache and compile again.
:func:`configure` (run by ``import gaitscope``) makes them agree: just before numba loads
(or at once, if it already has) it points ``NUMBA_CACHE_DIR`` at :func:`cache_dir`, the
folder ``kernels-<key>`` under :func:`root_dir` — ``$NUMBA_CACHE_DIR`` when the user set it,
else ``$XDG_CACHE_HOME/gaitscope/numba`` (``~/.cache/gaitscope/numba``).

Numba keys each cached kernel by its own source file's content and its own bytecode: a kernel
calling a kernel of another module keeps the callee's old machine code when only the callee's
module changes. The ``<key>`` is a digest of every package module that defines a kernel (its
path in the package and content), so any change to any kernel module starts a fresh folder,
in which each kernel compiles again when first called, and kernels may call kernels of other
modules. (A kernel also freezes the module-level values it reads: a kernel module's own, or
another kernel module's, are covered; keep kernels from reading constants of other modules.
A recursive kernel is called with its recursion's own argument types, or through a
non-recursive kernel of its module: numba's cached code for a mix segfaults when loaded,
numba issues 6061 and 6713.)
Checkouts with the same kernel sources share a folder; numba's entries inside it are named
after each source folder's path, so they do not mix. The key costs one read of the package's
modules (≈ 3–9 ms) in a process that loads numba, none in one that does not
(``gaitscope --help``).

The first time an installation uses a new key, its entries under the older keys (and in the
root itself, where earlier versions put them) are deleted, and the keyed folders no
installation marks any more removed with whatever else numba cached there (other packages'
kernels, compiled again under the new key), so the cache holds one set of kernels per
installation. :func:`clear` (``make clean-numba``)
deletes this installation's entries under every key.
"""

from __future__ import annotations

import contextlib
import functools
import importlib.abc
import importlib.machinery
import os
import re
import shutil
import sys
from collections.abc import Sequence
from pathlib import Path
from types import ModuleType

ENV = "NUMBA_CACHE_DIR"
#: A keyed folder's name: this prefix and 16 hexadecimal digits of the sources' digest.
PREFIX = "kernels-"
KEY_DIGITS = 16
#: What a module defining a kernel contains: a numba decorator or call starting a line (any
#: indentation, ``@njit``, ``@numba.njit``, ``@jit``, ``@vectorize``…) or ``njit(`` anywhere.
KERNEL_MARK = re.compile(
    rb"^[ \t]*@(?:numba\.)?(?:njit|jit|vectorize|guvectorize|cfunc|stencil)\b|\bnjit\(", re.M
)
#: The package this module belongs to.
PACKAGE = Path(os.path.abspath(__file__)).parent


def default_dir() -> Path:
    """``$XDG_CACHE_HOME/gaitscope/numba``, or ``~/.cache/gaitscope/numba``."""
    xdg = os.environ.get("XDG_CACHE_HOME")
    base = Path(xdg).expanduser() if xdg else Path.home() / ".cache"
    return base / "gaitscope" / "numba"


def is_keyed(name: str) -> bool:
    """Whether ``name`` is a keyed folder's (``kernels-`` and 16 lower-case hex digits)."""
    digits = name.removeprefix(PREFIX)
    return (
        len(name) == len(PREFIX) + KEY_DIGITS
        and name.startswith(PREFIX)
        and all(c in "0123456789abcdef" for c in digits)
    )


def root_dir() -> Path:
    """``$NUMBA_CACHE_DIR`` (the folder above it when it is a keyed folder :func:`configure`
    chose, inherited by a child process), or :func:`default_dir`."""
    chosen = os.environ.get(ENV)
    if not chosen:
        return default_dir()
    path = Path(chosen)
    return path.parent if is_keyed(path.name) else path


def _read(path: str) -> bytes:
    """A file's bytes (``os.read`` until the end: a third of ``open().read()``'s cost)."""
    fd = os.open(path, os.O_RDONLY)
    try:
        chunks = [os.read(fd, 1 << 16)]
        while chunks[-1]:
            chunks.append(os.read(fd, 1 << 16))
    finally:
        os.close(fd)
    return b"".join(chunks)


@functools.cache
def _package_modules() -> tuple[tuple[str, bytes], ...]:
    """Every module of the package: its path and, if it defines a kernel (:data:`KERNEL_MARK`),
    the SHA-256 of its content (else ``b""``); read once per process."""
    import hashlib  # (here: its OpenSSL import, ~4 ms, only where numba loads)

    found: list[tuple[str, bytes]] = []
    pending = [str(PACKAGE)]
    while pending:
        with os.scandir(pending.pop()) as entries:
            for entry in entries:
                if entry.is_dir(follow_symlinks=False):
                    if entry.name != "__pycache__" and not entry.name.startswith("."):
                        pending.append(entry.path)
                elif entry.name.endswith(".py"):
                    data = _read(entry.path)
                    kernel = KERNEL_MARK.search(data) is not None
                    found.append((entry.path, hashlib.sha256(data).digest() if kernel else b""))
    found.sort()
    return tuple(found)


def sources_key() -> str:
    """16 hex digits of the SHA-256 of every kernel module's path in the package and the
    SHA-256 of its content, in path order."""
    import hashlib

    digest = hashlib.sha256()
    start = len(str(PACKAGE)) + 1
    for path, content in _package_modules():
        if content:
            digest.update(path[start:].replace(os.sep, "/").encode() + b"\0" + content)
    return digest.hexdigest()[:KEY_DIGITS]


def cache_dir() -> Path:
    """The folder numba caches this installation's kernels in: ``root_dir()/kernels-<key>``."""
    return root_dir() / (PREFIX + sources_key())


def entry_name(folder: Path) -> str:
    """The name numba gives, in its cache folder, to the entries of the sources in ``folder``
    (``numba.core.caching._CacheLocator.get_suitable_cache_subpath``: the folder's name and
    the SHA-1 of its absolute path), computed without importing numba."""
    import hashlib

    path = os.path.abspath(folder)
    return f"{os.path.basename(path)}_{hashlib.sha1(path.encode()).hexdigest()}"


def _entry_names() -> set[str]:
    """The entries' names of every package folder holding a module."""
    return {
        entry_name(Path(folder)) for folder in {os.path.dirname(p) for p, _ in _package_modules()}
    }


def _owner_mark(folder: Path) -> Path:
    """The empty file saying this installation has used keyed ``folder`` (and pruned)."""
    import hashlib

    return folder / f"owner-{hashlib.sha1(str(PACKAGE).encode()).hexdigest()[:KEY_DIGITS]}"


def _keyed_folders(root: Path) -> list[Path]:
    try:
        return sorted(p for p in root.iterdir() if is_keyed(p.name) and p.is_dir())
    except OSError:
        return []


def installation_entries() -> list[Path]:
    """This installation's folders in the cache, under every key and in the root itself."""
    root = root_dir()
    names = _entry_names()
    bases = [root, *_keyed_folders(root)]
    return sorted(base / name for base in bases for name in names if (base / name).is_dir())


def _remove(
    entries: list[Path], root: Path, keep: Path | None = None, orphans: bool = False
) -> None:
    """Delete ``entries`` and this installation's marks in the keyed folders but ``keep``;
    then the keyed folders left empty, or with ``orphans`` those no installation marks any
    more, with what other packages' numba kernels cached there (compiled again under the new
    key)."""
    for entry in entries:
        shutil.rmtree(entry, ignore_errors=True)
    for folder in _keyed_folders(root):
        if folder == keep:
            continue
        _owner_mark(folder).unlink(missing_ok=True)
        if orphans and not any(folder.glob("owner-*")):  # another installation's mark keeps it
            shutil.rmtree(folder, ignore_errors=True)
        with contextlib.suppress(OSError):  # removed only when empty
            folder.rmdir()


def prune(current: Path, orphans: bool = True) -> list[Path]:
    """When this installation first uses keyed folder ``current``: delete its entries in the
    other keyed folders and the root (older sources' kernels), and with ``orphans`` the keyed
    folders no installation marks; return the entries. The mark is written first, so that
    another installation pruning at the same moment never takes ``current`` for an orphan."""
    mark = _owner_mark(current)
    if mark.exists():
        return []
    mark.touch()
    stale = [e for e in installation_entries() if e.parent != current]
    _remove(stale, current.parent, keep=current, orphans=orphans)
    return stale


def _fallback_root() -> Path:
    """A per-user folder in the temporary directory, for when the cache root is unusable."""
    import tempfile

    user = os.getuid() if hasattr(os, "getuid") else os.environ.get("USERNAME", "user")
    return Path(tempfile.gettempdir()) / f"gaitscope-numba-{user}"


def apply() -> None:
    """Point numba at :func:`cache_dir` (and prune, :func:`prune`). When that folder cannot be
    made or written, a keyed folder of the same name in a per-user temporary folder: never
    numba's own unkeyed locations, where a changed callee would go unnoticed. A root the user
    chose (``$NUMBA_CACHE_DIR``) may hold other kernels: only this installation's entries are
    pruned there, no other folder."""
    user_root = bool(os.environ.get(ENV))
    folder = cache_dir()
    try:
        folder.mkdir(parents=True, exist_ok=True)
        prune(folder, orphans=not user_root)
    except OSError:
        folder = _fallback_root() / folder.name
        try:
            folder.mkdir(parents=True, exist_ok=True)
        except OSError:
            return
    os.environ[ENV] = str(folder)
    config = sys.modules.get("numba.core.config")
    if config is not None:  # numba imported before gaitscope: let it read the variable again
        config.reload_config()


class _BeforeNumba(importlib.abc.MetaPathFinder):
    """Runs :func:`apply` when ``numba`` is first looked for, then lets the others find it."""

    fired = False

    def find_spec(
        self, fullname: str, path: Sequence[str] | None, target: ModuleType | None = None
    ) -> importlib.machinery.ModuleSpec | None:
        if fullname == "numba" and not self.fired:
            self.fired = True
            apply()
        return None


_FINDER = _BeforeNumba()


def configure() -> None:
    """Choose numba's cache folder now if numba is loaded, else just before it loads (first in
    :data:`sys.meta_path`: run after the other finders' ``install``)."""
    if "numba" in sys.modules:
        apply()
    elif _FINDER not in sys.meta_path:
        sys.meta_path.insert(0, _FINDER)


def clear() -> list[Path]:
    """Delete this installation's compiled kernels under every key (and numba's in-tree ones);
    return the folders removed."""
    removed = installation_entries()
    _remove(removed, root_dir())
    for pattern in ("*.nbi", "*.nbc"):
        for stale in PACKAGE.rglob(f"__pycache__/{pattern}"):
            stale.unlink(missing_ok=True)
    return removed

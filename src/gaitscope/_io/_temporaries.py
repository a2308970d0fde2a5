"""The temporary files of atomic writes: created locked, and removed once their writer died.

A writer holds a lock on its temporary file while it lives (an open-file-description lock
where Linux has them: it survives the writing libraries opening and closing the file, and
does not clash with HDF5's own ``flock``; a POSIX lock elsewhere). A process killed mid-write
(SIGKILL, power cut) leaves its file behind, unlocked.
"""

from __future__ import annotations

import os
import re
import struct
import tempfile
import time
from pathlib import Path

from gaitscope._io._checks import reason
from gaitscope.exceptions import OutputError

try:
    import fcntl
except ImportError:  # pragma: no cover - Windows: no locks, so no cleaning of leftovers
    fcntl = None  # type: ignore[assignment]

#: Suffix of every temporary file (the pattern the cleaning removes, and only it).
TEMP_SUFFIX = ".gaitscope.tmp"
#: Bytes of the target's name kept in its temporary file's name (which must fit the limit).
_TEMP_NAME_BYTES = 100
_TEMP_PATTERN = re.compile(r"^\..*\.[a-z0-9_]{8}" + re.escape(TEMP_SUFFIX) + "$", re.DOTALL)
#: Seconds a leftover temporary file must have been left unmodified before it is removed.
STALE_AFTER_S = 60.0


def _lock(fd: int) -> None:
    """Lock the whole file open at ``fd`` for writing; OSError when another holds it."""
    assert fcntl is not None
    ofd = getattr(fcntl, "F_OFD_SETLK", None)
    if ofd is not None and struct.calcsize("P") == 8:
        # struct flock {short l_type, l_whence; off_t l_start, l_len; pid_t l_pid} (64-bit)
        fcntl.fcntl(fd, ofd, struct.pack("hhqqi4x", fcntl.F_WRLCK, os.SEEK_SET, 0, 0, 0))
    else:
        fcntl.lockf(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)


def create_temporary(target: Path) -> tuple[int, Path]:
    stem = os.fsencode(target.name)[:_TEMP_NAME_BYTES].decode(errors="ignore")
    try:
        fd, name = tempfile.mkstemp(prefix=f".{stem}.", suffix=TEMP_SUFFIX, dir=target.parent)
    except OSError as exc:
        raise OutputError(target.parent, f"cannot write in this folder ({reason(exc)})") from None
    if fcntl is not None:
        _lock(fd)  # a new file: nobody else holds it
    return fd, Path(name)


def create_temporary_at(target: str) -> tuple[int, str]:
    """:func:`create_temporary` in fewer steps, for a target whose folder exists (else
    FileNotFoundError) and a caller that maps the system's refusals itself: the file
    created (0666 less the umask) beside ``target`` under the same pattern, locked."""
    folder, name = os.path.split(target)
    stem = os.fsencode(name)[:_TEMP_NAME_BYTES].decode(errors="ignore")
    flags = os.O_RDWR | os.O_CREAT | os.O_EXCL | getattr(os, "O_CLOEXEC", 0)
    for _ in range(100):
        tmp = os.path.join(folder, f".{stem}.{os.urandom(4).hex()}{TEMP_SUFFIX}")
        try:
            fd = os.open(tmp, flags, 0o666)
        except FileExistsError:
            continue
        if fcntl is not None:
            try:
                _lock(fd)  # a new file: nobody else holds it
            except OSError:
                os.close(fd)
                os.unlink(tmp)
                raise
        return fd, tmp
    raise FileExistsError(f"{folder}: no free temporary name")


def remove_stale_temporaries(folder: str | Path, *, now: float | None = None) -> list[Path]:
    """Delete the temporary files that killed writers left in ``folder``; return them.

    A file is removed only if its name has :func:`atomic_path`'s pattern, it is a regular
    file, no live process holds its lock and it has not changed for :data:`STALE_AFTER_S`.
    """
    if fcntl is None:  # pragma: no cover - without locks a live writer cannot be told apart
        return []
    removed: list[Path] = []
    now = time.time() if now is None else now
    try:
        entries = list(os.scandir(folder))
    except OSError:
        return removed
    for entry in entries:
        if not _TEMP_PATTERN.match(entry.name):
            continue
        try:
            if not entry.is_file(follow_symlinks=False):
                continue
            if now - entry.stat(follow_symlinks=False).st_mtime < STALE_AFTER_S:
                continue
            fd = os.open(entry.path, os.O_RDWR | getattr(os, "O_NOFOLLOW", 0))
        except OSError:  # e.g. another user's file
            continue
        try:
            _lock(fd)  # fails while its writer lives
            os.unlink(entry.path)
            removed.append(Path(entry.path))
        except OSError:
            continue
        finally:
            os.close(fd)
    return removed

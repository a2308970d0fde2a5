"""Atomic writing: a hidden temporary file beside the target, flushed, then renamed."""

from __future__ import annotations

import contextlib
import os
from collections.abc import Iterator
from pathlib import Path
from typing import Any

from gaitscope._io._checks import OUTPUT_ERRNOS, check_target, reason
from gaitscope._io._interrupts import interrupts_recorded
from gaitscope._io._temporaries import (
    create_temporary,
    create_temporary_at,
    remove_stale_temporaries,
)
from gaitscope.exceptions import GaitScopeError, OutputError


def _umask() -> int:
    current = os.umask(0)
    os.umask(current)
    return current


def _make_folder(folder: Path) -> None:
    if os.path.isdir(folder):  # the usual case: one stat, not a refused mkdir and a stat
        return
    try:
        folder.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        place = Path(exc.filename) if exc.filename else folder
        raise OutputError(place, f"cannot create the folder ({reason(exc)})") from None


def _sync_folder(folder: Path) -> None:
    """Flush the folder's entries (the rename) to the disk, where the system allows it."""
    flags = os.O_RDONLY | getattr(os, "O_DIRECTORY", 0)
    try:
        fd = os.open(folder, flags)
    except OSError:  # e.g. Windows: folders cannot be opened
        return
    try:
        os.fsync(fd)
    except OSError:
        pass  # some file systems do not sync folders; the rename itself is still atomic
    finally:
        os.close(fd)


@contextlib.contextmanager
def atomic_path(
    target: str | Path,
    *,
    overwrite: bool = True,
    clean: bool = True,
    sync_folder: bool = True,
    sync_data: bool = True,
) -> Iterator[Path]:
    """Yield a temporary path beside ``target``; move it into place only on success.

    Parameters
    ----------
    target
        Final path of the file.
    overwrite
        When False and ``target`` exists, raise :class:`GaitScopeError` before writing.
    clean
        Remove the stale temporary files of killed writers from the target's folder first
        (:func:`remove_stale_temporaries`). A writer that cleans its folders itself, once,
        passes False (a study run: its recordings folder holds one file per recording).
    sync_folder
        Flush the folder's entry (the rename) to the disk after the rename. The data are
        flushed before it in any case; False suits a file whose loss in a power cut only
        means computing it again.
    sync_data
        Flush the data to the disk before the rename. False only for a file whose reader
        refuses it unless complete and whose loss only means computing it again (a study's
        outcome: JSON, unreadable when a power cut leaves it empty, cut short or with zeroed
        blocks, and its recording then pending); it implies ``sync_folder=False``.

    Raises
    ------
    OutputError
        The target is a folder, its name too long, a parent is a file, or the system refuses
        to create the folder or the file (permissions, read-only file system, full disk).
    """
    target = Path(target)
    check_target(target)
    if not overwrite and target.exists():
        raise GaitScopeError(f"{target}: already exists; pass --force to overwrite it")
    _make_folder(target.parent)
    if clean:
        remove_stale_temporaries(target.parent)
    fd, tmp = create_temporary(target)
    renamed = False
    try:
        with interrupts_recorded() as interrupts:
            yield tmp
        if interrupts:  # Ctrl-C that a library swallowed: stop here, the target untouched
            raise KeyboardInterrupt
        # mkstemp creates the file readable by its owner only; give it the usual permissions
        # (those of the file it replaces, else 0666 less the umask).
        try:
            mode = os.stat(target).st_mode & 0o777
        except FileNotFoundError:
            mode = 0o666 & ~_umask()
        os.chmod(tmp, mode)
        if sync_data:
            os.fsync(fd)  # the data reach the disk before the name points at them
        os.replace(tmp, target)
        renamed = True
        if sync_folder and sync_data:
            _sync_folder(target.parent)
    except OSError as exc:
        if exc.errno not in OUTPUT_ERRNOS:
            raise
        raise OutputError(target, f"cannot be written ({reason(exc)})") from None
    finally:
        if not renamed:  # a failed or interrupted write: its temporary file goes
            tmp.unlink(missing_ok=True)
        os.close(fd)


def write_whole_atomic(
    target: str, data: Any, *, sync_data: bool = True, sync_folder: bool = True
) -> None:
    """Write ``data`` (bytes or any buffer) to ``target`` atomically, as :func:`atomic_path`
    with a file written at once from memory: a locked temporary file beside the target
    (named as atomic_path's, so a killed writer's is removed the same way), the data
    written and flushed (unless ``sync_data=False``), renamed into place, the folder's entry
    flushed (when ``sync_folder`` and ``sync_data``); the mode of the file it replaces, else
    0666 less the umask; the folder created when missing.

    In fewer steps than :func:`atomic_path` (half its CPU time after a recording's
    analysis: a study writes two files per recording): no check of the target before
    writing — one only when the system refused the write, to say why
    (:func:`check_target`) — no cleaning of the folder (the caller cleans its folders once)
    and no recording of Ctrl-C (no library runs here that could swallow it).

    Raises
    ------
    OutputError
        As :func:`atomic_path`."""
    folder = os.path.dirname(target)
    renamed = False
    fd = -1
    tmp = ""
    try:
        try:
            fd, tmp = create_temporary_at(target)
        except FileNotFoundError:  # a new folder: made only for a target that can be a file
            check_target(Path(target))
            _make_folder(Path(folder))
            fd, tmp = create_temporary_at(target)
        try:
            mode = os.stat(target).st_mode & 0o777
        except FileNotFoundError:
            pass  # a new file: created with 0666 less the umask
        else:
            os.chmod(tmp, mode)
        view = memoryview(data).cast("B")
        while view:
            view = view[os.write(fd, view) :]
        if sync_data:
            os.fsync(fd)
        os.replace(tmp, target)
        renamed = True
        # closed here, not in ``finally``: an error the system defers to the close (a network
        # file system's) is the OutputError below, not a bare OSError (the temporary file
        # stays locked against the cleaner until it has its name)
        os.close(fd)
        fd = -1
        if sync_folder and sync_data:
            _sync_folder(Path(folder))
    except OSError as exc:
        if exc.errno in OUTPUT_ERRNOS:
            raise OutputError(Path(target), f"cannot be written ({reason(exc)})") from None
        refusal = _refusal(Path(target))  # a target that cannot be a file: said so
        if refusal is None:
            raise
        raise refusal from None
    finally:
        if fd >= 0:
            if not renamed:  # a failed or interrupted write: its temporary file goes
                with contextlib.suppress(FileNotFoundError):
                    os.unlink(tmp)
            os.close(fd)


def _refusal(target: Path) -> OutputError | None:
    """Why ``target`` cannot be a file (:func:`check_target`), or None."""
    try:
        check_target(target)
    except OutputError as exc:
        return exc
    return None


def write_bytes_atomic(target: str | Path, data: bytes, *, overwrite: bool = True) -> Path:
    """Write ``data`` to ``target`` atomically and return the path."""
    with atomic_path(target, overwrite=overwrite) as tmp:
        tmp.write_bytes(data)
    return Path(target)


def write_text_atomic(target: str | Path, text: str, *, overwrite: bool = True) -> Path:
    """Write ``text`` (UTF-8) to ``target`` atomically and return the path."""
    return write_bytes_atomic(target, text.encode("utf-8"), overwrite=overwrite)

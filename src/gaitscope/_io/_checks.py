"""What the system refuses to write, found before writing, and said in the user's words."""

from __future__ import annotations

import errno
import os
import tempfile
from collections.abc import Iterable
from pathlib import Path

from gaitscope.exceptions import OutputError

#: Errors of a write the user can act on (space, permissions, the file system).
OUTPUT_ERRNOS = {
    errno.ENOSPC,
    errno.EDQUOT,
    errno.EFBIG,
    errno.EROFS,
    errno.EACCES,
    errno.EPERM,
    errno.EIO,
}


def reason(exc: OSError) -> str:
    reasons = {
        errno.EACCES: "no permission to write there",
        errno.EPERM: "no permission to write there",
        errno.EROFS: "the file system is read-only",
        errno.ENOSPC: "no space left on the disk",
        errno.EDQUOT: "the disk quota is exhausted",
    }
    return reasons.get(exc.errno or 0, exc.strerror or str(exc))


def _name_max(folder: Path) -> int:
    """The longest file name (bytes) the nearest existing folder above ``folder`` allows."""
    for candidate in (folder, *folder.parents):
        try:
            if candidate.is_dir():
                return os.pathconf(candidate, "PC_NAME_MAX")
        except (OSError, ValueError, AttributeError):  # e.g. a too long name on the way
            continue
    return 255


def check_target(target: Path) -> None:
    """Refuse, before anything is computed or written, a target that cannot be a file."""
    limit = _name_max(target.parent)
    for depth, part in enumerate(target.parts, 1):
        size = len(os.fsencode(part))
        if size > limit:
            what = "file name" if depth == len(target.parts) else f"folder name {part[:40]!r}…"
            raise OutputError(target, f"the {what} is too long ({size} bytes; at most {limit})")
    if target.is_dir():
        raise OutputError(target, "is a folder; give the name of the file to write")
    for parent in target.parents:
        if parent.exists() or parent.is_symlink():
            if not parent.is_dir():
                raise OutputError(parent, "is a file, not a folder")
            break


def check_output(target: str | Path) -> None:
    """:func:`check_target`, and a real attempt to create a file where ``target`` will go
    (an unnamed temporary file, gone when closed): a command checks its outputs this way
    before the minutes of work whose result it could not save."""
    target = Path(target)
    check_target(target)
    folder = next(p for p in target.parents if p.is_dir())
    try:
        tempfile.TemporaryFile(dir=folder).close()
    except OSError as exc:
        raise OutputError(folder, f"cannot write in this folder ({reason(exc)})") from None


def refuse_overwriting_inputs(
    outputs: Iterable[str | Path | None], inputs: Iterable[str | Path | None]
) -> None:
    """Refuse, even when overwriting was allowed, an output that is one of the files the
    command reads (the recording, its device description, a configuration): ``--force``
    replaces an earlier output, never the raw data or the user's own files.

    Paths are compared as files (``os.path.samefile``: the same file under another name, a
    link or a relative path is the same), so only outputs and inputs that exist are compared.
    """
    sources = [Path(p) for p in inputs if p is not None and Path(p).is_file()]
    for out in outputs:
        if out is None or not Path(out).exists():
            continue
        for source in sources:
            try:
                same = os.path.samefile(out, source)
            except OSError:
                continue
            if same:
                raise OutputError(
                    out,
                    f"is a file this command reads ({source}); write the output to another file",
                )

"""Confining file access to the data roots: no ``..``, no absolute paths, no symlink escapes."""

from __future__ import annotations

from pathlib import Path, PurePosixPath

from gaitscope.exceptions import GaitScopeError


class PathNotAllowedError(GaitScopeError):
    """A requested path lies outside the folders the server may use."""


def inside(root: Path, relative: str) -> Path:
    """The file or folder ``relative`` (POSIX form) inside ``root``, resolved.

    Parameters
    ----------
    root
        A resolved folder (a data root, the workspace folder).
    relative
        Path relative to ``root``: ``""`` for the root itself, ``"ecnsole/gw02.csv"``.

    Raises
    ------
    PathNotAllowedError
        For absolute paths, ``..`` components, backslashes, NUL bytes, or a path that resolves
        (through symbolic links) outside ``root``.
    """
    if "\0" in relative or "\\" in relative:
        raise PathNotAllowedError(f"{relative!r}: invalid characters in the path")
    pure = PurePosixPath(relative)
    if pure.is_absolute() or (relative[:2].endswith(":")):
        raise PathNotAllowedError(
            f"{relative!r}: absolute paths are not allowed; give a relative path"
        )
    if any(part == ".." for part in pure.parts):
        raise PathNotAllowedError(f"{relative!r}: '..' is not allowed in paths")
    target = (root / pure).resolve()
    if target != root and root not in target.parents:
        raise PathNotAllowedError(f"{relative!r}: resolves outside the folder the server may read")
    return target


def relative_to_root(root: Path, path: Path) -> str:
    """``path`` relative to ``root`` in POSIX form (``""`` for the root)."""
    rel = path.resolve().relative_to(root)
    return "" if str(rel) == "." else rel.as_posix()


def safe_file_name(name: str, what: str = "file name") -> str:
    """A bare file name (no folders, no leading dot) or :class:`PathNotAllowedError`."""
    base = name.strip()
    if (
        not base
        or base in {".", ".."}
        or "/" in base
        or "\\" in base
        or "\0" in base
        or base.startswith(".")
        or len(base) > 200
    ):
        raise PathNotAllowedError(f"{name!r}: not a valid {what} (no folders, no leading dot)")
    return base

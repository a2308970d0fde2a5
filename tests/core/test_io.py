"""Atomic writes: all or nothing, usual permissions, no overwrite without consent."""

from __future__ import annotations

import errno
import os
import stat
from pathlib import Path

import pytest

from gaitscope._io import (
    TEMP_SUFFIX,
    atomic_path,
    remove_stale_temporaries,
    write_text_atomic,
    write_whole_atomic,
)
from gaitscope.exceptions import GaitScopeError, OutputError


def test_failed_write_leaves_nothing(tmp_path: Path) -> None:
    target = tmp_path / "out.csv"
    with pytest.raises(RuntimeError), atomic_path(target) as tmp:
        tmp.write_text("half")
        raise RuntimeError("disk full")
    assert list(tmp_path.iterdir()) == []


def test_existing_file_kept_without_consent(tmp_path: Path) -> None:
    target = write_text_atomic(tmp_path / "cal.yaml", "v1")
    with pytest.raises(GaitScopeError, match="already exists; pass --force"):
        write_text_atomic(target, "v2", overwrite=False)
    assert target.read_text() == "v1"
    write_text_atomic(target, "v2")
    assert target.read_text() == "v2"


def test_permissions_follow_the_umask_or_the_replaced_file(tmp_path: Path) -> None:
    old = os.umask(0o022)
    try:
        new = write_text_atomic(tmp_path / "a.txt", "x")
        assert stat.S_IMODE(new.stat().st_mode) == 0o644
        new.chmod(0o600)
        write_text_atomic(new, "y")
        assert stat.S_IMODE(new.stat().st_mode) == 0o600
    finally:
        os.umask(old)


# -- a file written at once from memory (a study's per-recording files) ---------------------


def test_a_whole_write_keeps_atomic_paths_guarantees(tmp_path: Path) -> None:
    """``write_whole_atomic``: the folder made, the data under the name, permissions from the
    umask or the replaced file, and nothing beside the file (its temporary renamed)."""
    old = os.umask(0o022)
    try:
        target = tmp_path / "recordings" / "r1.json"
        write_whole_atomic(str(target), memoryview(b"first"))
        assert target.read_bytes() == b"first"
        assert stat.S_IMODE(target.stat().st_mode) == 0o644
        target.chmod(0o600)
        write_whole_atomic(str(target), bytearray(b"second"), sync_data=False)
        assert target.read_bytes() == b"second"
        assert stat.S_IMODE(target.stat().st_mode) == 0o600
        assert os.listdir(target.parent) == ["r1.json"]
    finally:
        os.umask(old)


def test_a_whole_write_refused_leaves_the_old_file_and_no_temporary(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """A full disk at the flush: an OutputError naming the file, the old content kept, the
    temporary file gone; a parent that is a file: said so, as ``atomic_path`` says it."""
    target = tmp_path / "part.parquet"
    target.write_bytes(b"old")

    def full(fd: int) -> None:
        raise OSError(errno.ENOSPC, "No space left on device")

    monkeypatch.setattr(os, "fsync", full)
    with pytest.raises(OutputError, match="no space left on the disk") as caught:
        write_whole_atomic(str(target), b"new")
    assert str(target) in str(caught.value)
    monkeypatch.undo()
    assert target.read_bytes() == b"old"
    assert os.listdir(tmp_path) == ["part.parquet"]
    blocker = tmp_path / "recording=r1"
    blocker.write_text("not a folder")
    with pytest.raises(OutputError, match="is a file, not a folder"):
        write_whole_atomic(str(blocker / "k.parquet"), b"data")


def test_a_whole_write_refuses_a_too_long_name_before_making_its_folder(tmp_path: Path) -> None:
    """The name is refused before the missing folder is made: nothing is left behind."""
    target = tmp_path / "recording=r1" / ("x" * 300 + ".parquet")
    with pytest.raises(OutputError, match="file name is too long"):
        write_whole_atomic(str(target), b"data")
    assert os.listdir(tmp_path) == []


def test_a_whole_writes_temporary_file_is_locked_and_cleaned_as_atomic_paths(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """While it is written the temporary file has atomic_path's pattern and its lock: the
    cleaning of a folder leaves it alone (its writer lives), even when old enough."""
    target = tmp_path / "k.parquet"
    seen: list[list[Path]] = []
    real_fsync = os.fsync

    def fsync(fd: int) -> None:  # mid-write: the temporary file is there, written
        if seen:  # the folder's flush, after the rename
            real_fsync(fd)
            return
        (tmp,) = [p for p in tmp_path.iterdir() if p.name.endswith(TEMP_SUFFIX)]
        assert tmp.name.startswith(".k.parquet.")
        os.utime(tmp, (0, 0))  # as old as can be
        seen.append(remove_stale_temporaries(tmp_path))
        real_fsync(fd)

    monkeypatch.setattr(os, "fsync", fsync)
    write_whole_atomic(str(target), b"data")
    assert seen == [[]] and target.read_bytes() == b"data"

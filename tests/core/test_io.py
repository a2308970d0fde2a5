"""Atomic writes: all or nothing, usual permissions, no overwrite without consent."""

from __future__ import annotations

import os
import stat
from pathlib import Path

import pytest

from gaitscope._io import atomic_path, write_text_atomic
from gaitscope.exceptions import GaitScopeError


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

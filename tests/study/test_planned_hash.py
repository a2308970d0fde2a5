"""A task takes the hash planning made for its recording only while the file keeps the
stamp it was hashed with (size, modification and change times, inode)."""

from __future__ import annotations

import os
from pathlib import Path

import pytest

from gaitscope.simulate import write_demo_study
from gaitscope.study import load_study, plan_study


def _rewrite_keeping_size_and_mtime(path: Path) -> None:
    data = bytearray(path.read_bytes())
    st = path.stat()
    i = len(data.rstrip(b"\r\n")) - 1  # the last value's last digit (a sensor's, not time)
    assert data[i : i + 1].isdigit()
    data[i : i + 1] = b"9" if data[i : i + 1] != b"9" else b"8"
    path.write_bytes(bytes(data))
    os.utime(path, ns=(st.st_atime_ns, st.st_mtime_ns))


def test_a_task_takes_its_planned_hash_while_its_file_keeps_its_stamp(tmp_path: Path) -> None:
    """The reader does not hash the recording again in its task: the hash planning made is
    taken while the file's stamp (size, modification and change times, inode) is the one it
    was hashed with. A file rewritten since — even keeping its size and modification time,
    as ``cp -p`` or ``touch -r`` do — is hashed again and refused."""
    import dataclasses

    from gaitscope.exceptions import GaitScopeError
    from gaitscope.readers import file_stamp
    from gaitscope.study import analyse_recording

    study = write_demo_study(tmp_path / "s", 1, duration_s=15.0, seed=13)
    task = plan_study(load_study(study)).recordings[0].task
    path = Path(task.path)
    st = path.stat()
    assert task.stamp == (st.st_size, st.st_mtime_ns, st.st_ctime_ns, st.st_ino)
    assert task.stamp is not None and list(task.stamp) == file_stamp(path)
    # a hash that is not the file's, with the file's stamp: taken as given (not read again)
    other = dataclasses.replace(task, sha256="0" * 64)
    analyse_recording(other)
    with pytest.raises(GaitScopeError, match="the file changed since the study was planned"):
        analyse_recording(dataclasses.replace(other, stamp=None))  # hashed: refused
    _rewrite_keeping_size_and_mtime(path)  # the content changed, size and mtime did not
    assert path.stat().st_mtime_ns == st.st_mtime_ns and path.stat().st_size == st.st_size
    with pytest.raises(GaitScopeError, match="the file changed since the study was planned"):
        analyse_recording(task)  # its change time moved: hashed again, refused


def test_a_file_hashed_again_while_planning_gives_its_task_no_stamp(tmp_path: Path) -> None:
    """The hash cache's stamp belongs to the hash it was made with: a file rewritten between
    its hashing and its task's making (a copy in progress) is hashed again by the cache, and
    the task, holding the first hash, must not get the new stamp (its reader would take the
    old hash for the new content)."""
    from gaitscope.readers import file_stamp
    from gaitscope.study._hashes import HashCache

    path = tmp_path / "walk.bin"
    path.write_bytes(b"first content")
    cache = HashCache()
    first = cache.sha256(str(path))
    assert cache.stamp(str(path), first) is not None
    path.write_bytes(b"other content")
    second = cache.sha256(str(path))  # the file changed: hashed again
    assert second != first
    assert cache.stamp(str(path), first) is None
    assert cache.stamp(str(path), second) == tuple(file_stamp(path))

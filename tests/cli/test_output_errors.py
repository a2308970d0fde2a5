"""Outputs the system refuses are one message naming the path, exit 2, nothing written —
checked before the work (issue 12 C9: each of these was a traceback with exit 1)."""

from __future__ import annotations

import contextlib
import json
import os
import shutil
import stat
import tempfile
from collections.abc import Iterator
from pathlib import Path

import pytest

from gaitscope.simulate import simulate
from tests.cli.runner import invoke

#: The unprivileged user the read-only checks run as when the tests run as root (whom no
#: permission bit stops): nobody.
NOBODY = 65534


def refused(*args: str | Path) -> str:
    """Run the command; assert exit 2 and a one-line message; return the message."""
    result = invoke(*args)
    assert result.exit_code == 2, (result.stdout, result.stderr)
    assert result.stderr.startswith("error: ") and result.stderr.count("\n") == 1
    return result.stderr.removeprefix("error: ").rstrip("\n")


@pytest.fixture(scope="module")
def shared() -> Iterator[Path]:
    """A folder anyone may read (the read-only checks run as another user) holding a
    recording and a layout, with a sub-folder ``ro`` no one may write into."""
    root = Path(tempfile.mkdtemp(prefix="gaitscope-outputs-"))
    root.chmod(0o755)
    simulate("gaitwatch", 12.0, seed=9).write(root / "walk.mat", truth=False)
    (root / "layout.json").write_text(json.dumps({"figures": [{"cells": [["trunk/yaw/ekf"]]}]}))
    (root / "ro").mkdir(mode=0o555)
    (root / "ro").chmod(0o555)
    yield root
    (root / "ro").chmod(0o755)
    shutil.rmtree(root)


@contextlib.contextmanager
def unprivileged() -> Iterator[None]:
    """Run the block as a user the permission bits apply to (as root: as nobody)."""
    if os.geteuid() != 0:
        yield
        return
    os.seteuid(NOBODY)
    try:
        yield
    finally:
        os.seteuid(0)


@pytest.mark.parametrize(
    "args",
    [
        ["process", "{walk}", "--out", "{ro}/x.csv"],
        ["convert", "{walk}", "--out", "{ro}/x.parquet"],
        ["process", "{walk}", "--workspace", "{ro}/ws.gaitscope.json"],
        ["process", "{walk}", "--layout", "{layout}", "--figures", "{ro}/figures"],
        ["process", "{walk}", "--layout", "{layout}", "--figures", "{ro}/all.pdf"],
        ["simulate", "--duration", "10", "--out", "{ro}/sim.mat"],
    ],
)
def test_a_read_only_folder(shared: Path, args: list[str]) -> None:
    names = {"walk": shared / "walk.mat", "ro": shared / "ro", "layout": shared / "layout.json"}
    args = [a.format(**names) for a in args]
    with unprivileged():
        message = refused(*args)
    assert message == f"{shared / 'ro'}: cannot write in this folder (no permission to write there)"
    assert list((shared / "ro").iterdir()) == []


@pytest.fixture(scope="module")
def walk(tmp_path_factory: pytest.TempPathFactory) -> Path:
    path = tmp_path_factory.mktemp("walk") / "walk.mat"
    simulate("gaitwatch", 12.0, seed=9).write(path, truth=False)
    return path


def test_a_folder_given_as_the_file(tmp_path: Path, walk: Path) -> None:
    for name, command in (("out.csv", ["process", walk]), ("sim.mat", ["simulate"])):
        folder = tmp_path / name
        folder.mkdir()
        message = refused(*command, "--out", folder, "--force")
        assert message == f"{folder}: is a folder; give the name of the file to write"
        assert list(folder.iterdir()) == []


def test_a_parent_that_is_a_file(tmp_path: Path, walk: Path) -> None:
    (tmp_path / "notes.txt").write_text("keep")
    message = refused("process", walk, "--out", tmp_path / "notes.txt" / "x.csv")
    assert message == f"{tmp_path / 'notes.txt'}: is a file, not a folder"
    assert (tmp_path / "notes.txt").read_text() == "keep"


def test_a_name_longer_than_the_file_system_allows(tmp_path: Path, walk: Path) -> None:
    out = tmp_path / ("a" * 296 + ".csv")
    message = refused("process", walk, "--out", out)
    assert message == f"{out}: the file name is too long (300 bytes; at most 255)"
    out = tmp_path / ("b" * 300) / "x.csv"
    assert "the folder name 'bbbbbbbbbb" in refused("convert", walk, "--out", out)
    assert list(tmp_path.iterdir()) == []


@pytest.mark.skipif(not Path("/proc/version").is_file(), reason="needs Linux's /proc")
def test_a_folder_that_takes_no_new_files(walk: Path) -> None:
    message = refused("process", walk, "--out", "/proc/version.csv")
    assert message == "/proc: cannot write in this folder (No such file or directory)"


@pytest.mark.parametrize("value", ["nan", "inf", "-inf", "1e-9", "0", "2e6"])
def test_open_upload_limit(value: str) -> None:
    message = refused("open", "--no-browser", "--upload-limit", value)
    assert message.startswith("--upload-limit must be a number of MB from 0.001 to 1000000; got")


@pytest.mark.parametrize(("value", "bound"), [("70000", "less than"), ("-1", "greater than")])
def test_open_port(value: str, bound: str) -> None:
    result = invoke("open", "--no-browser", "--port", value)
    assert result.exit_code == 2 and "Traceback" not in result.stderr
    assert "Invalid value for '--port'" in result.stderr and bound in result.stderr


def test_a_layout_nested_100000_levels_deep(tmp_path: Path, walk: Path) -> None:
    layout = tmp_path / "layout.json"
    layout.write_text("[" * 100_000 + "]" * 100_000)
    message = refused("process", walk, "--layout", layout, "--figures", tmp_path / "figs")
    assert message == (
        f"{layout}: not valid JSON (nested too deeply to be read: line 1 column 1 (char 0))"
    )
    assert sorted(p.name for p in tmp_path.iterdir()) == ["layout.json"]


def test_output_checks_come_before_the_work(tmp_path: Path) -> None:
    """The refusal takes the time of reading the arguments, not of processing the file."""
    folder = tmp_path / "out.csv"
    folder.mkdir()
    # A recording that cannot be read: had the command read it first, this would be its error.
    bad = tmp_path / "bad.mat"
    bad.write_bytes(b"not a recording")
    assert refused("process", bad, "--out", folder).endswith(
        "is a folder; give the name of the file to write"
    )
    assert stat.S_ISDIR(folder.stat().st_mode)


def _digest(path: Path) -> str:
    import hashlib

    return hashlib.sha256(path.read_bytes()).hexdigest()


@pytest.mark.parametrize(
    "command",
    [
        ("process", "{rec}", "--out", "{rec}"),
        ("gait", "{rec}", "--out", "{rec}"),
        ("convert", "{rec}", "--out", "{rec}"),
        ("process", "{rec}", "--out", "{alias}"),  # the same file by another name
        ("gait", "{rec}", "--config", "{cfg}", "--out", "{csv}"),  # the CSV's sidecar
        ("process", "{rec}", "--layout", "{layout}", "--workspace", "{layout}"),
    ],
    ids=["process", "gait", "convert", "alias", "sidecar", "layout"],
)
def test_force_never_overwrites_an_input(tmp_path: Path, shared: Path, command: tuple) -> None:
    """--force replaces an earlier output, not the recording or a file the command reads:
    the raw data of a mistyped command were lost (a GaitWatch .mat overwritten by its own
    export could no longer be read)."""
    rec = tmp_path / "walk.mat"
    shutil.copy(shared / "walk.mat", rec)
    (tmp_path / "sub").mkdir()
    cfg = tmp_path / "strides.json"
    cfg.write_text("{}")
    layout = tmp_path / "layout.json"
    shutil.copy(shared / "layout.json", layout)
    names = {"rec": rec, "alias": tmp_path / "sub" / ".." / "walk.mat", "cfg": cfg,
             "csv": tmp_path / "strides.csv", "layout": layout}  # fmt: skip
    before = {p: _digest(p) for p in (rec, cfg, layout)}
    args = [part.format(**names) for part in command]
    message = refused(*args, "--force")
    assert "is a file this command reads" in message
    assert {p: _digest(p) for p in (rec, cfg, layout)} == before

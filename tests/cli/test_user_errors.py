"""User errors of ``gaitscope gait`` / ``process``: one message naming the file or the field,
exit 2, never a traceback; and what the reader found reaches the output."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from gaitscope.cli import run
from gaitscope.devices._registry import builtin_files
from gaitscope.simulate import simulate


@pytest.fixture(scope="module")
def walk(tmp_path_factory: pytest.TempPathFactory) -> Path:
    path = tmp_path_factory.mktemp("user-errors") / "walk.mat"
    simulate("gaitwatch", 20.0, seed=3).write(path)
    return path


def _err(capsys: pytest.CaptureFixture[str]) -> str:
    err = capsys.readouterr().err
    assert "Traceback" not in err
    return " ".join(err.replace("│", " ").split())


@pytest.mark.parametrize("encoding", ["utf-16", "utf-8-sig", "utf-8"])
def test_a_config_in_utf16_or_with_a_bom_is_read(
    walk: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str], encoding: str
) -> None:
    config = tmp_path / "gait.yaml"
    # "utf-16" writes a byte-order mark, as Windows' Notepad saves "Unicode"
    config.write_text("# Zürich\nbouts: {walking_bouts: {min_bout_strides: 7}}\n", encoding)
    assert run(["gait", str(walk), "--config", str(config), "--json"]) == 0
    used = json.loads(capsys.readouterr().out)["config"]["bouts"]["walking_bouts"]
    assert used["min_bout_strides"] == 7


def test_a_latin1_file_is_one_message_naming_it_and_the_byte(
    walk: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    text = "# Zürich\ngait: {}\n"
    at = text.index("ü")  # one byte a character before it: all ASCII
    processing = tmp_path / "latin1.yaml"
    processing.write_bytes(text.encode("latin-1"))
    assert run(["gait", str(walk), "--processing", str(processing)]) == 2
    expected = f"{processing} is not UTF-8 text (byte 0xfc at position {at}): save it as UTF-8"
    assert expected in _err(capsys)
    assert run(["gait", str(walk), "--config", str(processing)]) == 2
    assert expected in _err(capsys)
    # a device description, a Windows "ANSI" name in it
    name, builtin = next((n, t) for n, t in builtin_files() if n == "gaitwatch.yaml")
    device = tmp_path / name
    device.write_bytes(("# Lab Zürich\n" + builtin).encode("cp1252"))
    assert run(["gait", str(walk), "--device", str(device)]) == 2
    at = "# Lab Zürich".index("ü")
    assert f"{device} is not UTF-8 text (byte 0xfc at position {at})" in _err(capsys)


def test_utf16_without_its_mark_is_named_as_such(
    walk: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """UTF-16 saved without a byte-order mark gave a YAML parser's 'control characters are not
    allowed'; the message now says what the file is and what to do."""
    config = tmp_path / "gait.yaml"
    config.write_bytes("bouts: {walking_bouts: {min_bout_strides: 7}}\n".encode("utf-16-le"))
    assert run(["gait", str(walk), "--config", str(config)]) == 2
    err = _err(capsys)
    assert f"{config} looks like UTF-16 text without a byte-order mark: save it as UTF-8" in err


def test_a_folder_as_config_says_it_is_a_folder(
    walk: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    assert run(["gait", str(walk), "--config", str(tmp_path)]) == 2
    assert f"{tmp_path}: is a folder, not a gait configuration file" in _err(capsys)


def test_the_readers_warnings_reach_gait_text_and_json(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    card = tmp_path / "card.img"
    simulate("gaitwatch", 30.0, seed=4).write(card)
    data = card.read_bytes()
    cut = tmp_path / "cut.img"
    cut.write_bytes(data[: len(data) // 2 + 1])  # mid-block: the last block is incomplete
    assert run(["gait", str(cut), "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert "truncated" in [w["kind"] for w in out["recording_warnings"]]
    assert run(["gait", str(cut)]) == 0
    err = _err(capsys)
    assert "warning: recording (truncated): the image ends at byte" in err
    assert run(["process", str(cut)]) == 0
    assert "warning: recording (truncated): the image ends at byte" in _err(capsys)
    assert run(["gait", str(card), "--json"]) == 0  # the whole card: not truncated
    whole = json.loads(capsys.readouterr().out)["recording_warnings"]
    assert "truncated" not in [w["kind"] for w in whole]


@pytest.mark.parametrize(
    ("config", "expected"),
    [
        (
            "orientation: kff\n",
            "orientation: 'kff' is not an orientation algorithm; expected one of ",
        ),
        (
            "events: {legs: {shank_gyro: {}}}\n",
            "events: unknown segment 'legs'; expected one of foot, shank",
        ),
        ("bouts: {walking_bouts: {min_bout_strides: 0}}\n", "min_bout_strides"),
    ],
)
def test_a_bad_value_in_a_config_file_names_the_file_and_the_field(
    walk: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str], config: str, expected: str
) -> None:
    path = tmp_path / "gait.yaml"
    path.write_text(config, "utf-8")
    assert run(["gait", str(walk), "--config", str(path)]) == 2
    err = _err(capsys)
    assert f"error: {path}: " in err and expected in err
    processing = tmp_path / "processing.yaml"  # the same as a processing file's gait section
    processing.write_text("gait:\n" + "".join(f"  {line}\n" for line in config.splitlines()))
    assert run(["gait", str(walk), "--processing", str(processing)]) == 2
    err = _err(capsys)
    assert f"error: {processing} 'gait': " in err and expected in err


def test_an_orientation_not_computed_is_a_note_naming_it(
    walk: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    path = tmp_path / "gait.yaml"
    path.write_text("orientation: mahony\n", "utf-8")  # an algorithm no unit runs by default
    assert run(["gait", str(walk), "--config", str(path), "--json"]) == 0
    warnings = json.loads(capsys.readouterr().out)["warnings"]
    assert any("orientation mahony was not computed for it" in w for w in warnings), warnings


def test_a_crossed_range_from_the_options_is_refused(
    walk: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    args = ["--walking-bouts.min-stride-s", "2", "--walking-bouts.max-stride-s", "1"]
    assert run(["gait", str(walk), *args]) == 2
    expected = "parameter 'min_stride_s' (2 s) must be below 'max_stride_s' (1 s)"
    assert expected in _err(capsys)


def test_swings_refused_for_their_length_say_so(
    walk: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    assert run(["gait", str(walk), "--shank-gyro.max-swing-s", "0.25", "--json"]) == 0
    warnings = json.loads(capsys.readouterr().out)["warnings"]
    length = [w for w in warnings if "(min_swing_s, max_swing_s)" in w]
    assert length and all("longer" in w for w in length), warnings
    assert not any("no swing of at least" in w for w in warnings), warnings


@pytest.mark.parametrize("command", ["gait", "process"])
def test_an_existing_json_beside_a_csv_is_said_to_be_the_sidecar(
    walk: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str], command: str
) -> None:
    mine = tmp_path / "s022.json"
    mine.write_text('{"my": "capture"}', "utf-8")  # the user's own --json capture
    out = tmp_path / "s022.csv"
    assert run([command, str(walk), "--out", str(out)]) == 2
    err = _err(capsys)
    assert f"{mine}: already exists, and it is where the CSV export writes its metadata" in err
    assert "--csv-metadata embed" in err and "another name" in err
    assert mine.read_text("utf-8") == '{"my": "capture"}' and not out.exists()
    assert run([command, str(walk), "--out", str(out), "--csv-metadata", "embed"]) == 0
    assert out.exists() and mine.read_text("utf-8") == '{"my": "capture"}'


def test_a_latin1_layout_is_one_message(
    walk: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    layout = tmp_path / "layout.json"
    text = '{"title": "Zürich", "figures": []}'
    layout.write_bytes(text.encode("latin-1"))
    args = ["--layout", str(layout), "--figures", str(tmp_path / "f.pdf")]
    assert run(["process", str(walk), *args]) == 2
    at = text.index("ü")
    assert f"{layout} is not UTF-8 text (byte 0xfc at position {at})" in _err(capsys)


def test_dead_channels_are_said_once(data_dir: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """insoles_subj11_01.csv's dead IMUs: the reader's flag and the processing's note said the
    same for each sensor (12 lines for 6 sensors); the processing's note alone stays."""
    from tests.conftest import require

    path = require(data_dir / "ecnsole" / "insoles_subj11_01.csv")
    assert run(["gait", str(path)]) == 0
    lines = capsys.readouterr().err.splitlines()
    assert not [x for x in lines if "recording (dead_channel)" in x]
    dead = [x for x in lines if "constant over the whole recording (dead)" in x]
    assert len(dead) == 6, dead  # acc, gyr and mag of both feet

"""ECnsole insole CSVs: the real recordings of the lab's treadmill study and edge cases."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

import gaitscope
from gaitscope.exceptions import ReadError
from tests.conftest import require

HEADER = (
    "Time,PD1,PD2,PD3,PD4,GDX,GDY,GDZ,ADX,ADY,ADZ,HDX,HDY,HDZ,"
    "PI1,PI2,PI3,PI4,GIX,GIY,GIZ,AIX,AIY,AIZ,HIX,HIY,HIZ"
)


def _file_rows(path: Path) -> np.ndarray:
    return np.loadtxt(path, delimiter=",", skiprows=1)


def test_gw02_time_wrap_and_gaps(data_dir: Path) -> None:
    path = require(data_dir / "ecnsole" / "gw02.csv")
    rows = _file_rows(path)
    rec = gaitscope.read(path)
    assert rec.device.id == "ecnsole" and rec.fs == 20.0
    assert rec.n_samples == rows.shape[0]
    # Unwrapped 16-bit millisecond counter: the file's own steps, made positive.
    steps_ms = np.diff(rows[:, 0])
    steps_ms[steps_ms < 0] += 65536
    np.testing.assert_allclose(np.diff(rec.time), steps_ms / 1000.0)
    (wrap,) = rec.flags("counter_wrap")
    assert wrap.count == 1 and "65500 -> 14" in wrap.message
    (gap,) = rec.flags("gap")
    assert gap.count == int(np.sum(steps_ms > 75))
    assert "150 ms" in gap.message and "250 ms" in gap.message
    assert rec.duration == pytest.approx(80, abs=1.5)
    # Channel map: right foot is D, left foot is I; body x is the chip's Y, body y its X
    # (raw counts are never flipped; the signs live in the description).
    np.testing.assert_array_equal(rec.raw("right_foot", "gyr")["x"], rows[:, 6])
    np.testing.assert_array_equal(rec.raw("right_foot", "gyr")["y"], rows[:, 5])
    np.testing.assert_array_equal(rec.raw("left_foot", "acc")["z"], rows[:, 23])
    np.testing.assert_array_equal(rec.raw("left_foot", "pressure")["heel"], rows[:, 17])
    assert not rec.dead_channels()


def _onsets(x: np.ndarray, threshold: float) -> np.ndarray:
    above = x > threshold
    return np.flatnonzero(above[1:] & ~above[:-1]) + 1


def test_heel_cell_loads_first_at_contact(data_dir: Path) -> None:
    """PD4/PI4 are the heel: in each step the heel cell rises before the hallux cell."""
    rec = gaitscope.read(require(data_dir / "ecnsole" / "gw02.csv"))
    for unit in ("right_foot", "left_foot"):
        p = rec.raw(unit, "pressure")
        assert p.axes == ("hallux", "met1", "met5", "heel")
        heel, hallux = p["heel"].astype(float), p["hallux"].astype(float)
        walking = (rec.time > 15) & (rec.time < 62)
        heel_on = _onsets(np.where(walking, heel, 0), np.median(heel) + 60)
        hallux_on = _onsets(np.where(walking, hallux, 0), np.median(hallux) + 30)
        assert len(heel_on) > 20
        # For every heel strike, the next hallux onset follows within a stance (< 1 s).
        lead = [hallux_on[hallux_on > h][0] - h for h in heel_on if np.any(hallux_on > h)]
        assert np.median(lead) > 0 and np.mean(np.array(lead) < 20) > 0.9


def test_insole_axes_follow_the_body_convention(data_dir: Path) -> None:
    """Standing still: calibrated z reads -1 g (Z down); at push-off, toes down, x < 0."""
    import gaitscope.pipeline as pipeline

    rec = gaitscope.read(require(data_dir / "ecnsole" / "gw02.csv"))
    only_acc = {"orientation": {"right_foot": {"acc": {}}, "left_foot": {"acc": {}}}}
    res = pipeline.process(rec, only_acc)
    standing = rec.time < 3
    for unit in ("right_foot", "left_foot"):
        z = res.signal(f"{unit}/acc/z/cal").values
        assert np.mean(z[standing]) == pytest.approx(-1.0, abs=0.05)
        p = rec.raw(unit, "pressure")
        hallux = p["hallux"] - np.percentile(p["hallux"], 20)
        heel = p["heel"] - np.percentile(p["heel"], 20)
        push = (rec.time > 15) & (rec.time < 62) & (hallux > 40) & (heel < 15)
        pitch = res.signal(f"{unit}/pitch/acc").values
        assert push.sum() > 50
        assert np.mean(pitch[push]) < np.mean(pitch[standing]) - 3  # toes down at push-off


def test_dead_imus_are_flagged_and_pressure_kept(data_dir: Path) -> None:
    path = require(data_dir / "ecnsole" / "insoles_subj11_01.csv")
    rec = gaitscope.read(path)
    dead = rec.dead_channels()
    for unit in ("right_foot", "left_foot"):
        for sensor in ("acc", "gyr", "mag"):
            assert {(unit, sensor, a) for a in "xyz"} <= dead
        assert not any(d[:2] == (unit, "pressure") for d in dead)
        load = np.asarray(rec.raw(unit, "pressure")).sum(axis=1)
        assert np.ptp(load) > 250  # the cells carry the steps
    assert len(rec.flags("dead_channel")) == 6
    assert rec.duration == pytest.approx(91, abs=1.0)


def _write(tmp_path: Path, rows: list[str], name: str = "rec.csv") -> Path:
    path = tmp_path / name
    path.write_text(HEADER + "\n" + "\n".join(rows) + "\n")
    return path


def _row(t: int, v: int = 1) -> str:
    return ",".join([str(t)] + [str(v)] * 26)


def test_repeated_time_stamps(tmp_path: Path) -> None:
    rows = [_row(0), _row(50), _row(50), _row(100, 2), _row(100, 3), _row(150), _row(200)]
    rec = gaitscope.read(_write(tmp_path, rows))
    # Row 3 duplicates row 2 exactly: dropped. Row 5 repeats 100 ms with new values: kept
    # midway between 100 and 150 ms.
    np.testing.assert_allclose(rec.time, [0, 0.05, 0.1, 0.125, 0.15, 0.2])
    np.testing.assert_array_equal(rec.raw("right_foot", "acc")["x"], [1, 1, 2, 3, 1, 1])
    (flag,) = rec.flags("repeated_timestamp")
    assert flag.count == 2
    assert "1 duplicate row dropped" in flag.message
    assert "1 distinct row kept at the time midway" in flag.message


def test_gap_messages_count_in_words(tmp_path: Path) -> None:
    # one gap of one missing sample (a 100 ms step at 50 ms), then two gaps of 3 samples
    one = [_row(0), _row(50), _row(150), _row(200), _row(250), _row(300)]
    (flag,) = gaitscope.read(_write(tmp_path, one, "one.csv")).flags("gap")
    assert flag.message.startswith("1 gap where about 1 sample was dropped (steps of 100 ms")
    two = [_row(0), _row(50), _row(100), _row(250), _row(300), _row(450), _row(500)]
    (flag,) = gaitscope.read(_write(tmp_path, two, "two.csv")).flags("gap")
    assert flag.message.startswith("2 gaps where about 4 samples were dropped")
    assert "(s)" not in flag.message


def test_non_numeric_cell_names_line_and_column(tmp_path: Path) -> None:
    rows = [_row(0), _row(50), _row(100).replace(",1,1,1", ",1,abc,1", 1)]
    with pytest.raises(ReadError, match=r"line 4\): column 'PD2': 'abc' is not a number"):
        gaitscope.read(_write(tmp_path, rows))


def test_ragged_row(tmp_path: Path) -> None:
    rows = [_row(0), "50,1,2", _row(100)]
    with pytest.raises(ReadError, match=r"line 3\): expected 27 cells, found 3"):
        gaitscope.read(_write(tmp_path, rows))


def test_a_last_line_cut_off_is_dropped_with_a_truncated_flag(tmp_path: Path) -> None:
    """A logger losing power mid-write: the file ends inside its last line (no line end)."""
    rows = [_row(t, 1 + t // 50) for t in range(0, 500, 50)]
    path = tmp_path / "cut.csv"
    path.write_text(HEADER + "\n" + "\n".join(rows) + "\n" + _row(500, 99)[:20])
    rec = gaitscope.read(path)
    assert rec.n_samples == 10
    np.testing.assert_allclose(rec.time, np.arange(10) * 0.05)
    assert np.array_equal(rec.raw("right_foot", "pressure").values[:, 0], np.arange(1, 11))
    (flag,) = rec.flags("truncated")
    assert flag.message == (
        "the file ends inside line 12 (7 of its 27 cells, no line end: cut off while being "
        "written?): that line was dropped and the 10 complete rows before it were read"
    )


def test_a_short_line_is_refused_in_the_middle_or_with_its_line_end(tmp_path: Path) -> None:
    rows = [_row(0), _row(50), _row(100)]
    with pytest.raises(ReadError, match=r"line 3\): expected 27 cells, found 3"):
        gaitscope.read(_write(tmp_path, [rows[0], "50,1,2", rows[2]]))
    # complete but for its last line, which has its line end: not cut off while written
    with pytest.raises(ReadError, match=r"line 4\): expected 27 cells, found 3"):
        gaitscope.read(_write(tmp_path, [rows[0], rows[1], "100,1,2"], "end.csv"))
    # a full last line without a line end is read whole
    path = tmp_path / "full.csv"
    path.write_text(HEADER + "\n" + "\n".join(rows))
    rec = gaitscope.read(path)
    assert rec.n_samples == 3 and not rec.flags("truncated")


def test_backwards_time_is_refused(tmp_path: Path) -> None:
    rows = [_row(0), _row(50), _row(30000), _row(100)]
    with pytest.raises(
        ReadError,
        match=r"\(line 4\): time is not monotonic or has an implausible jump: 50 -> 30000",
    ):
        gaitscope.read(_write(tmp_path, rows))


def test_header_only(tmp_path: Path) -> None:
    with pytest.raises(ReadError, match="no data rows"):
        gaitscope.read(_write(tmp_path, []), "ecnsole")


def test_a_semicolon_export_names_the_delimiter(tmp_path: Path) -> None:
    path = tmp_path / "semi.csv"
    row = ";".join(["0"] + ["1"] * 26)
    path.write_text(HEADER.replace(",", ";") + "\n" + row + "\n", encoding="utf-8")
    with pytest.raises(ReadError) as raised:
        gaitscope.read(path, device="ecnsole")
    assert "its first line is separated by ';', not ','" in str(raised.value)

"""Wagyromag pitch-rig CSVs (the lab's MIMU): ';'-separated, trailing ';', 0-99 counter."""

from __future__ import annotations

from pathlib import Path

import numpy as np

import gaitscope
from tests.conftest import require


def test_pitch_rig_file(data_dir: Path) -> None:
    path = require(data_dir / "wagyromag_pitch" / "pitch_fast_slow_01.CSV")
    lines = path.read_text().splitlines()
    assert lines[0].startswith("WAGYRO;")
    rows = np.array([[int(c) for c in ln.rstrip(";").split(";")] for ln in lines[2:] if ln.strip()])
    rec = gaitscope.read(path)
    assert rec.device.id == "wagyromag" and rec.fs == 40.0
    assert rec.n_samples == rows.shape[0]
    np.testing.assert_allclose(rec.time, np.arange(rows.shape[0]) / 40.0)
    np.testing.assert_array_equal(rec.raw("imu", "acc")["x"], rows[:, 1])
    np.testing.assert_array_equal(rec.raw("imu", "gyr")["z"], rows[:, 6])
    np.testing.assert_array_equal(rec.raw("imu", "mag")["y"], rows[:, 8])
    ref = rec.raw("imu", "reference")
    assert ref.axes == ("angle",)
    np.testing.assert_array_equal(ref["angle"], rows[:, 12])
    assert rec.raw("imu", "aux").axes == ("temperature", "battery")
    (wrap,) = rec.flags("counter_wrap")
    assert wrap.count == int(np.sum(np.diff(rows[:, 0]) < 0))
    assert not rec.flags("gap") and not rec.flags("saturation")


def test_every_rig_file_reads(data_dir: Path) -> None:
    files = sorted((data_dir / "wagyromag_pitch").glob("pitch_fast_slow_*.CSV"))
    assert len(files) == 8
    for f in files:
        rec = gaitscope.read(f)
        raw = np.asarray(rec.raw("imu", "acc"))
        assert raw.min() >= 0 and raw.max() <= 1023

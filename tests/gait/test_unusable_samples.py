"""Runs of samples the reader found impossible (NaN in the file, or outside the sensor's range)
are unusable: calibration bridges them with a straight line, so a stride spanning one is
excluded with the documented reason, and its neighbours keep the values they have without the
run (issue 14 §6: never a wrong number)."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np
import pytest
import scipy.io

import gaitscope
from gaitscope import process
from gaitscope.gait import GaitResult, analyse
from gaitscope.gait._inputs import unusable_mask
from gaitscope.pipeline import Result
from gaitscope.recording import Recording, SensorArray
from gaitscope.simulate import GroundTruth
from tests.conftest import require
from tests.gait.datasets import UNISS_DEVICE_FILE, uniss_dir

#: Strides closer than this (s) to a run of unusable samples: a run's margin (0.1 s) and a
#: stride's (0.05 s).
NEAR_S = 0.15


def test_only_runs_longer_than_a_spike_are_unusable() -> None:
    time = np.arange(100) / 100.0
    bad = np.zeros(100, dtype=bool)
    bad[10:15] = True  # 5 samples: a spike the reader's scan sees (half window 5)
    bad[50:56] = True  # 6 samples: not a spike
    mask = unusable_mask(bad, time, margin_s=0.02)
    assert not mask[:40].any()
    assert np.array_equal(np.flatnonzero(mask), np.arange(48, 58))


def _compare(clean: GaitResult, damaged: GaitResult, t0: float, t1: float, side: str) -> None:
    """The strides of ``side`` spanning [t0, t1] are excluded as unusable; every other stride
    is the clean recording's (its stride length may be absent, never different)."""
    a, b = clean.strides, damaged.strides
    near = (b["ic_s"] < t1 + NEAR_S) & (b["next_ic_s"] > t0 - NEAR_S)
    spanning = near & (b["side"] == side)
    assert spanning.any()
    assert b["excluded"][spanning].all()
    assert set(b["reason"][spanning]) == {f"gap or unusable samples in {side.title()} Shank"}
    assert np.isnan(b["stride_time"][spanning]).all()
    key = {(s, round(t, 3)): i for i, (s, t) in enumerate(zip(a["side"], a["ic_s"], strict=True))}
    others = np.flatnonzero(~spanning)
    assert others.size > 20
    for i in others:
        j = key[(b["side"][i], round(b["ic_s"][i], 3))]
        assert b["excluded"][i] == a["excluded"][j], (b["ic_s"][i], b["reason"][i])
        for name in ("next_ic_s", "stride_time", "stance_pct", "swing_time"):
            assert b[name][i] == pytest.approx(a[name][j], abs=1e-6, nan_ok=True), name
        length = b["stride_length"][i]
        assert np.isnan(length) or length == pytest.approx(a["stride_length"][j], abs=1e-4)


@pytest.fixture(scope="module")
def clean_s001() -> GaitResult:
    """UNISS-UNIGE S001 as shared, analysed with the defaults."""
    source = require(uniss_dir() / "S001-dataMIMU.mat")
    return analyse(process(gaitscope.read(source, UNISS_DEVICE_FILE)))


@pytest.mark.realdata
@pytest.mark.parametrize("seconds", [0.5, 2.0])
def test_a_nan_run_in_a_real_shank_excludes_the_strides_across_it(
    tmp_path: Path, seconds: float, clean_s001: GaitResult
) -> None:
    """UNISS-UNIGE S001 with its right shank NaN from 45 s: before, the 0.5-s run merged two
    strides into one measured 1.8-s stride (right stride time 0.93 ± 0.02 s became
    0.95 ± 0.14 s), the stride before it read 0.85 m (1.27 m) and the healthy left stride
    across it was excluded; the 2-s run's stride was excluded as too long."""
    source = require(uniss_dir() / "S001-dataMIMU.mat")
    mat = scipy.io.loadmat(source)
    fs = float(np.squeeze(mat["MIMU"]["Fs"][0, 0]))
    shank = mat["MIMU"]["RightShank"][0, 0]
    i0, i1 = round(45.0 * fs), round((45.0 + seconds) * fs)
    for sensor in ("acc", "gyr", "mag"):
        shank[sensor][0, 0][i0:i1] = np.nan
    damaged_file = tmp_path / "S001-nan.mat"
    scipy.io.savemat(damaged_file, {k: v for k, v in mat.items() if not k.startswith("__")})
    clean = clean_s001
    damaged = analyse(process(gaitscope.read(damaged_file, UNISS_DEVICE_FILE)))
    t0, t1 = i0 / fs, (i1 - 1) / fs
    _compare(clean, damaged, t0, t1, "right")
    # the left strides across the run are measured, as without it
    st = damaged.strides
    left = (st["side"] == "left") & (st["ic_s"] < t1) & (st["next_ic_s"] > t0)
    assert left.any() and not st["excluded"][left].any()
    # the straight summary of the right side is the clean one's without the lost strides
    right_time = damaged.strides["stride_time"][
        (st["side"] == "right") & ~st["excluded"] & ~st["turning"]
    ]
    assert np.std(right_time) < 0.03  # 0.019 s without the run; 0.140 s with the merged one


def _with_nan(rec: Recording, unit: str, rows: np.ndarray) -> Recording:
    """``rec`` with ``unit``'s accelerometer and gyroscope NaN at ``rows``, flagged as the
    reader flags impossible samples (its spike masks)."""
    sensors: dict[tuple[str, str], SensorArray] = {}
    spikes: dict[tuple[str, str], np.ndarray] = {}
    for u in rec.units:
        for s in rec.sensors(u):
            raw = rec.raw(u, s)
            values = np.array(raw.values, dtype=np.float64)
            if u == unit and s in ("acc", "gyr"):
                values[rows] = np.nan
                spikes[(u, s)] = ~np.isfinite(values)
            sensors[(u, s)] = SensorArray(u, s, raw.axes, values, raw.raw_unit)
    meta = dataclasses.replace(rec.metadata, sha256=f"{rec.metadata.sha256}-nan-run")
    return Recording(rec.device, rec.time, sensors, meta, rec.fs, spikes=spikes)


def test_a_nan_run_in_a_simulated_shank_excludes_the_strides_across_it(
    walk: tuple[GroundTruth, Result], walk_gait: GaitResult
) -> None:
    _, result = walk
    rec = result.recording
    st = walk_gait.strides
    # 0.4 s of the right shank inside a measured straight right stride in the middle
    mid = np.flatnonzero((st["side"] == "right") & ~st["excluded"] & ~st["turning"])
    k = mid[mid.shape[0] // 2]
    t0 = st["ic_s"][k] + 0.3 * st["stride_time"][k]
    rows = np.flatnonzero((rec.time >= t0) & (rec.time < t0 + 0.4))
    damaged = analyse(process(_with_nan(rec, "right_shank", rows)))
    _compare(walk_gait, damaged, rec.time[rows[0]], rec.time[rows[-1]], "right")


def test_the_raw_rows_scan_finds_every_non_finite_row() -> None:
    """``_nonfinite_rows`` (its all-finite pass first, then the rows) against NumPy's
    ``~isfinite(v).all(axis=1)``: none, one, many, NaN, ±inf, empty and one-column arrays."""
    from gaitscope.gait._inputs import _nonfinite_rows

    rng = np.random.default_rng(5)
    for n, k in ((0, 3), (1, 3), (7, 1), (500, 3), (8_600, 3), (33, 6)):
        for bad in (0, 1, 5, n):
            v = rng.normal(size=(n, k))
            if n:
                rows, cols = rng.integers(0, n, bad), rng.integers(0, k, bad)
                v[rows, cols] = rng.choice([np.nan, np.inf, -np.inf], bad)
            out, found = _nonfinite_rows(np.ascontiguousarray(v))
            want = ~np.isfinite(v).all(axis=1)
            assert np.array_equal(out, want) and found == bool(want.any())

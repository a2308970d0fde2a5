"""The EKF of a unit reads its calibrated °/s and g columns in place, converting each value
as it reads it: the same quaternions, to the bit, as from the SI copies the other 3-D
algorithms get, without the three (N, 3) copies."""

from __future__ import annotations

import tracemalloc
from typing import Any

import numpy as np
import pytest

from gaitscope.constants import STANDARD_GRAVITY
from gaitscope.orientation import SegmentSignals, apply, get_algorithm
from gaitscope.orientation.core.imu import prepare_imu, prepare_scaled_imu
from gaitscope.orientation.core.orientation_unit import DEG, orientation_runner

N = 100_000


def _frozen(rows: np.ndarray) -> dict[str, np.ndarray]:
    """A column-major sensor as calibration leaves it: the axes are the rows of one frozen
    (3, N) buffer."""
    buffer = np.ascontiguousarray(rows, dtype=np.float64)
    buffer.setflags(write=False)
    return dict(zip(("x", "y", "z"), buffer, strict=True))


def _trunk(mag_dead: bool = False) -> SegmentSignals:
    gen = np.random.default_rng(21)
    t = np.arange(N) / 200.0
    gyr = 40.0 * np.sin([t, 1.3 * t, 0.7 * t]) + gen.normal(0, 0.5, (3, N))  # °/s
    acc = np.array([0.1 * np.sin(t), 0.05 * np.cos(t), -np.ones(N)]) + gen.normal(0, 0.02, (3, N))
    mag = np.array([0.3, 0.02, 0.4])[:, None] + gen.normal(0, 0.01, (3, N))
    gyr[:, 500] = np.nan  # a skipped sample
    acc[:, 900] = 0.0  # no direction
    acc[1, 1200] = np.inf
    mag[:, 700] = np.nan
    if mag_dead:
        mag[:] = np.nan
    return SegmentSignals(
        fs=200.0, segment="trunk", unit="trunk",
        gyr=_frozen(gyr), acc=_frozen(acc), mag=_frozen(mag),
    )  # fmt: skip


def _params() -> dict[str, Any]:
    return {p.name: p.default for p in get_algorithm("ekf").params}


@pytest.mark.parametrize("mag_dead", [False, True])
def test_the_ekf_on_the_columns_is_the_ekf_on_si_copies_to_the_bit(mag_dead: bool) -> None:
    signals = _trunk(mag_dead)
    in_place = apply("ekf", signals, _params())
    copies = orientation_runner("ekf")(signals, _params())  # the generic runner: SI copies
    np.testing.assert_array_equal(in_place.quat, copies.quat)
    for name in ("yaw", "pitch", "roll"):
        np.testing.assert_array_equal(in_place.angles[name], copies.angles[name])
    np.testing.assert_array_equal(in_place.flags["skipped"], copies.flags["skipped"])
    assert np.isnan(in_place.quat[500]).all() and in_place.flags["skipped"][[500, 700, 900]].all()


def test_the_scaled_checks_are_those_of_the_si_copies() -> None:
    signals = _trunk()
    gyr, acc, mag = (signals.columns(s) for s in ("gyr", "acc", "mag"))
    scaled = prepare_scaled_imu("ekf", gyr, acc, mag, 200.0, DEG, STANDARD_GRAVITY)
    assert scaled is not None
    si = prepare_imu("ekf", signals.vector("gyr") * DEG, acc * STANDARD_GRAVITY, mag, 200.0)
    for field in ("gyr_ok", "acc_ok", "mag_ok", "q0"):
        np.testing.assert_array_equal(getattr(scaled, field), getattr(si, field))
    assert not scaled.acc_ok[[900, 1200]].any() and not scaled.gyr_ok[500]
    # the arrays are the calibrated buffers themselves
    for view, sensor in ((scaled.gyr, "gyr"), (scaled.acc, "acc"), (scaled.mag, "mag")):
        assert np.shares_memory(view, signals.axis(sensor, "x"))
    dead = mag * np.nan
    assert prepare_scaled_imu("ekf", gyr, acc, dead, 200.0, DEG, STANDARD_GRAVITY) is None


def test_the_ekf_on_the_columns_makes_no_si_copies() -> None:
    signals = _trunk()
    runs = {
        "in place": lambda: apply("ekf", signals, _params()),
        "copies": lambda: orientation_runner("ekf")(signals, _params()),
    }
    peaks = {}
    for name, run in runs.items():
        run()  # kernels loaded
        tracemalloc.start()
        run()
        peaks[name] = tracemalloc.get_traced_memory()[1]
        tracemalloc.stop()
    copy = N * 3 * 8  # one (N, 3) float64 array
    assert peaks["copies"] - peaks["in place"] >= 2.5 * copy, peaks

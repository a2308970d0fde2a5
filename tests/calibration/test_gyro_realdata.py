"""Gyroscope fit on hand-made 360° turns with bursty time stamps (sunsided set 1)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from gaitscope.calibration import fit_gyro
from tests.calibration.realdata import sunsided

pytestmark = pytest.mark.realdata

# (session, gyroscope column, device sign): the README says the MPU6050's X axis is flipped
SESSIONS = [
    ("rotate-360ccw-around-x-pointing-forward", 0, -1),
    ("rotate-360ccw-around-y-pointing-left", 1, 1),
    ("rotate-360ccw-around-z-pointing-up", 2, 1),
]


@pytest.mark.parametrize(("session", "column", "sign"), SESSIONS)
def test_both_counter_clockwise_turns_are_found(
    data_dir: Path, session: str, column: int, sign: int
) -> None:
    t, gyr = sunsided(data_dir, session, "gyr")
    assert np.median(np.diff(t)) < 0.5 * np.mean(np.diff(t))  # bursty: the median step misleads
    cal = fit_gyro(gyr[:, column], time=t, rotation_deg=360.0, sign=sign, axis="xyz"[column])
    assert cal.angles_deg is not None
    assert cal.angles_deg.size == 2  # the README: two counter-clockwise turns
    assert np.all(cal.angles_deg > 0)  # counter-clockwise = positive about the axis
    np.testing.assert_allclose(cal.angles_deg, 360.0, rtol=0.03)
    # the data are already in °/s: the scale must come out near 1 count per °/s
    assert abs(cal.k[0]) == pytest.approx(1.0, abs=0.03)

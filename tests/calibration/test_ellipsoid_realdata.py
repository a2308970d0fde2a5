"""Ellipsoid fit on real magnetometer and accelerometer sessions (issue 3 §9)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from gaitscope.calibration import detect_static, fit_ellipsoid
from gaitscope.exceptions import CalibrationError
from tests.calibration.realdata import relative_norm_std, sunsided, tyrex

pytestmark = pytest.mark.realdata


def test_nexus5_magnetometer_beats_android(data_dir: Path) -> None:
    _, m = tyrex(data_dir, "calib_mag_Nexus5_d1", "magnetometer")
    _, android = tyrex(data_dir, "calib_mag_Nexus5_d1", "magnetometer-calibrated")
    raw = m[:, :3]
    cal = fit_ellipsoid(raw, 48.0, sensor="mag", physical_unit="uT")
    ours = relative_norm_std(cal.apply(raw))
    # published: raw 7.1 %, Android's calibration 3.0 %, least-squares noise floor ≈ 1.4 %
    assert relative_norm_std(raw) == pytest.approx(0.071, abs=0.002)
    assert relative_norm_std(android) == pytest.approx(0.030, abs=0.002)
    assert ours < 0.015


def test_sunsided_tilt_sphere(data_dir: Path) -> None:
    _, raw = sunsided(data_dir, "tilt-sphere", "mag")
    cal = fit_ellipsoid(raw, 0.48, sensor="mag")
    assert relative_norm_std(raw) == pytest.approx(0.205, abs=0.005)
    assert relative_norm_std(cal.apply(raw)) < 0.009
    assert cal.quality is not None and cal.quality.verdict == "good"


@pytest.mark.parametrize(
    ("session", "message"),
    [
        ("unmoved-x-pointing-forward", "barely moved"),
        ("unmoved-x-pointing-up", "barely moved"),
        ("unmoved-z-pointing-left", "barely moved"),
        ("pan-x-pointing-forward", "barely moved"),
        ("pan-y-pointing-left", "barely moved"),
        ("pan-z-pointing-up", "barely moved"),
        ("rotate-360ccw-around-x-pointing-forward", "one circle"),
        ("rotate-360ccw-around-y-pointing-left", "one circle"),
        ("rotate-360ccw-around-z-pointing-up", "one circle"),
    ],
)
def test_sunsided_degenerate_sessions_are_refused(
    data_dir: Path, session: str, message: str
) -> None:
    _, raw = sunsided(data_dir, session, "mag")
    with pytest.raises(CalibrationError, match=message):
        fit_ellipsoid(raw, 0.48, sensor="mag")


def test_nliaudat_single_plane_is_refused(data_dir: Path) -> None:
    raw = np.loadtxt(
        data_dir / "calibration" / "nliaudat_magcal" / "mag_out_sample.txt", delimiter=","
    )
    with pytest.raises(CalibrationError, match=r"one circle.*about z"):
        fit_ellipsoid(raw, 48.0, sensor="mag")


def test_nexus5_accelerometer_static_norm(data_dir: Path) -> None:
    t, acc = tyrex(data_dir, "calib_acc_Nexus5_d1", "accelerometer")
    rests = detect_static(acc, time=t)
    cal = fit_ellipsoid(acc, 1.0, intervals=rests, sensor="acc")
    for iv in rests:
        norm = np.linalg.norm(cal.apply(acc[iv.start : iv.stop]), axis=1).mean()
        assert norm == pytest.approx(1.0, abs=0.005)

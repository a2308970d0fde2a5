"""Gyroscope bias and scale from rests and known turns."""

from __future__ import annotations

import numpy as np
import pytest

from gaitscope.calibration import fit_gyro
from gaitscope.exceptions import CalibrationError
from tests.calibration.synthetic import FS, turn_session

K_LEG, B_LEG = -5.84, 11591.0  # left shank, lab table (counts per °/s, counts)


def _raw(
    rate: np.ndarray, k: float, b: float, noise: float, seed: int, drift: float = 0.0
) -> np.ndarray:
    rng = np.random.default_rng(seed)
    t = np.arange(rate.size) / FS
    return np.round(k * rate + b + drift * t + rng.normal(0, noise, rate.size))


def test_turns_within_0p2_deg_and_scale_within_0p1_percent() -> None:
    _, rate, _ = turn_session([180, -180, 180, -180, 180, -180])
    raw = _raw(rate, K_LEG, B_LEG, noise=2.0, seed=1)  # 0.34 °/s white noise
    cal = fit_gyro(raw, FS, sign=-1, axis="y")
    assert cal.k[0] == pytest.approx(K_LEG, rel=1e-3)
    assert cal.b[0] == pytest.approx(B_LEG, abs=0.5)
    assert cal.angles_deg is not None and cal.angles_deg.size == 6
    np.testing.assert_allclose(np.abs(cal.angles_deg), 180.0, atol=0.2)
    np.testing.assert_array_equal(np.sign(cal.angles_deg), [1, -1, 1, -1, 1, -1])
    assert cal.quality is not None and cal.quality.verdict == "good"
    np.testing.assert_allclose(cal.apply(raw), rate, atol=2.0 / abs(K_LEG) * 5)


def test_drifting_bias_is_interpolated_between_rests() -> None:
    _, rate, _ = turn_session([180, 180, 180])
    raw = _raw(rate, 16.02, 62.0, noise=2.0, seed=2, drift=0.5)  # 0.5 counts/s drift
    cal = fit_gyro(raw, FS, sign=1, axis="y")
    assert cal.angles_deg is not None
    np.testing.assert_allclose(cal.angles_deg, 180.0, atol=0.2)
    assert cal.k[0] == pytest.approx(16.02, rel=1e-3)


def test_irregular_time_steps_are_integrated_as_they_are() -> None:
    t, rate, _ = turn_session([360, 360, 360], turn_s=3.0)
    rng = np.random.default_rng(3)
    # bursty logger: keep a random 60 % of the samples (their true times)
    keep = np.sort(rng.choice(t.size, int(0.6 * t.size), replace=False))
    raw = _raw(rate, 1.0, 4.5, noise=0.2, seed=4)[keep]
    cal = fit_gyro(raw, time=t[keep], rotation_deg=360.0)
    assert cal.angles_deg is not None and cal.angles_deg.size == 3
    np.testing.assert_allclose(cal.angles_deg, 360.0, atol=1.0)
    # the same samples on an assumed uniform grid integrate to the wrong angle
    wrong = fit_gyro(raw, fs=1 / np.median(np.diff(t[keep])), rotation_deg=360.0)
    assert abs(wrong.k[0] - 1.0) > 0.1


def test_explicit_rests_and_turns() -> None:
    _, rate, turns = turn_session([180, 180])
    raw = _raw(rate, K_LEG, B_LEG, noise=4.0, seed=5)
    cal = fit_gyro(raw, FS, sign=-1, static=[(0, 150)], rotations=turns)
    assert cal.k[0] == pytest.approx(K_LEG, rel=2e-3)


def test_lab_mode_bias() -> None:
    _, rate, _ = turn_session([180, 180])
    raw = _raw(rate, K_LEG, B_LEG, noise=0.4, seed=6)
    cal = fit_gyro(raw, FS, sign=-1, params={"bias_estimator": "mode"})
    assert cal.b[0] == B_LEG


def test_too_few_turns_are_refused() -> None:
    _, rate, _ = turn_session([180])
    raw = _raw(rate, K_LEG, B_LEG, noise=4.0, seed=7)
    with pytest.raises(CalibrationError, match=r"found 1 turn.*at least 2.*180° about the y axis"):
        fit_gyro(raw, FS, sign=-1, axis="y")
    cal = fit_gyro(raw, FS, sign=-1, axis="y", params={"min_rotations": 1})
    assert cal.quality is not None and "one turn only" in cal.quality.warnings[0]


def test_a_saturated_turn_is_refused() -> None:
    _, rate, _ = turn_session([180, 180], turn_s=0.15)  # 2400 °/s peaks
    raw = np.clip(_raw(rate, 16.0, 0.0, noise=2.0, seed=8), -32768, 32767)
    with pytest.raises(CalibrationError, match=r"turn 1 .* saturates.*Turn more slowly"):
        fit_gyro(raw, FS, adc_range=(-32768, 32767))


def test_bad_input() -> None:
    with pytest.raises(CalibrationError, match="expected 1 axis"):
        fit_gyro(np.zeros((10, 2)), FS)
    with pytest.raises(CalibrationError, match="time stamps must increase"):
        fit_gyro(np.zeros(3), time=[0.0, 0.2, 0.1])

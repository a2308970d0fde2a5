"""Ellipsoid fit (accelerometer and magnetometer): recovery of known truth and refusals."""

from __future__ import annotations

import numpy as np
import pytest

from gaitscope.calibration import fit_ellipsoid
from gaitscope.exceptions import CalibrationError
from tests.calibration.synthetic import (
    circle,
    cube_directions,
    ellipsoid_raw,
    random_symmetric_gain,
    sphere_sweep,
    static_poses,
)

MUNICH_G = 0.482352


def _check_recovery(cal, S, b, norm) -> None:  # type: ignore[no-untyped-def]
    """Issue §9 targets: gains within 0.1 %, biases within 0.1 % of the range, axes within 0.05°."""
    gains = np.diag(S)
    np.testing.assert_allclose(np.diag(cal.S), gains, rtol=1e-3)
    assert np.all(np.abs(cal.b - b) / (gains * norm) < 1e-3)
    skew_true = S / np.sqrt(np.outer(gains, gains))
    skew_fit = cal.S / np.sqrt(np.outer(np.diag(cal.S), np.diag(cal.S)))
    assert np.degrees(np.abs(skew_fit - skew_true).max()) < 0.05


def test_magnetometer_sweep_recovers_the_truth() -> None:
    rng = np.random.default_rng(10)
    S = random_symmetric_gain(rng, 1800.0)
    b = np.array([14.84, 102.43, -42.04])
    signs = np.array([1.0, -1.0, 1.0])
    x = sphere_sweep(6000, rng) * MUNICH_G
    raw = ellipsoid_raw(x, S, b, signs, noise=1.5, rng=rng)
    cal = fit_ellipsoid(raw, MUNICH_G, signs=signs, sensor="mag")
    _check_recovery(cal, S, b, MUNICH_G)
    np.testing.assert_allclose(cal.apply(raw), x, atol=0.004)  # noise: 1.5 counts ≈ 0.0008 G
    assert cal.physical_unit == "G" and cal.quality is not None
    assert cal.quality.details["model"] == "full"
    # coverage: fraction of random test directions within 30° of a true sample direction
    probes = rng.normal(size=(4000, 3))
    probes /= np.linalg.norm(probes, axis=1, keepdims=True)
    unit = x / MUNICH_G
    expected = np.mean((probes @ unit[::10].T).max(axis=1) >= np.cos(np.radians(30)))
    assert cal.quality.coverage is not None and abs(cal.quality.coverage - expected) < 0.04
    assert cal.residual_rms is not None and cal.residual_rms < 0.005


def test_accelerometer_static_positions_full_model() -> None:
    rng = np.random.default_rng(11)
    S = random_symmetric_gain(rng, 256.0)
    b = np.array([-23.69, -6.95, 22.85])
    unit, rests = static_poses(cube_directions(), rest_s=2.0, move_s=0.8)
    raw = ellipsoid_raw(unit, S, b, np.ones(3), noise=1.0, rng=rng)
    cal = fit_ellipsoid(raw, 1.0, intervals=rests, sensor="acc")
    _check_recovery(cal, S, b, 1.0)
    assert cal.quality is not None and cal.quality.positions_used == 26


def test_six_axis_positions_give_a_diagonal_model_with_a_warning() -> None:
    rng = np.random.default_rng(12)
    S = np.diag([256.68, 262.74, 263.04])
    b = np.array([-23.69, -6.95, 22.85])
    dirs = np.vstack([np.eye(3), -np.eye(3)])
    unit, rests = static_poses(dirs)
    raw = ellipsoid_raw(unit, S, b, np.ones(3), noise=1.0, rng=rng)
    cal = fit_ellipsoid(raw, 1.0, intervals=rests, sensor="acc")
    assert cal.quality is not None and cal.quality.details["model"] == "diagonal"
    assert any("non-orthogonality not estimated" in w for w in cal.quality.warnings)
    _check_recovery(cal, S, b, 1.0)
    with pytest.raises(CalibrationError, match="cannot determine"):
        fit_ellipsoid(raw, 1.0, intervals=rests, sensor="acc", params={"model": "full"})


def test_too_few_positions_are_refused() -> None:
    rng = np.random.default_rng(13)
    dirs = np.vstack([np.eye(3), -np.eye(3)[:2]])
    unit, rests = static_poses(dirs)
    raw = ellipsoid_raw(unit, np.diag([256.0, 260.0, 262.0]), np.zeros(3), np.ones(3), 1.0, rng)
    with pytest.raises(CalibrationError, match="only 5 distinct static position"):
        fit_ellipsoid(raw, 1.0, intervals=rests, sensor="acc")


def test_never_upside_down_is_refused_naming_the_axis() -> None:
    rng = np.random.default_rng(14)
    dirs = cube_directions()
    dirs = dirs[dirs[:, 2] > 0.1]  # z never points down
    unit, rests = static_poses(dirs)
    raw = ellipsoid_raw(
        unit, np.diag([256.0, 260.0, 262.0]), np.array([5.0, -3.0, 20.0]), np.ones(3), 1.0, rng
    )
    with pytest.raises(
        CalibrationError, match=r"z axis never pointed against gravity.*upside down"
    ):
        fit_ellipsoid(raw, 1.0, intervals=rests, sensor="acc")


@pytest.mark.parametrize("axis", [0, 1, 2])
def test_rotation_about_one_axis_is_refused(axis: int) -> None:
    rng = np.random.default_rng(15 + axis)
    x = circle(3000, np.eye(3)[axis]) * MUNICH_G
    raw = ellipsoid_raw(
        x, np.diag([1750.0, 1970.0, 1830.0]), np.array([15.0, 102.0, -42.0]), np.ones(3), 1.5, rng
    )
    with pytest.raises(CalibrationError, match=f"one circle.*about {'xyz'[axis]}.*second axis"):
        fit_ellipsoid(raw, MUNICH_G, sensor="mag")


def test_device_that_never_moved_is_refused() -> None:
    rng = np.random.default_rng(18)
    x = np.tile([0.2, 0.1, 0.43], (3000, 1))
    raw = ellipsoid_raw(x, np.diag([1750.0, 1970.0, 1830.0]), np.zeros(3), np.ones(3), 1.5, rng)
    with pytest.raises(CalibrationError, match="barely moved"):
        fit_ellipsoid(raw, MUNICH_G, sensor="mag")


def test_saturated_and_excluded_samples_are_left_out() -> None:
    rng = np.random.default_rng(19)
    S = np.diag([1000.0, 1000.0, 1000.0])
    x = sphere_sweep(4000, rng)
    raw = ellipsoid_raw(x, S, np.zeros(3), np.ones(3), 1.0, rng)
    raw[::50] = 1e5  # spikes
    spikes = np.zeros(len(raw), dtype=bool)
    spikes[::50] = True
    clipped = raw.copy()
    clipped[:, 0] = np.minimum(clipped[:, 0], 900.0)
    cal = fit_ellipsoid(clipped, 1.0, exclude=spikes, adc_range=(-900.0, 900.0), sensor="mag")
    assert cal.quality is not None and cal.quality.saturated_samples > 0
    np.testing.assert_allclose(np.diag(cal.S), np.diag(S), rtol=2e-3)


def test_bad_input() -> None:
    with pytest.raises(CalibrationError, match=r"expected 3 axis/axes .* got shape \(10, 2\)"):
        fit_ellipsoid(np.zeros((10, 2)), 1.0)
    with pytest.raises(CalibrationError, match="NaN"):
        fit_ellipsoid(np.full((10, 3), np.nan), 1.0)
    with pytest.raises(CalibrationError, match="reference norm must be a positive"):
        fit_ellipsoid(np.zeros((10, 3)), -1.0)
    with pytest.raises(CalibrationError, match="only 3 usable samples"):
        fit_ellipsoid(np.ones((3, 3)), 1.0)

"""Rest-based gyroscope-bias estimation in the lab's EKF (a GaitScope addition)."""

from __future__ import annotations

import numpy as np

from gaitscope.orientation import estimate

FS = 100.0
G = 9.80665


def _static_with_bias(seconds: float, bias_dps: tuple[float, float, float]):  # type: ignore[no-untyped-def]
    n = int(seconds * FS)
    rng = np.random.default_rng(0)
    gyr = np.radians(np.array(bias_dps)) + rng.normal(0, 0.002, (n, 3))
    acc = np.tile([0.0, 0.0, -G], (n, 1)) + rng.normal(0, 0.02, (n, 3))
    mag = np.tile([20.0, 0.0, 45.0], (n, 1)) + rng.normal(0, 0.1, (n, 3))  # north-facing, NED
    return gyr, acc, mag


def test_a_resting_unit_does_not_drift_with_rest_bias_estimation() -> None:
    gyr, acc, mag = _static_with_bias(60.0, (0.3, -0.4, 0.5))
    with_est = estimate("ekf", fs=FS, gyr=gyr, acc=acc, mag=mag)
    without = estimate("ekf", fs=FS, gyr=gyr, acc=acc, mag=mag, rest_bias_est=False)
    # Truth: yaw = pitch = roll = 0 throughout.
    drift_with = np.abs(with_est.euler_deg[-1]).max()
    drift_without = np.abs(without.euler_deg[-1]).max()
    assert drift_with < 2.0
    assert drift_without > 15.0  # 0.5 °/s for a minute, barely corrected while still


def test_motion_is_not_mistaken_for_rest() -> None:
    """A steady 20 °/s turn is motion: no bias is learnt, the turn is integrated in full."""
    n = int(30 * FS)
    t = np.arange(n) / FS
    rate = np.radians(20.0)
    yaw = rate * t
    gyr = np.column_stack([np.zeros(n), np.zeros(n), np.full(n, rate)])
    acc = np.tile([0.0, 0.0, -G], (n, 1))
    mag = np.column_stack([20 * np.cos(yaw), -20 * np.sin(yaw), np.full(n, 45.0)])
    out = estimate("ekf", fs=FS, gyr=gyr, acc=acc, mag=mag)
    err = (out.euler_deg[:, 0] - np.degrees(yaw) + 180) % 360 - 180
    assert np.abs(err).max() < 1.0

"""A trunk's yaw rate from its gyroscope alone, for a unit whose accelerometer is not used.

Without an accelerometer (one the reader flagged ``wrong_unit`` is left out: its values are
not reinterpreted) the vertical cannot come from gravity. A walker's fast, slow-varying trunk
rotations are turns, about the vertical: the vertical is taken as the principal axis of the
gyroscope's rate low-passed at the turn filter, over the samples turning faster than the
turn threshold about an axis within :data:`MAX_TILT_DEG` of the description's body Z (down;
a sit-to-stand's pitch, about Y, is left out), its sign down (towards +Z). The yaw rate is
the gyroscope projected on it (°/s, positive clockwise seen from above, as
:mod:`gaitscope.gait._trunk_frame` gives it). One axis for the whole recording: the sensor is
taken as fixed on the back. Without such samples there is no turn to see, and body Z is used.

On the 7 UNISS-UNIGE lower backs (mounted 4-26° from the vertical) this axis lies 3-9°
from the accelerometer's vertical and finds the same 29 turns, their angles within 5.4 % (the
mean per recording within 2.0 %) and their durations within 0.45 s of those made with the
accelerometer's vertical; body Z alone is off by 9 % on the most tilted mounting (mean per
recording). Nothing here was fitted to them (VALIDATION.md, "Trunk turns without the
accelerometer").
"""

from __future__ import annotations

import math

import numpy as np

from gaitscope.gait._signal import fill_gaps, smooth_lowpass
from gaitscope.gait._types import FloatArray, GaitUnit

#: Largest angle (°) between a rotation counted for the vertical and the body Z axis.
MAX_TILT_DEG = 45.0


def turning_axis(unit: GaitUnit, filter_hz: float, peak_rate_dps: float) -> FloatArray:
    """(3,) unit vector, body axes: the down direction the trunk turns about (see the
    module docstring); body Z ``(0, 0, 1)`` without a fast rotation near it."""
    rate = np.column_stack(
        [smooth_lowpass(fill_gaps(unit.axis("gyr", a)), filter_hz, unit.fs) for a in "xyz"]
    )
    norm = np.linalg.norm(rate, axis=1)
    with np.errstate(invalid="ignore", divide="ignore"):
        near_z = np.abs(rate[:, 2]) >= math.cos(math.radians(MAX_TILT_DEG)) * norm
    fast = rate[(norm > peak_rate_dps) & near_z & np.isfinite(norm)]
    if fast.shape[0] < 3:
        return np.array([0.0, 0.0, 1.0])
    _, vectors = np.linalg.eigh(fast.T @ fast)
    axis = vectors[:, -1]
    return np.asarray(axis if axis[2] >= 0 else -axis, dtype=np.float64)


def gyro_yaw_rate(unit: GaitUnit, filter_hz: float, peak_rate_dps: float) -> FloatArray:
    """(N,) the rotation rate (°/s) about :func:`turning_axis` (positive clockwise seen from
    above), gaps as the gyroscope has them."""
    down = turning_axis(unit, filter_hz, peak_rate_dps)
    gx, gy, gz = (np.asarray(unit.axis("gyr", a), dtype=np.float64) for a in "xyz")
    return np.ascontiguousarray(down[0] * gx + down[1] * gy + down[2] * gz)

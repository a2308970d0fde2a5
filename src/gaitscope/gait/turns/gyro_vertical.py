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

On the 7 UNISS-UNIGE lower backs, read with the lower back's accelerometer flagged
``wrong_unit``, this axis lies 3.0-8.5° from the accelerometer's mean vertical and finds the
same 29 turns as the accelerometer's vertical, their angles within 5.4 % (median 0.2 %),
their starts within 0.02 s and durations within 0.45 s. Nothing here was fitted to them
(``benchmarks/gait_trunk_turns_gyro.py``; VALIDATION.md, "Trunk turns without the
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

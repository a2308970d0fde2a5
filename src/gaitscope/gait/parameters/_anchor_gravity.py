"""The accelerometer's gravity at a leg's mid-stance anchors: the leg's rotation removed.

At mid-stance the foot is flat and the ankle still, but the leg keeps rotating over it, so a
leg unit's accelerometer reads gravity plus that rotation's acceleration (tangential α × r
and centripetal ω × (ω × r)). Its tilt there is what the anchored pitch starts from and ends
on (:func:`~._strapdown_kernel.anchored_pitch`); left in, it read the shank's pitch 0.6–3.2°
and the thigh's 1.3–4.1° high through the whole cycle on simulated walks with planted legs,
removed −0.4 to 0.0° (VALIDATION.md, "Shank and thigh pitch level").

In the sagittal plane (body X forward, Z down the segment; pitch rate ω from gyroscope Y,
its rate of change α the rate's central difference):

* **Shank**, rotating about the still ankle, its unit ``d`` (``ankle_distance_m``) up the
  shank: the sensor's acceleration in body axes is ``(−α d, ω² d)``.
* **Thigh**, rotating about the knee, which rides on the shank rotating about the still
  ankle: the knee's acceleration ``(−α_s L, ω_s² L)`` in the shank's axes (``L``: the
  shank's length, ``shank_length_m``) turned into the thigh's by the knee flexion κ (the two
  units' tilts), plus ``(−α_t d_t, ω_t² d_t)`` for the thigh unit ``d_t`` above the knee
  (``knee_distance_m``), κ read from the thigh's corrected tilt (:data:`FLEXION_PASSES`).
  A thigh without a shank unit on its side keeps its accelerometer as
  it is: about the hip, whose own acceleration is not known, the correction made the
  simulated Parkinsonian walker's thigh worse.

Only the samples of the anchors' tilt windows are corrected (the anchored pitch reads no
other accelerometer sample); everything is in g.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
from numpy.typing import NDArray

from gaitscope.constants import STANDARD_GRAVITY as GRAVITY

FloatArray = NDArray[np.float64]
IntArray = NDArray[np.int64]
#: Passes of the thigh's correction: the knee flexion that turns the knee's acceleration into
#: the thigh's axes is read from the thigh's tilt, corrected by the previous pass (the first
#: from the tilt as read); each pass shrinks its error about fivefold even at 14 rad/s², many
#: times a mid-stance's (tests/gait/test_segment_pitch.py).
FLEXION_PASSES = 6


def window_samples(anchors: IntArray, half: int, n: int) -> IntArray:
    """Sorted unique samples within ``half`` of any anchor (clipped to ``0 … n − 1``)."""
    if anchors.shape[0] == 0:
        return np.zeros(0, dtype=np.int64)
    idx = (anchors[:, None] + np.arange(-half, half + 1)[None, :]).ravel()
    return np.unique(np.clip(idx, 0, n - 1)).astype(np.int64)


def rate_and_slope(
    rate: FloatArray, time: FloatArray, idx: IntArray
) -> tuple[FloatArray, FloatArray]:
    """(ω rad/s, α rad/s²) at samples ``idx``: the rate, and its central difference (one-sided
    at the recording's ends). Averaged over a tilt window the differences telescope to the
    rate's change across it, so the gyroscope's noise is divided by the window's length."""
    lo = np.clip(idx - 1, 0, rate.shape[0] - 1)
    hi = np.clip(idx + 1, 0, rate.shape[0] - 1)
    span = time[hi] - time[lo]
    slope = np.divide(rate[hi] - rate[lo], span, out=np.zeros(idx.shape[0]), where=span > 0)
    return rate[idx], slope


def shank_acceleration(
    omega: FloatArray, alpha: FloatArray, distance: float
) -> tuple[FloatArray, FloatArray]:
    """(X, Z) body-axis acceleration (g) of a point ``distance`` (m) up a shank rotating
    at ``omega`` (rad/s), ``alpha`` (rad/s²) about its still lower end."""
    return -alpha * distance / GRAVITY, omega * omega * distance / GRAVITY


def corrected_shank(
    rate: FloatArray, acc_x: FloatArray, acc_z: FloatArray, time: FloatArray,
    anchors: IntArray, half: int, ankle_distance: float,
) -> tuple[FloatArray, FloatArray]:  # fmt: skip
    """Copies of a shank unit's ``acc_x``, ``acc_z`` (g) whose samples within ``half`` of an
    anchor hold gravity alone (the rotation about the still ankle removed)."""
    x, z = acc_x.copy(), acc_z.copy()
    idx = window_samples(anchors, half, rate.shape[0])
    omega, alpha = rate_and_slope(rate, time, idx)
    ax, az = shank_acceleration(omega, alpha, ankle_distance)
    x[idx] -= ax
    z[idx] -= az
    return x, z


def corrected_thigh(
    thigh: tuple[FloatArray, FloatArray, FloatArray, FloatArray],
    shank: tuple[FloatArray, FloatArray, FloatArray, FloatArray],
    shank_sample: Callable[[FloatArray], NDArray[np.intp]], anchors: IntArray, half: int,
    ankle_distance: float, shank_length: float, knee_distance: float,
) -> tuple[FloatArray, FloatArray]:  # fmt: skip
    """Copies of a thigh unit's accelerometer X, Z (g) whose samples within ``half`` of an
    anchor hold gravity alone: the knee's acceleration over the planted shank and the
    thigh's rotation about the knee removed.

    ``thigh`` and ``shank`` are each (pitch rate rad/s, acc X g, acc Z g, time s); the
    shank is read at its samples nearest the thigh's (``shank_sample``: times → the shank's
    nearest samples; the same samples when the two share a clock).
    """
    rate, acc_x, acc_z, time = thigh
    s_rate, s_x, s_z, s_time = shank
    x, z = acc_x.copy(), acc_z.copy()
    idx = window_samples(anchors, half, rate.shape[0])
    j = np.asarray(shank_sample(time[idx]), dtype=np.int64)
    omega_t, alpha_t = rate_and_slope(rate, time, idx)
    omega_s, alpha_s = rate_and_slope(s_rate, s_time, j)
    sx, sz = shank_acceleration(omega_s, alpha_s, ankle_distance)
    shank_pitch = np.arctan2(s_x[j] - sx, -(s_z[j] - sz))
    kx, kz = shank_acceleration(omega_s, alpha_s, shank_length)  # the knee, shank axes
    tx, tz = shank_acceleration(omega_t, alpha_t, knee_distance)
    gx, gz = acc_x[idx], acc_z[idx]
    for _ in range(FLEXION_PASSES):  # the knee flexion turns the knee's acceleration
        flexion = np.arctan2(gx, -gz) - shank_pitch
        c, s = np.cos(flexion), np.sin(flexion)
        gx = acc_x[idx] - (kx * c - kz * s + tx)
        gz = acc_z[idx] - (kx * s + kz * c + tz)
    x[idx], z[idx] = gx, gz
    return x, z

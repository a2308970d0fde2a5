"""Whether a leg unit's sagittal rate turns the way walking turns it, or looks reversed.

In walking a shank's pitch rate (gyroscope Y, positive when the foot swings forward) makes one
short, fast forward wave a stride (the swing, about a third of the cycle) and one long,
shallow backward wave (the stance, the shank rolling over the planted foot). Its samples
while walking are therefore skewed towards positive values and spend less than half the time
above zero. A unit mounted the other way round about its long axis (the left unit worn as the
right one), or the wrong sign on the Y axis (in the device description, or in a calibration
set's gain, which carries the sign), flips both: the
detector would then take the stances for swings and report strides with about 20 % stance.

Measured on the low-passed rate within ``WALK_MARGIN_S`` of a sample beyond ``WALK_DPS``
(walking, not standing): the 14 real shanks of UNISS-UNIGE (elderly and post-stroke walkers)
and simulated GaitWatch walks (default and Parkinsonian) give skewness +0.13 to +1.45 and
0.25–0.44 of the time above zero; the same signals reversed −0.13 to −1.45 and 0.56–0.75. A
unit counts as reversed only when both are clearly on the reversed side
(:data:`REVERSED_SKEWNESS`, :data:`REVERSED_POSITIVE_SHARE`): a paretic leg whose waves are
nearly symmetric (the post-stroke +0.13) gives no verdict either way.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from gaitscope.gait._types import FloatArray

#: Rate (°/s) that marks walking: samples within WALK_MARGIN_S of one beyond it are used.
WALK_DPS = 100.0
WALK_MARGIN_S = 1.5
#: Least walking (s) a verdict needs.
MIN_WALK_S = 5.0
#: A reversed unit's walking rate has skewness at most this…
REVERSED_SKEWNESS = -0.4
#: … and spends at least this share of the time above zero.
REVERSED_POSITIVE_SHARE = 0.55


@njit(cache=True, nogil=True)
def _walking_moments(
    rate: FloatArray, fast_dps: float, margin: int
) -> tuple[int, float, float, float, float]:
    """(samples, mean, second and third central moments, share above zero) of the finite
    samples of ``rate`` within ``margin`` samples of one whose magnitude exceeds
    ``fast_dps``, in three passes (the last fast sample before, the next after, the moments)."""
    n = rate.shape[0]
    near = np.zeros(n, dtype=np.bool_)
    last = -margin - 1
    for i in range(n):
        if abs(rate[i]) > fast_dps:
            last = i
        near[i] = i - last <= margin
    following = n + margin + 1
    count, total, positive = 0, 0.0, 0
    for i in range(n - 1, -1, -1):
        if abs(rate[i]) > fast_dps:
            following = i
        near[i] = (near[i] or following - i <= margin) and np.isfinite(rate[i])
        if near[i]:
            count += 1
            total += rate[i]
            positive += rate[i] > 0.0
    if count == 0:
        return 0, np.nan, np.nan, np.nan, np.nan
    mean = total / count
    m2, m3 = 0.0, 0.0
    for i in range(n):
        if near[i]:
            d = rate[i] - mean
            m2 += d * d
            m3 += d * d * d
    return count, mean, m2 / count, m3 / count, positive / count


def walking_shape(rate: FloatArray, fs: float) -> tuple[float, float] | None:
    """(skewness, share of samples above zero) of the finite values of ``rate`` (°/s,
    low-passed) while walking, or None with less than :data:`MIN_WALK_S` of walking."""
    count, _, m2, m3, positive = _walking_moments(
        np.ascontiguousarray(rate, dtype=np.float64), WALK_DPS, max(1, round(WALK_MARGIN_S * fs))
    )
    if count < MIN_WALK_S * fs or not m2 > 0.0:
        return None
    return m3 / m2**1.5, positive


def reversed_note(label: str, rate: FloatArray, fs: float) -> str | None:
    """A sentence when ``rate`` (a leg unit's low-passed sagittal rate, °/s) looks reversed
    (see the module docstring), else None."""
    shape = walking_shape(rate, fs)
    if shape is None:
        return None
    skewness, positive = shape
    if skewness > REVERSED_SKEWNESS or positive < REVERSED_POSITIVE_SHARE:
        return None
    return (
        f"{label}: its sagittal rate turns the wrong way for walking (long forward waves, "
        f"{100 * positive:.0f} % of the time, and short fast backward ones; skewness "
        f"{skewness:+.2f}), so the unit looks mounted reversed, or its Y axis has the wrong "
        "sign (in the device description or the calibration): no events from it"
    )

"""numba kernel of the shank-gyroscope event detector (one pass over the swings)."""

from __future__ import annotations

import numpy as np
from numba import njit
from numpy.typing import NDArray

from gaitscope.gait._signal import (
    argmax_between,
    argmin_between,
    first_local_min,
    refine_extremum,
)

FloatArray = NDArray[np.float64]


@njit(cache=True, nogil=True)
def _falling_crossing(x: FloatArray, i: int) -> float:
    """Fractional index where ``x`` falls through 0 after index ``i`` (its last positive
    sample ``i``), or ``i`` at the end of the signal."""
    if i + 1 >= x.shape[0]:
        return float(i)
    a, b = x[i], x[i + 1]
    if a == b:
        return float(i)
    return i + a / (a - b)


@njit(cache=True, nogil=True)
def swing_events(
    swing: FloatArray,
    contact: FloatArray,
    impact: FloatArray,
    has_impact: bool,
    min_peak: float,
    min_swing_n: int,
    max_swing_n: int,
    pre_n: int,
    lo_n: int,
    hi_n: int,
    min_impact: float,
    fraction: float,
    fallback_n: int,
) -> FloatArray:
    """Events of every swing, as fractional sample positions.

    A swing is a run of samples where the low-passed rate ``swing`` is positive (the shank's
    distal end moving forward) whose maximum (mid-swing) reaches ``min_peak`` and which lasts
    ``min_swing_n`` to ``max_swing_n`` samples. For each swing:

    * final contact (toe off): the minimum of ``contact`` in the ``pre_n`` samples before the
      swing starts (the pre-swing minimum);
    * initial contact: with an accelerometer, the onset of the heel-strike transient — in the
      window from ``lo_n`` before to ``hi_n`` after the swing's falling zero crossing, where
      the envelope ``impact`` of the high-frequency acceleration last rises through
      ``fraction`` of the window's peak before that peak (interpolated), if the peak reaches
      ``min_impact`` (the window's start when the envelope is already above that level
      there: the contact is never extrapolated before the window); otherwise the first
      local minimum of ``contact`` below zero within ``fallback_n`` samples after the
      crossing.

    Returns
    -------
    (K, 6) rows ``[final_contact, mid_swing, zero_crossing, initial_contact, peak_rate,
    impact_size]``: positions in samples (NaN where not found), the swing's peak rate in the
    signal's unit and the transient's peak (``impact``'s unit; NaN when the contact came from
    the rate's minimum).
    """
    n = swing.shape[0]
    out = np.full((n // max(min_swing_n, 1) + 1, 6), np.nan)
    k = 0
    i = 0
    while i < n:
        if not swing[i] > 0.0:
            i += 1
            continue
        start = i
        while i < n and swing[i] > 0.0:
            i += 1
        stop = i  # first sample after the positive run
        length = stop - start
        if length < min_swing_n or length > max_swing_n:
            continue
        peak = argmax_between(swing, start, stop)
        if peak < 0 or swing[peak] < min_peak:
            continue
        out[k, 1] = refine_extremum(swing, peak)
        out[k, 4] = swing[peak]
        zc = _falling_crossing(swing, stop - 1)
        out[k, 2] = zc
        fc = argmin_between(contact, start - pre_n, start + 1)
        if fc >= 0 and contact[fc] < 0.0:
            out[k, 0] = refine_extremum(contact, fc)
        z = int(zc)
        found = False
        if has_impact:
            top = argmax_between(impact, z - lo_n, z + hi_n + 1)
            if top >= 0 and impact[top] >= min_impact:
                level = fraction * impact[top]
                first = max(z - lo_n, 1)
                j = top
                while j > first and impact[j - 1] >= level:
                    j -= 1
                below, above = impact[j - 1], impact[j]
                if not below < level:
                    # already above the level at the window's start: the onset is not in
                    # the window, the contact is its start (never extrapolated before it)
                    out[k, 3] = j
                else:
                    out[k, 3] = j - 1 + min(max((level - below) / (above - below), 0.0), 1.0)
                out[k, 5] = impact[top]
                found = True
        if not found:
            ic = first_local_min(contact, z, z + fallback_n, 0.0)
            if ic >= 0:
                out[k, 3] = refine_extremum(contact, ic)
        k += 1
    return out[:k]


@njit(cache=True, nogil=True)
def high_band_power(
    x: FloatArray, low_x: FloatArray, z: FloatArray, low_z: FloatArray, both: bool
) -> FloatArray:
    """(N,) ``(x − low_x)² + (z − low_z)²`` (``z`` ignored unless ``both``), in one pass, each
    sum as NumPy's ``power = zeros(N); power += d**2`` takes it."""
    out = np.empty(x.shape[0])
    for i in range(x.shape[0]):
        d = x[i] - low_x[i]
        v = 0.0 + d * d
        if both:
            e = z[i] - low_z[i]
            v = v + e * e
        out[i] = v
    return out

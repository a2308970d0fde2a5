"""Spike detection with a Hampel (moving median / MAD) filter.

A sample is a spike when it differs from the median of its neighbourhood by more than
``n_sigmas`` robust standard deviations. The deviation used is the larger of the local MAD
(scaled by 1.4826) and the signal's white-noise level estimated from its second difference,
``1.4826·median|Δ²x| / √6``. The floor matters: on a steady trend the window median equals
the sample itself, so the local MAD collapses to zero and plain Hampel filters flag noise.
"""

from __future__ import annotations

from typing import Any

import numpy as np
from numba import njit
from numpy.typing import NDArray

#: Scale turning a median absolute deviation into a standard deviation for Gaussian noise.
MAD_TO_SIGMA = 1.4826
#: Neighbours on each side of a sample in the spike scan's median (window 11 samples).
HALF_WINDOW = 5
#: Longest run of bad samples the scan can call spikes (samples): a longer run fills over
#: half the window, so the window's median is the run itself.
LONGEST_SPIKE = HALF_WINDOW


@njit(cache=True, nogil=True)
def _moving_median(x: NDArray[np.float64], half: int) -> NDArray[np.float64]:
    """Median of ``x[i-half : i+half+1]`` (shrunk at the ends), by a sorted sliding window."""
    n = x.shape[0]
    out = np.empty(n)
    width = 2 * half + 1
    win = np.empty(width)
    m = 0
    for j in range(min(half, n)):  # window of sample 0 holds x[0 .. half-1] plus x[half]
        v = x[j]
        k = m
        while k > 0 and win[k - 1] > v:
            win[k] = win[k - 1]
            k -= 1
        win[k] = v
        m += 1
    for i in range(n):
        enter = i + half
        if enter < n:  # insert x[enter]
            v = x[enter]
            k = m
            while k > 0 and win[k - 1] > v:
                win[k] = win[k - 1]
                k -= 1
            win[k] = v
            m += 1
        leave = i - half - 1
        if leave >= 0:  # remove x[leave]
            v = x[leave]
            k = 0
            while win[k] != v:
                k += 1
            while k < m - 1:
                win[k] = win[k + 1]
                k += 1
            m -= 1
        out[i] = 0.5 * (win[(m - 1) // 2] + win[m // 2])
    return out


def noise_sigma(x: NDArray[Any]) -> float:
    """White-noise standard deviation of ``x`` from its second difference (robust)."""
    d2 = np.diff(np.asarray(x, dtype=np.float64), 2)
    if d2.size == 0:
        return 0.0
    return MAD_TO_SIGMA * float(np.median(np.abs(d2))) / np.sqrt(6.0)


def hampel_mask(
    x: NDArray[Any],
    half_window: int = HALF_WINDOW,
    n_sigmas: float = 5.0,
    floor: float = 0.0,
) -> NDArray[np.bool_]:
    """Flag spikes in a 1-D signal.

    Parameters
    ----------
    x
        (N,) samples (any unit).
    half_window
        Neighbours on each side used for the median (window ``2*half_window+1``).
    n_sigmas
        Threshold in robust standard deviations.
    floor
        Smallest deviation treated as noise, in the unit of ``x`` (one count for raw counts,
        so that a clean quantised signal does not flag single-count steps).

    Returns
    -------
    (N,) boolean mask, True at spikes.
    """
    x = np.ascontiguousarray(x, dtype=np.float64)
    if x.shape[0] < 3:
        return np.zeros(x.shape[0], dtype=bool)
    med = _moving_median(x, half_window)
    resid = np.abs(x - med)
    local = MAD_TO_SIGMA * _moving_median(resid, half_window)
    sigma = np.maximum(local, max(noise_sigma(x), floor, 1e-12))
    return np.asarray(resid > n_sigmas * sigma)

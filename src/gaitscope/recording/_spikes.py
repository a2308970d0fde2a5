"""Spike detection with a Hampel (moving median / MAD) filter.

A sample is a spike when it differs from the median of its neighbourhood by more than
``n_sigmas`` robust standard deviations. The robust deviation is the larger of the local
MAD (scaled by 1.4826) and ``global_floor`` times the signal-wide MAD of the residual, so that
flat stretches (local MAD 0) do not flag quantisation noise.
"""

from __future__ import annotations

import numpy as np
from numba import njit
from numpy.typing import NDArray

#: Scale turning a median absolute deviation into a standard deviation for Gaussian noise.
MAD_TO_SIGMA = 1.4826


@njit(cache=True)
def _moving_median(x: NDArray[np.float64], half: int) -> NDArray[np.float64]:
    n = x.shape[0]
    out = np.empty(n)
    buf = np.empty(2 * half + 1)
    for i in range(n):
        lo = max(0, i - half)
        hi = min(n, i + half + 1)
        m = hi - lo
        for j in range(m):
            buf[j] = x[lo + j]
        s = np.sort(buf[:m])
        out[i] = 0.5 * (s[(m - 1) // 2] + s[m // 2])
    return out


def hampel_mask(
    x: NDArray[np.floating],
    half_window: int = 5,
    n_sigmas: float = 4.0,
    global_floor: float = 1.0,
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
    global_floor
        Lower bound of the local deviation, as a multiple of the whole signal's robust
        deviation from its moving median.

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
    floor = global_floor * MAD_TO_SIGMA * float(np.median(resid))
    sigma = np.maximum(local, max(floor, 1e-12))
    return np.asarray(resid > n_sigmas * sigma)

"""Min–max decimation of long signals for drawing (keeps every peak and trough)."""

from __future__ import annotations

from typing import Any

import numpy as np
from numpy.typing import NDArray


def minmax_decimate(
    time: NDArray[np.float64], values: NDArray[Any], n_out: int
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """At most ``n_out`` points whose envelope equals the signal's, per bucket min and max.

    NaN samples are dropped first (they are gaps in a plot anyway). Signals already shorter
    than ``n_out`` are returned as float64 copies.
    """
    y = np.ascontiguousarray(values, dtype=np.float64)  # signals may be column views
    t = np.ascontiguousarray(time, dtype=np.float64)
    finite = np.isfinite(y)
    if not finite.all():
        t, y = t[finite], y[finite]
    if y.shape[0] <= n_out or n_out < 4:
        return t, y
    from tsdownsample import MinMaxDownsampler

    idx = MinMaxDownsampler().downsample(t, y, n_out=n_out - n_out % 2)
    return t[idx], y[idx]

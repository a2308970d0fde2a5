"""Choosing the samples to send for a plot: the visible range, MinMaxLTTB per signal, union.

Every signal of a session shares the recording's time axis, so the indices chosen for each
signal are merged (sorted union): the series stay aligned for uPlot and each keeps its own
peaks and troughs. Zooming in asks again for the narrower range, which gives finer data until
every sample of the range is sent.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np
from numpy.typing import NDArray

#: Smallest and largest number of points per signal a client may ask for.
MIN_POINTS = 16
MAX_POINTS = 20_000


def visible_range(time: NDArray[np.float64], t0: float | None, t1: float | None) -> slice:
    """Index slice of the samples with ``t0 <= time <= t1`` (whole axis for None bounds).

    One sample beyond each bound is included so lines run to the plot edges.
    """
    n = time.shape[0]
    lo = 0 if t0 is None else max(int(np.searchsorted(time, t0, side="left")) - 1, 0)
    hi = n if t1 is None else min(int(np.searchsorted(time, t1, side="right")) + 1, n)
    return slice(lo, max(hi, lo))


def choose_indices(
    time: NDArray[np.float64], series: Sequence[NDArray[Any]], window: slice, n_points: int
) -> NDArray[np.int64]:
    """Indices (into the full axis) of the samples to draw for ``series`` over ``window``.

    Parameters
    ----------
    time
        (N,) shared time axis in seconds, increasing.
    series
        The signals' (N,) values.
    window
        Visible samples (from :func:`visible_range`).
    n_points
        Points per signal; when the window holds at most this many samples all are sent.

    Returns
    -------
    Sorted unique indices: the union of each signal's MinMaxLTTB choice and of its extreme
    samples in the window (so the y auto-scale of a downsampled plot equals the full data's).
    """
    start = window.start or 0
    stop = window.stop if window.stop is not None else time.shape[0]
    count = stop - start
    if count <= n_points or not series:
        return np.arange(start, stop, dtype=np.int64)
    from tsdownsample import MinMaxLTTBDownsampler, NaNMinMaxLTTBDownsampler

    t = np.ascontiguousarray(time[start:stop])
    chosen: list[NDArray[Any]] = []
    for values in series:
        y = np.ascontiguousarray(values[start:stop])
        if y.dtype == np.bool_:
            y = y.astype(np.uint8)
        if y.dtype.kind == "f" and not np.isfinite(y).all():
            idx = NaNMinMaxLTTBDownsampler().downsample(t, y, n_out=n_points)
        else:
            idx = MinMaxLTTBDownsampler().downsample(t, y, n_out=n_points)
        chosen.append(np.asarray(idx, dtype=np.int64))
        if y.dtype.kind == "f":
            finite = np.isfinite(y)
            if finite.any():
                chosen.append(np.array([np.nanargmin(y), np.nanargmax(y)], dtype=np.int64))
        else:
            chosen.append(np.array([np.argmin(y), np.argmax(y)], dtype=np.int64))
    return np.unique(np.concatenate(chosen)) + start

"""Demultiplexing: several axes carried by one channel, one axis per sample.

The GaitWatch trunk magnetometer writes X, Y and Z into channel 23 in turn, each axis shifted
into its own value range. Each axis sample keeps its true time (its position in the stream)
and is resampled onto the recording's time grid; the old MATLAB code assumed every axis was
sampled uniformly, which skews the axes against each other.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np
from numba import njit
from numpy.typing import NDArray

from gaitscope.devices import Multiplexed
from gaitscope.readers._spline import not_a_knot_spline
from gaitscope.recording import NativeSamples, hampel_mask


@dataclass(frozen=True)
class DemuxResult:
    """Demultiplexed axes: ``grid`` (N, k) on the time grid, ``native`` per axis, drop count."""

    axes: tuple[str, ...]
    grid: NDArray[np.float64]
    native: dict[str, NativeSamples]
    native_index: dict[str, NDArray[np.intp]]
    n_dropped: int


def resample(
    t_src: NDArray[np.float64], v_src: NDArray[np.float64], t_dst: NDArray[np.float64], kind: str
) -> NDArray[np.float64]:
    """Resample samples at ``t_src`` onto ``t_dst`` (cubic spline or linear), edges held."""
    if t_src.shape[0] == 0:
        return np.full(t_dst.shape[0], np.nan)
    if t_src.shape[0] < 4 or kind == "linear":
        return np.interp(t_dst, t_src, v_src)
    return not_a_knot_spline(t_src, v_src, t_dst)


@njit(cache=True, nogil=True)
def _split_by_range(
    v: NDArray[np.float64],
    lows: NDArray[np.float64],
    highs: NDArray[np.float64],
    bounded_low: NDArray[np.bool_],
    bounded_high: NDArray[np.bool_],
) -> tuple[NDArray[np.intp], NDArray[np.intp]]:
    """Stream positions grouped by the first range holding their value, and the count of
    each group: ``order[starts[j]:starts[j] + counts[j]]`` are the positions of range ``j`` in
    stream order, ``counts[k]`` those of no range (k ranges; unbounded sides hold anything,
    NaN included)."""
    n = v.shape[0]
    k = lows.shape[0]
    which = np.empty(n, dtype=np.intp)
    counts = np.zeros(k + 1, dtype=np.intp)
    for i in range(n):
        x = v[i]
        group = k
        for j in range(k):
            if (not bounded_low[j] or x >= lows[j]) and (not bounded_high[j] or x < highs[j]):
                group = j
                break
        which[i] = group
        counts[group] += 1
    next_slot = np.zeros(k + 1, dtype=np.intp)
    for j in range(1, k + 1):
        next_slot[j] = next_slot[j - 1] + counts[j - 1]
    order = np.empty(n, dtype=np.intp)
    for i in range(n):
        group = which[i]
        order[next_slot[group]] = i
        next_slot[group] += 1
    return order, counts


def demultiplex(
    stream: NDArray[np.number],
    time: NDArray[np.float64],
    spec: Multiplexed,
    on_split: Callable[[dict[str, NativeSamples]], None] | None = None,
) -> DemuxResult:
    """Split a multiplexed channel into axes and resample each onto ``time``.

    A value belongs to the first range (in the description's order) holding it; the ranges
    are told apart in one compiled pass over the stream. ``on_split`` is given each axis's
    native samples once the stream is split, before the axes are resampled (to start work
    that needs only those, such as their spike scans)."""
    v = stream.astype(np.float64)
    rules = spec.ranges
    order, counts = _split_by_range(
        v,
        np.array([0.0 if r.min is None else r.min for r in rules], dtype=np.float64),
        np.array([0.0 if r.max is None else r.max for r in rules], dtype=np.float64),
        np.array([r.min is not None for r in rules], dtype=np.bool_),
        np.array([r.max is not None for r in rules], dtype=np.bool_),
    )
    grid = np.empty((v.shape[0], len(rules)))
    native: dict[str, NativeSamples] = {}
    native_index: dict[str, NDArray[np.intp]] = {}
    start = 0
    for col, rule in enumerate(rules):
        idx = order[start : start + counts[col]]
        start += counts[col]
        native[rule.axis] = NativeSamples(time=time[idx], values=v[idx] + rule.offset)
        native_index[rule.axis] = idx
    if on_split is not None:
        on_split(native)
    for col, rule in enumerate(rules):
        axis = native[rule.axis]
        grid[:, col] = resample(axis.time, axis.values, time, spec.resample)
    return DemuxResult(
        axes=tuple(r.axis for r in rules),
        grid=grid,
        native=native,
        native_index=native_index,
        n_dropped=int(counts[len(rules)]),
    )


def axis_spikes(values: NDArray[np.float64], floor: float = 1.0) -> NDArray[np.bool_] | None:
    """Spikes among one axis's native samples (Hampel filter), or None when it has fewer
    than 8 samples (not checked)."""
    if values.shape[0] < 8:
        return None
    return hampel_mask(values, floor=floor)


def spikes_on_grid(
    result: DemuxResult, spikes: Sequence[NDArray[np.bool_] | None], n: int, kind: str
) -> NDArray[np.bool_]:
    """The grid samples the native spikes of each axis (``spikes``, in ``result.axes``'s
    order, from :func:`axis_spikes`) affect.

    A native spike at stream position ``i_k`` influences the resampled signal between its
    neighbours: the positions strictly between ``i_{k-1}`` and ``i_{k+1}`` for linear
    resampling, and between ``i_{k-2}`` and ``i_{k+2}`` for a cubic spline (whose ringing
    beyond two knots is below 7 % of the spike).
    """
    reach = 1 if kind == "linear" else 2
    mask = np.zeros((n, len(result.axes)), dtype=bool)
    for col, axis in enumerate(result.axes):
        found = spikes[col]
        if found is None:
            continue
        idx = result.native_index[axis]
        for k in np.flatnonzero(found):
            lo = idx[k - reach] + 1 if k >= reach else 0
            hi = idx[k + reach] if k + reach < idx.shape[0] else n
            mask[lo:hi, col] = True
    return mask

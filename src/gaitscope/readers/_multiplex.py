"""Demultiplexing: several axes carried by one channel, one axis per sample.

The GaitWatch trunk magnetometer writes X, Y and Z into channel 23 in turn, each axis shifted
into its own value range. Each axis sample keeps its true time (its position in the stream)
and is resampled onto the recording's time grid; the old MATLAB code assumed every axis was
sampled uniformly, which skews the axes against each other.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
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


def demultiplex(
    stream: NDArray[np.number], time: NDArray[np.float64], spec: Multiplexed
) -> DemuxResult:
    """Split a multiplexed channel into axes and resample each onto ``time``."""
    v = stream.astype(np.float64)
    assigned = np.zeros(v.shape[0], dtype=bool)
    grid = np.empty((v.shape[0], len(spec.ranges)))
    native: dict[str, NativeSamples] = {}
    native_index: dict[str, NDArray[np.intp]] = {}
    for col, rule in enumerate(spec.ranges):
        sel = np.ones(v.shape[0], dtype=bool)
        if rule.min is not None:
            sel &= v >= rule.min
        if rule.max is not None:
            sel &= v < rule.max
        sel &= ~assigned
        assigned |= sel
        idx = np.flatnonzero(sel)
        t_axis = time[idx]
        v_axis = v[idx] + rule.offset
        native[rule.axis] = NativeSamples(time=t_axis, values=v_axis)
        native_index[rule.axis] = idx
        grid[:, col] = resample(t_axis, v_axis, time, spec.resample)
    return DemuxResult(
        axes=tuple(r.axis for r in spec.ranges),
        grid=grid,
        native=native,
        native_index=native_index,
        n_dropped=int((~assigned).sum()),
    )


def native_spikes_on_grid(
    result: DemuxResult, n: int, kind: str, floor: float = 1.0
) -> NDArray[np.bool_]:
    """Detect spikes on each axis's native samples and flag the grid samples they affect.

    A native spike at stream position ``i_k`` influences the resampled signal between its
    neighbours: the positions strictly between ``i_{k-1}`` and ``i_{k+1}`` for linear
    resampling, and between ``i_{k-2}`` and ``i_{k+2}`` for a cubic spline (whose ringing
    beyond two knots is below 7 % of the spike).
    """
    reach = 1 if kind == "linear" else 2
    mask = np.zeros((n, len(result.axes)), dtype=bool)
    for col, axis in enumerate(result.axes):
        idx = result.native_index[axis]
        values = result.native[axis].values
        if idx.shape[0] < 8:
            continue
        spikes = np.flatnonzero(hampel_mask(values, floor=floor))
        for k in spikes:
            lo = idx[k - reach] + 1 if k >= reach else 0
            hi = idx[k + reach] if k + reach < idx.shape[0] else n
            mask[lo:hi, col] = True
    return mask

"""The local range of a signal: its 5th-to-95th percentile range (nearest ranks) over a
window around each sample, for the trunk's step threshold (:mod:`.trunk_acc`).

Evaluated every quarter window on the signal decimated to at most 128 samples a window
(:func:`local_range`), each window's range found by keeping its few smallest and largest
values (:func:`_window_ranges`, blocks of the overlap shared between windows), then
interpolated to every sample with NumPy's operations (:func:`_interp_samples`). The numba
kernels call only kernels of this module.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from gaitscope.gait._types import FloatArray


@njit(cache=True, nogil=True, inline="always")
def _push_low(buf: FloatArray, size: int, v: float) -> None:
    """Keep in ``buf[:size]`` (ascending) the smallest values seen: ``v`` goes in its place
    when it is smaller than the largest kept."""
    if v >= buf[size - 1]:
        return
    j = size - 1
    while j > 0 and buf[j - 1] > v:
        buf[j] = buf[j - 1]
        j -= 1
    buf[j] = v


@njit(cache=True, nogil=True)
def _block_extremes(
    x: FloatArray, offset: int, size: int, keep: int
) -> tuple[FloatArray, FloatArray]:
    """Per block ``[offset + j·size, offset + (j+1)·size)`` of ``x`` (whole blocks only): its
    ``keep`` smallest values and the ``keep`` smallest of ``−x`` (its largest, negated), each
    ascending (``inf`` where the block holds fewer)."""
    n_blocks = max((x.shape[0] - offset) // size, 0)
    low = np.full((n_blocks, keep), np.inf)
    high = np.full((n_blocks, keep), np.inf)
    for j in range(n_blocks):
        for i in range(offset + j * size, offset + (j + 1) * size):
            _push_low(low[j], keep, x[i])
            _push_low(high[j], keep, -x[i])
    return low, high


@njit(cache=True, nogil=True, inline="always")
def _push_sorted(buf: FloatArray, size: int, values: FloatArray) -> None:
    """:func:`_push_low` of ascending ``values`` in order, stopped at the first that does not
    enter (none after it can)."""
    for t in range(values.shape[0]):
        v = values[t]
        if v >= buf[size - 1]:
            return
        _push_low(buf, size, v)


@njit(cache=True, nogil=True)
def _window_ranges(x: FloatArray, centres: np.ndarray, half: int) -> FloatArray:
    """5th-to-95th percentile range (nearest ranks) of ``x`` over ``centres ± half``: the
    values at ranks ``round(0.05 m)`` and ``round(0.95 m)`` of the sorted window (m + 1
    values), found by keeping the few smallest and largest values of each window (a window
    holding a NaN is sorted, NaN last, as ``np.sort`` does).

    The windows overlap (one every ``centres[1] - centres[0]`` samples): ``x`` is cut into
    blocks of that many samples, aligned with the windows' starts, whose few smallest and
    largest values are found once; a window keeps its values from those of the whole blocks
    it covers and from its other samples one by one. The values kept are the same (the
    smallest of a union are among the smallest of its parts), so are the ranges."""
    n = x.shape[0]
    k_windows = centres.shape[0]
    out = np.empty(k_windows)
    low = np.empty(n + 1)
    high = np.empty(n + 1)
    nans = np.zeros(n + 1, dtype=np.int64)  # NaNs before each sample
    for i in range(n):
        nans[i + 1] = nans[i] + (1 if np.isnan(x[i]) else 0)
    keep = 1
    for k in range(k_windows):
        a = max(centres[k] - half, 0)
        b = min(centres[k] + half + 1, n)
        m = b - a - 1
        keep = max(keep, round(0.05 * m) + 1, m - round(0.95 * m) + 1)
    size = centres[1] - centres[0] if k_windows > 1 else 0
    blocks = size > 2 * keep  # else every sample one by one
    if not blocks:
        size = 1
    offset = (centres[0] - half) % size if k_windows else 0
    block_low, block_high = _block_extremes(x, offset, size, keep) if blocks else (
        np.empty((0, keep)), np.empty((0, keep))
    )  # fmt: skip
    n_blocks = block_low.shape[0]
    for k in range(k_windows):
        a = max(centres[k] - half, 0)
        b = min(centres[k] + half + 1, n)
        m = b - a - 1
        lo_rank, hi_rank = round(0.05 * m), round(0.95 * m)
        n_low, n_high = lo_rank + 1, m - hi_rank + 1  # values kept at each end
        if nans[b] > nans[a] or n_low + n_high > b - a:
            w = np.sort(x[a:b])
            out[k] = w[hi_rank] - w[lo_rank]
            continue
        for i in range(n_low):
            low[i] = np.inf
        for i in range(n_high):
            high[i] = np.inf
        j = -((offset - a) // size) if a > offset else 0  # the first block from a
        j_stop = j
        while j_stop < n_blocks and offset + (j_stop + 1) * size <= b:
            j_stop += 1  # the whole blocks inside [a, b): j..j_stop-1
        head = offset + j * size if j_stop > j else b
        for i in range(a, head):
            _push_low(low, n_low, x[i])
            _push_low(high, n_high, -x[i])  # the largest, as the smallest of −x
        for jj in range(j, j_stop):
            _push_sorted(low, n_low, block_low[jj])
            _push_sorted(high, n_high, block_high[jj])
        for i in range(offset + j_stop * size if j_stop > j else b, b):
            _push_low(low, n_low, x[i])
            _push_low(high, n_high, -x[i])
        out[k] = -high[n_high - 1] - low[n_low - 1]
    return out


@njit(cache=True, nogil=True)
def _interp_samples(n: int, xp: np.ndarray, fp: FloatArray) -> FloatArray:
    """``np.interp(np.arange(n), xp, fp)`` for increasing integer ``xp`` with ``xp[0] <= 0``,
    with NumPy's operations: its slopes ``(fp[j+1] - fp[j]) / (xp[j+1] - xp[j])`` times the
    distance from the left point plus its value (the other side's where that is NaN), the
    value itself on a point, the end values outside. Each slope is divided once for the
    samples between its two points (the same quotient NumPy divides for each of them)."""
    out = np.empty(n)
    m = xp.shape[0]
    if m == 1:
        out[:] = fp[0]
        return out
    for j in range(m - 1):
        lo, hi = max(xp[j], 0), min(xp[j + 1], n)  # the samples i with xp[j] <= i < xp[j + 1]
        if hi <= lo:
            continue
        left = float(xp[j])
        slope = (fp[j + 1] - fp[j]) / (float(xp[j + 1]) - left)
        for i in range(lo, hi):
            v = float(i)
            if left == v:
                out[i] = fp[j]
                continue
            r = slope * (v - left) + fp[j]
            if np.isnan(r):
                r = slope * (v - float(xp[j + 1])) + fp[j + 1]
                if np.isnan(r) and fp[j] == fp[j + 1]:
                    r = fp[j]
            out[i] = r
    for i in range(max(xp[m - 1], 0), n):
        out[i] = fp[m - 1]
    return out


@njit(cache=True, nogil=True)
def local_range(x: FloatArray, window: int) -> FloatArray:
    """(N,) 5th-to-95th percentile range of ``x`` over ``window`` samples around each sample:
    evaluated every ``window // 4`` samples, on ``x`` decimated to at most 128 samples a
    window, and interpolated between."""
    q = max(1, window // 128)
    coarse = np.ascontiguousarray(x[::q])
    step = max(1, window // (4 * q))
    centres = np.arange(0, coarse.shape[0], step)
    ranges = _window_ranges(coarse, centres, window // (2 * q))
    return _interp_samples(x.shape[0], centres * q, ranges)

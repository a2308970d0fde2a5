"""numba kernels of :func:`gaitscope.gait._signal.smooth_lowpass` (gravity and turning rate
of the trunk): block means, and their linear interpolation back to every sample.

They perform NumPy's operations in NumPy's order, so their results are equal bit for bit
(``tests/gait/test_smooth_kernel.py``): a block's mean is NumPy's pairwise sum (eight running
partial sums up to 128 values, halves above) divided by the block length, and the
interpolation is ``np.interp``'s (the slope between neighbouring points times the distance
from the left one, plus its value; the value itself on a point; the end values outside).
What differs is that each runs as one pass, without the intermediate arrays.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit
from numpy.typing import NDArray

FloatArray = NDArray[np.float64]

#: NumPy's pairwise-summation block (``PW_BLOCKSIZE`` in its loops).
PAIRWISE_BLOCK = 128


@njit(cache=True, nogil=True, inline="always")
def _short_sum(x: FloatArray, lo: int, n: int) -> float:
    """:func:`pairwise_sum` of at most ``PAIRWISE_BLOCK`` values (no recursion: inlined into
    the loops of :func:`block_means`, not called once a block)."""
    if n < 8:
        res = 0.0
        for i in range(lo, lo + n):
            res += x[i]
        return res
    r0, r1, r2, r3 = x[lo], x[lo + 1], x[lo + 2], x[lo + 3]
    r4, r5, r6, r7 = x[lo + 4], x[lo + 5], x[lo + 6], x[lo + 7]
    i = 8
    stop = n - n % 8
    while i < stop:
        j = lo + i
        r0 += x[j]
        r1 += x[j + 1]
        r2 += x[j + 2]
        r3 += x[j + 3]
        r4 += x[j + 4]
        r5 += x[j + 5]
        r6 += x[j + 6]
        r7 += x[j + 7]
        i += 8
    res = ((r0 + r1) + (r2 + r3)) + ((r4 + r5) + (r6 + r7))
    while i < n:
        res += x[lo + i]
        i += 1
    return res


@njit(cache=True, nogil=True)
def pairwise_sum(x: FloatArray, lo: int, n: int) -> float:
    """``np.sum(x[lo:lo + n])`` for a contiguous float64 ``x``, in NumPy's order (for ``n`` up
    to 8192: NumPy sums longer arrays in buffer-sized chunks)."""
    if n <= PAIRWISE_BLOCK:
        return _short_sum(x, lo, n)
    half = n // 2
    half -= half % 8
    return pairwise_sum(x, lo, half) + pairwise_sum(x, lo + half, n - half)


@njit(cache=True, nogil=True)
def stretch_sums(x: FloatArray, starts: np.ndarray, stops: np.ndarray) -> FloatArray:
    """``[np.sum(x[a:b]) for a, b in zip(starts, stops)]`` (``x`` contiguous, stretches of at
    most 8192 values)."""
    out = np.empty(starts.shape[0])
    for k in range(starts.shape[0]):
        out[k] = pairwise_sum(x, starts[k], stops[k] - starts[k])
    return out


@njit(cache=True, nogil=True)
def block_means(x: FloatArray, q: int) -> FloatArray:
    """``x[:len(x) // q * q].reshape(-1, q).mean(axis=1)`` (``x`` contiguous)."""
    n = x.shape[0] // q
    out = np.empty(n)
    if q <= PAIRWISE_BLOCK:  # short blocks: the sum inlined (a call a block cost ~10 ns)
        for k in range(n):
            out[k] = _short_sum(x, k * q, q) / q
        return out
    for k in range(n):
        out[k] = pairwise_sum(x, k * q, q) / q
    return out


@njit(cache=True, nogil=True)
def _interp_careful(
    fp: FloatArray, xp: FloatArray, j: int, a: int, b: int, out: FloatArray
) -> None:
    """``np.interp`` for the samples ``a..b-1`` between ``xp[j]`` and ``xp[j + 1]`` where a
    value or the slope is not finite: NumPy's fallbacks, sample by sample."""
    slope = (fp[j + 1] - fp[j]) / (xp[j + 1] - xp[j])
    for i in range(a, b):
        x = float(i)
        if xp[j] == x:
            out[i] = fp[j]
            continue
        value = slope * (x - xp[j]) + fp[j]
        if np.isnan(value):  # NumPy then tries from the right-hand point
            value = slope * (x - xp[j + 1]) + fp[j + 1]
            if np.isnan(value) and fp[j] == fp[j + 1]:
                value = fp[j]
        out[i] = value


@njit(cache=True, nogil=True)
def interp_blocks(fp: FloatArray, q: int, n: int, out: FloatArray) -> None:
    """``out[:] = np.interp(np.arange(n), (np.arange(len(fp)) + 0.5) * q - 0.5, fp)``: the
    block values ``fp`` (at the blocks' centres) back at every sample ``0..n-1``. The samples
    between two centres are one loop (the same slope, the same formula)."""
    m = fp.shape[0]
    xp = np.empty(m)
    for k in range(m):
        xp[k] = (k + 0.5) * q - 0.5
    i = 0
    first = min(math.ceil(xp[0]), n)
    while i < first:  # before the first centre
        out[i] = fp[0]
        i += 1
    for j in range(m - 1):
        stop = min(math.ceil(xp[j + 1]), n)
        if i >= stop:
            continue
        f0, x0 = fp[j], xp[j]
        slope = (fp[j + 1] - f0) / (xp[j + 1] - x0)
        if not (math.isfinite(slope) and math.isfinite(f0) and math.isfinite(fp[j + 1])):
            _interp_careful(fp, xp, j, i, stop, out)
            i = stop
            continue
        if float(i) == x0:  # on the centre: its value
            out[i] = f0
            i += 1
        for k in range(i, stop):
            out[k] = slope * (float(k) - x0) + f0
        i = stop
    while i < n:  # on and after the last centre
        out[i] = fp[m - 1]
        i += 1

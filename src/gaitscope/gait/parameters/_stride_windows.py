"""Sample windows of strides (from their times) for the parameter estimators' kernels."""

from __future__ import annotations

import math

import numpy as np
from numba import njit
from numpy.typing import NDArray

from gaitscope.gait._types import FloatArray, GaitUnit


def window_indices(
    unit: GaitUnit, start: FloatArray, stop: FloatArray
) -> tuple[NDArray[np.int64], NDArray[np.int64]]:
    """First and last sample of ``unit`` inside each window from ``start`` to ``stop`` (s);
    −1 where either is NaN or the window holds fewer than two samples."""
    return _window_indices(
        np.ascontiguousarray(unit.time, dtype=np.float64),
        np.ascontiguousarray(start, dtype=np.float64),
        np.ascontiguousarray(stop, dtype=np.float64),
    )


@njit(cache=True, nogil=True, inline="always")
def _first_at_or_after(time: FloatArray, v: float, guess: int) -> int:
    """``np.searchsorted(time, v)`` (the first index whose time is at least ``v``) for an
    increasing ``time`` and a finite ``v``, searched from ``guess`` (the previous window's
    answer): galloping forward from there, else bisecting before it. The answer is that of
    the bisection of the whole array; near the guess it reads a few cache lines, not a dozen
    spread over the recording."""
    n = time.shape[0]
    guess = min(max(guess, 0), n)
    if guess > 0 and time[guess - 1] >= v:  # before the guess
        lo, hi = 0, guess - 1
    else:  # at or after it: gallop to a bracket
        lo, hi, step = guess, guess, 1
        while hi < n and time[hi] < v:
            lo = hi + 1
            hi = min(guess + step, n)
            step *= 2
    while lo < hi:  # the first index in lo..hi whose time is at least v (hi: at least v, or n)
        mid = (lo + hi) >> 1
        if time[mid] < v:
            lo = mid + 1
        else:
            hi = mid
    return lo


@njit(cache=True, nogil=True)
def _window_indices(
    time: FloatArray, start: FloatArray, stop: FloatArray
) -> tuple[NDArray[np.int64], NDArray[np.int64]]:
    """:func:`window_indices` in one pass: the first sample at or after each start
    (``np.searchsorted``), the first at or after each stop (at most the last sample), each
    searched from the previous window's (the windows mostly come in time order)."""
    k = start.shape[0]
    a = np.empty(k, dtype=np.int64)
    b = np.empty(k, dtype=np.int64)
    last = time.shape[0] - 1
    i = j = 0
    for w in range(k):
        if not (math.isfinite(start[w]) and math.isfinite(stop[w])):
            a[w], b[w] = -1, -1
            continue
        i = _first_at_or_after(time, start[w], i)
        j = _first_at_or_after(time, stop[w], j)
        if min(j, last) - i < 2:
            a[w], b[w] = -1, -1
        else:
            a[w], b[w] = i, min(j, last)
    return a, b


def longest_window(start: NDArray[np.int64], stop: NDArray[np.int64]) -> int:
    """Samples in the longest window ``start..stop`` (0 without one): the size of the buffer
    a kernel reuses for every window."""
    placed = start >= 0
    return int(np.max(stop[placed] - start[placed] + 1)) if placed.any() else 0

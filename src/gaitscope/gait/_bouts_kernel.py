"""The bouts table's per-bout values of strides in one numba pass.

:func:`bout_values` gives, for every walking bout, what the bouts table took from NumPy
statements on stride-sized arrays (~12 a bout: the bout's rows, their counts by side and
turning, the mean stride time, the speeds' ``np.nanmean``, the distinct contacts'
``np.unique``), NumPy's values bit for bit: sums in NumPy's pairwise order
(:func:`~gaitscope.gait._smooth_kernel.pairwise_sum`, so at most
:data:`~gaitscope.gait._summary_kernel.MAX_VALUES` strides a bout), ``np.nanmean`` as the
NaN-zeroed sum over the count of the others, distinct values as ``np.unique`` counts them.
"""

from __future__ import annotations

import numpy as np
from numba import njit
from numpy.typing import NDArray

from gaitscope.gait._smooth_kernel import pairwise_sum


@njit(cache=True, nogil=True)
def bout_values(
    bout: NDArray[np.int64], n_bouts: int, ic: NDArray[np.float64], next_ic: NDArray[np.float64],
    opposite_ic: NDArray[np.float64], left: NDArray[np.bool_], right: NDArray[np.bool_],
    turning: NDArray[np.bool_], speed: NDArray[np.float64],
) -> tuple[NDArray[np.int64], NDArray[np.float64]]:  # fmt: skip
    """For each bout ``k`` (the strides whose ``bout`` is ``k``): counts (K, 4) of its strides,
    left, right and turning ones, and values (K, 3): the mean of ``next_ic - ic`` (NaN without
    strides), the ``np.nanmean`` of ``speed`` where a speed is finite (else NaN; ``speed``
    empty: no speeds) and the steps: the distinct finite contacts among ``ic``, ``next_ic``
    and ``opposite_ic`` less one (at least 0), NaN when no ``opposite_ic`` is finite."""
    counts = np.zeros((n_bouts, 4), dtype=np.int64)
    values = np.full((n_bouts, 3), np.nan)
    n = bout.shape[0]
    zero = n - n  # (pairwise_sum's start, not a literal 0: see _summary_kernel.side_stats)
    durations = np.empty(n)
    speeds = np.empty(n)
    contacts = np.empty(3 * n)
    for k in range(n_bouts):
        m = 0
        finite_speed = False
        n_speeds = 0
        seen_opposite = False
        c = 0
        for i in range(n):
            if bout[i] != k:
                continue
            durations[m] = next_ic[i] - ic[i]
            if speed.shape[0]:
                v = speed[i]
                finite_speed |= np.isfinite(v)
                speeds[m] = 0.0 if np.isnan(v) else v
                n_speeds += 0 if np.isnan(v) else 1
            counts[k, 1] += left[i]
            counts[k, 2] += right[i]
            counts[k, 3] += turning[i]
            seen_opposite |= np.isfinite(opposite_ic[i])
            m += 1
        counts[k, 0] = m
        if m == 0:
            continue
        values[k, 0] = pairwise_sum(durations, zero, m) / m
        if finite_speed:
            values[k, 1] = pairwise_sum(speeds, zero, m) / n_speeds
        if not seen_opposite:
            continue
        for block in (ic, next_ic, opposite_ic):
            for i in range(n):
                if bout[i] == k and np.isfinite(block[i]):
                    contacts[c] = block[i]
                    c += 1
        ordered = np.sort(contacts[:c])
        distinct = 1
        for i in range(1, c):
            distinct += ordered[i] != ordered[i - 1]
        values[k, 2] = max(distinct - 1, 0)
    return counts, values

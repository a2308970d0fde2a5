"""The summary's linear statistics of every parameter and side in one numba pass.

:func:`side_stats` gives, for each column of a (P, N) matrix and each row selection, what
:func:`gaitscope.gait._summary._stats` gives for the selection's finite values: their
count, mean (``np.sum`` in NumPy's pairwise order, over the count), SD ddof 1 (the squared
deviations summed the same way, over the count less one), CV % and median (the middle of
the sorted values, or the two middle ones' sum halved) — NumPy's values bit for bit, but
for a tie of ``0.0`` and ``-0.0``, where the median may be the other zero (they compare
equal). The summary of a UNISS lower-back recording (15 parameters, 3 sides) took 45 calls
of ~6.5 µs of NumPy's per-call costs; this is one call.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit
from numpy.typing import NDArray

from gaitscope.gait._smooth_kernel import pairwise_sum

#: The most values a statistic is taken over here (:func:`pairwise_sum` follows NumPy's order
#: up to this many; the summary of more strides is NumPy's own).
MAX_VALUES = 8192


@njit(cache=True, nogil=True)
def side_stats(columns: NDArray[np.float64], rows: NDArray[np.bool_]) -> NDArray[np.float64]:
    """(P, S, 5): for column ``p`` of ``columns`` (P, N) over the rows ``rows[s]`` (S, N) where
    it is finite: count, mean, SD (ddof 1; NaN for one value), CV % (100 SD / |mean|; NaN for a
    zero mean or a NaN SD) and median; NaN but the count 0 without any value."""
    n_columns, n = columns.shape
    zero = n - n  # (pairwise_sum's start: its recursion's own type; a literal 0 made numba's
    # cached code segfault when loaded, docs/architecture.md)
    out = np.full((n_columns, rows.shape[0], 5), np.nan)
    values = np.empty(n)
    squares = np.empty(n)
    for p in range(n_columns):
        for s in range(rows.shape[0]):
            m = 0
            for i in range(n):
                v = columns[p, i]
                if rows[s, i] and np.isfinite(v):
                    values[m] = v
                    m += 1
            out[p, s, 0] = m
            if m == 0:
                continue
            mean = pairwise_sum(values, zero, m) / m
            sd = np.nan
            if m > 1:
                for i in range(m):
                    d = values[i] - mean
                    squares[i] = d * d
                sd = math.sqrt(pairwise_sum(squares, zero, m) / (m - 1))
            out[p, s, 1] = mean
            out[p, s, 2] = sd
            if mean != 0 and np.isfinite(sd):
                out[p, s, 3] = 100.0 * sd / abs(mean)
            ordered = np.sort(values[:m])
            half = m // 2
            out[p, s, 4] = ordered[half] if m % 2 else (ordered[half - 1] + ordered[half]) / 2
    return out

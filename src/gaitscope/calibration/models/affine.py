"""The affine map ``y = M (x − b)`` applied to N samples: how the linear models calibrate.

A numba loop rather than NumPy's ``(x - b) @ M.T``: that product goes through BLAS, whose own
thread pool competes with the pipeline's worker threads for the cores (on two cores it cost
as much CPU as all the unit's orientation filters), and it allocates ``x − b`` first.
"""

from __future__ import annotations

import numpy as np
from numba import njit
from numpy.typing import ArrayLike, NDArray


@njit(cache=True, nogil=True)
def _affine(
    x: NDArray[np.float64], m: NDArray[np.float64], b: NDArray[np.float64], out: NDArray[np.float64]
) -> None:  # pragma: no cover - compiled
    n, k = x.shape
    rows = m.shape[0]
    for t in range(n):
        for i in range(rows):
            acc = 0.0
            for j in range(k):
                acc += m[i, j] * (x[t, j] - b[j])
            out[t, i] = acc


def affine(
    x: ArrayLike, m: ArrayLike, b: ArrayLike | None = None, *, column_major: bool = False
) -> NDArray[np.float64]:
    """``(x - b) @ m.T`` for samples ``x`` (N, k), matrix ``m`` (r, k) and offset ``b`` (k,).

    Returns a new (N, r) array; units are those of ``m`` times those of ``x``. With
    ``column_major`` each of its columns is one contiguous (N,) block (the same values).
    """
    xs = np.asarray(x, dtype=np.float64)
    ms = np.ascontiguousarray(m, dtype=np.float64)
    bs = np.zeros(xs.shape[1]) if b is None else np.ascontiguousarray(b, dtype=np.float64)
    n, r = xs.shape[0], ms.shape[0]
    out = np.empty((r, n)).T if column_major else np.empty((n, r))
    _affine(xs, ms, bs, out)
    return out

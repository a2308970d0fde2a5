"""numba kernels of the stride builder (:mod:`gaitscope.gait._strides`): one side's strides —
their events and the first reason each is excluded for — in one pass over its contacts.

They make, stride by stride, the comparisons and the arithmetic of the NumPy statements they
replaced (``np.searchsorted`` on sorted times, the same differences and ratio), so their
results are the same (``tests/gait/test_stride_kernel.py`` states them in NumPy).
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from gaitscope.gait._types import FloatArray

#: Exclusion codes of :func:`side_strides`, in the order the stride builder checks them (a
#: stride takes the first that applies).
NOT_EXCLUDED, UNUSABLE, SATURATED, NOT_ALTERNATING, NO_FINAL_CONTACT, BOTH_SWING = range(6)


@njit(cache=True, nogil=True, inline="always")
def _first_inside(times: FloatArray, lo: float, hi: float) -> float:
    """The first of ``times`` (sorted) strictly after ``lo`` (``np.searchsorted(times, lo,
    side="right")``) when it is before ``hi``, else NaN."""
    i = np.searchsorted(times, lo, side="right")
    return times[i] if i < times.shape[0] and times[i] < hi else np.nan


@njit(cache=True, nogil=True, inline="always")
def _any_in(count: np.ndarray, time: FloatArray, lo: float, hi: float) -> bool:
    """Whether the mask whose running count (from 0, N + 1 values; empty: a mask False
    throughout) is ``count`` is True at a sample time in [lo, hi]."""
    if count.shape[0] == 0:
        return False
    a = np.searchsorted(time, lo, side="left")
    b = np.searchsorted(time, hi, side="right")
    return count[b] - count[a] > 0


@njit(cache=True, nogil=True)
def side_strides(
    ic: FloatArray, fc_all: FloatArray, ms_all: FloatArray, other: FloatArray,
    o_fc: FloatArray, o_ms: FloatArray, time: FloatArray, unusable: np.ndarray,
    saturated: np.ndarray, edge: float, alternation: tuple[float, float],
    needs_fc: bool,
) -> tuple[FloatArray, FloatArray, FloatArray, FloatArray, np.ndarray]:  # fmt: skip
    """The strides ``ic[k]`` to ``ic[k + 1]`` of one side (contacts ``ic``, sorted; times in
    s): the first final contact, mid-swing, other side's contact and final contact strictly
    inside each (``fc_all``, ``ms_all``, ``other``, ``o_fc``: sorted, empty when there are
    none; NaN when none is inside), and each stride's exclusion code (int8, the first that
    applies):

    * ``UNUSABLE``: a sample within ``edge`` of the stride where ``unusable`` (a running
      count, empty when none) counts one;
    * ``SATURATED``: a sample of the swing (final contact, else the stride's start, to its end)
      where ``saturated`` (a running count, empty when none) counts one;
    * ``NOT_ALTERNATING``: the other side has a contact within a stride time of this one but
      none inside ``alternation`` (shares of the stride from its start);
    * ``NO_FINAL_CONTACT``: ``needs_fc`` and no final contact inside;
    * ``BOTH_SWING``: an ``o_ms`` (the other leg's mid-swings, empty when not checked) inside
      the swing.
    """
    n = max(ic.shape[0] - 1, 0)
    fc, ms, oic, ofc = np.empty(n), np.empty(n), np.empty(n), np.empty(n)
    code = np.zeros(n, dtype=np.int8)
    for k in range(n):
        lo, hi = ic[k], ic[k + 1]
        span = hi - lo
        f = _first_inside(fc_all, lo, hi)
        found = math.isfinite(f)
        fc[k], ms[k] = f, _first_inside(ms_all, lo, hi)
        oic[k], ofc[k] = _first_inside(other, lo, hi), _first_inside(o_fc, lo, hi)
        if _any_in(unusable, time, lo - edge, hi + edge):
            code[k] = UNUSABLE
        elif _any_in(saturated, time, f if found else lo, hi):
            code[k] = SATURATED
        elif math.isfinite(_first_inside(other, lo - span, hi + span)):  # the other walks
            frac = (oic[k] - lo) / span if span != 0.0 else np.nan  # (x / 0 is not finite)
            if not (math.isfinite(frac) and frac >= alternation[0] and frac <= alternation[1]):
                code[k] = NOT_ALTERNATING
        if code[k] == NOT_EXCLUDED:
            if needs_fc and not found:
                code[k] = NO_FINAL_CONTACT
            elif math.isfinite(_first_inside(o_ms, f if found else hi, hi)):
                code[k] = BOTH_SWING
    return fc, ms, oic, ofc, code

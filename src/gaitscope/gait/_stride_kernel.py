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
#: The rows of :func:`side_strides`'s columns.
COLUMNS = ("ic", "fc", "next_ic", "mid_swing", "opposite_ic", "opposite_fc")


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
) -> tuple[FloatArray, np.ndarray]:  # fmt: skip
    """The strides ``ic[k]`` to ``ic[k + 1]`` of one side (contacts ``ic``, sorted; times in
    s) as the rows of a (6, n) array — ``COLUMNS``: the contact, the first final contact,
    the next contact, the first mid-swing, other side's contact and final contact strictly
    inside each (``fc_all``, ``ms_all``, ``other``, ``o_fc``: sorted, empty when there are
    none; NaN when none is inside) — and each stride's exclusion code (int8, the first that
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
    cols = np.empty((6, n))
    code = np.zeros(n, dtype=np.int8)
    for k in range(n):
        lo, hi = ic[k], ic[k + 1]
        span = hi - lo
        f = _first_inside(fc_all, lo, hi)
        found = math.isfinite(f)
        cols[0, k], cols[1, k], cols[2, k], cols[3, k] = lo, f, hi, _first_inside(ms_all, lo, hi)
        cols[4, k], cols[5, k] = _first_inside(other, lo, hi), _first_inside(o_fc, lo, hi)
        if _any_in(unusable, time, lo - edge, hi + edge):
            code[k] = UNUSABLE
        elif _any_in(saturated, time, f if found else lo, hi):
            code[k] = SATURATED
        elif math.isfinite(_first_inside(other, lo - span, hi + span)):  # the other walks
            frac = (cols[4, k] - lo) / span if span != 0.0 else np.nan  # (x / 0 is not finite)
            if not (math.isfinite(frac) and frac >= alternation[0] and frac <= alternation[1]):
                code[k] = NOT_ALTERNATING
        if code[k] == NOT_EXCLUDED:
            if needs_fc and not found:
                code[k] = NO_FINAL_CONTACT
            elif math.isfinite(_first_inside(o_ms, f if found else hi, hi)):
                code[k] = BOTH_SWING
    return cols, code


@njit(cache=True, nogil=True, inline="always")
def _increasing(x: FloatArray) -> bool:
    """Whether ``x`` holds no NaN and never decreases."""
    ok = True
    for i in range(x.shape[0]):
        ok = ok and x[i] == x[i] and (i == 0 or x[i - 1] <= x[i])
    return ok


@njit(cache=True, nogil=True)
def merge_sides(
    a: FloatArray, code_a: np.ndarray, b: FloatArray, code_b: np.ndarray
) -> tuple[bool, FloatArray, np.ndarray, np.ndarray]:  # fmt: skip
    """Two sides' :func:`side_strides` in the time order of their contacts (the first row), as
    a stable sort of ``a`` then ``b`` orders them (``a``'s first on ties): whether they could
    be merged, the (6, n + m) rows, the codes and each row's side (0: ``a``, 1: ``b``).
    Not merged (False, nothing else meant) when a side's contacts do not increase or hold a
    NaN: the caller sorts them."""
    n, m = a.shape[1], b.shape[1]
    if not (_increasing(a[0]) and _increasing(b[0])):
        return False, np.empty((6, 0)), np.empty(0, np.int8), np.empty(0, np.intp)
    cols = np.empty((6, n + m))
    code = np.empty(n + m, dtype=np.int8)
    part = np.empty(n + m, dtype=np.intp)
    i = j = 0
    for r in range(n + m):
        if j >= m or (i < n and not b[0, j] < a[0, i]):
            cols[:, r] = a[:, i]
            code[r], part[r] = code_a[i], 0
            i += 1
        else:
            cols[:, r] = b[:, j]
            code[r], part[r] = code_b[j], 1
            j += 1
    return True, cols, code, part


@njit(cache=True, nogil=True)
def mark_pauses(
    cols: FloatArray, code: np.ndarray, alone: bool, paused: int, paused_alone: int,
    factor: float, alone_factor: float,
) -> None:  # fmt: skip
    """Recode (in place) one side's long strides, the NumPy statements of
    :func:`gaitscope.gait._strides._mark_pauses` in two passes: with a stride that does not
    alternate (or ``alone``) and at least three measured ones, ``NOT_ALTERNATING`` strides
    lasting more than ``factor`` times the measured strides' median become ``paused`` and,
    when ``alone``, measured ones over ``alone_factor`` times it ``paused_alone``. The median
    is ``np.median``'s (the middle value of the sorted durations, or the two middle ones'
    sum halved); a NaN duration among the measured makes it NaN, which no duration exceeds."""
    n = code.shape[0]
    if not alone:
        found = False
        for k in range(n):
            if code[k] == NOT_ALTERNATING:
                found = True
                break
        if not found:
            return
    measured = np.empty(n)
    m = 0
    for k in range(n):
        if code[k] == NOT_EXCLUDED:
            d = cols[2, k] - cols[0, k]
            if d != d:
                return  # the median NaN: nothing exceeds it
            measured[m] = d
            m += 1
    if m < 3:
        return
    measured[:m].sort()
    half = m // 2
    median = measured[half] if m % 2 else (measured[half - 1] + measured[half]) / 2.0
    limit = factor * median
    alone_limit = alone_factor * median
    for k in range(n):
        d = cols[2, k] - cols[0, k]
        if code[k] == NOT_ALTERNATING:
            if d > limit:
                code[k] = paused
        elif alone and code[k] == NOT_EXCLUDED and d > alone_limit:
            code[k] = paused_alone

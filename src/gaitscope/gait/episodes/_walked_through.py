"""A freezing episode that both legs walked through is no freeze.

The freeze index (:mod:`.freeze_index`) scores a window by its 3–8 Hz power against the
0.5–3 Hz locomotor band; slow or impaired walking that is not freezing (a post-stroke walker,
an elderly one) can score as high. Freezing of gait is the absence of effective stepping: where
both legs keep making measured strides — alternating contacts with their swing, stance and
length — through a candidate episode, the walker walked. Such an episode is dropped and
counted in a note; the per-window scores stay as the detector gave them.

An episode is walked through when, on each side, measured strides cover at least
:data:`WALKED_COVER` of it and those strides are not short: their median length is at least
:data:`SHORT_STRIDE_FRACTION` of the side's median measured stride (shuffling with small steps,
festination, is a freezing subtype and keeps its episode). In a recording without stride
lengths the coverage decides; where a side has lengths but none of its strides covering the
episode has one (a turning stride of a sagittal shank, the stride into a freeze: their lengths
are not reported), nothing rules shuffling out and the episode stays. Recordings without
measured strides (accelerometers only, one leg) keep every episode: nothing there tells walking
from freezing but the detector.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np
from numba import njit

from gaitscope.gait._smooth_kernel import pairwise_sum
from gaitscope.gait._types import BoolArray, Episodes, FloatArray, StrideFrame

#: Share of an episode each side's measured strides must cover for it to be walking.
WALKED_COVER = 0.8
#: Covering strides this much shorter than the side's median are shuffling, not walking.
SHORT_STRIDE_FRACTION = 0.5


@njit(cache=True, nogil=True)
def _ordered_rows(
    ic: FloatArray, measured: BoolArray, of_side: BoolArray, order: np.ndarray
) -> tuple[np.ndarray, bool]:
    """The measured rows of one side (``of_side``) in the stable order of their ``ic``: the
    rows as ``order`` lists them (every row in the stable order of ``ic``), or, when ``order``
    is empty, as they stand, and whether those were in order (``ic`` not decreasing, none
    NaN: their stable sort is then the identity)."""
    n = ic.shape[0]
    rows = np.empty(n, dtype=np.int64)
    k = 0
    in_order = True
    for j in range(n if order.shape[0] == 0 else order.shape[0]):
        i = j if order.shape[0] == 0 else order[j]
        if measured[i] and of_side[i]:
            if order.shape[0] == 0 and k > 0 and not ic[rows[k - 1]] <= ic[i]:
                in_order = False  # decreasing, or NaN
            rows[k] = i
            k += 1
    return rows[:k], in_order


@njit(cache=True, nogil=True)
def _searchsorted_left(a: FloatArray, rows: np.ndarray, v: float) -> int:
    """``np.searchsorted(a[rows], v)`` (``a[rows]`` sorted, NaN last: NumPy's order)."""
    lo, hi = 0, rows.shape[0]
    while lo < hi:
        mid = (lo + hi) >> 1
        x = a[rows[mid]]
        if x < v or (v != v and x == x):  # NumPy's "less" with NaN the largest
            lo = mid + 1
        else:
            hi = mid
    return lo


@njit(cache=True, nogil=True)
def _median_sorted(values: FloatArray, k: int) -> float:
    """``np.median(values[:k])`` of ``k`` > 0 finite values, sorted here in place (the middle
    one, or the two middle ones' sum halved: NumPy's mean of two; a tie of ``0.0`` and
    ``-0.0`` may give the other zero, which compares the same)."""
    values[:k].sort()
    half = k // 2
    if k % 2:
        return float(values[half])
    return float((values[half - 1] + values[half]) / 2.0)


@njit(cache=True, nogil=True)
def _side_median(length: FloatArray, rows: np.ndarray) -> float:
    """``np.median`` of the side's finite stride lengths, NaN without any."""
    known = np.empty(rows.shape[0])
    k = 0
    for i in rows:
        if np.isfinite(length[i]):
            known[k] = length[i]
            k += 1
    return _median_sorted(known, k) if k else np.nan


@njit(cache=True, nogil=True)
def _walked(
    start: float, end: float, ic: FloatArray, nxt: FloatArray, length: FloatArray,
    has_length: bool, rows: np.ndarray, median_length: float,
) -> bool:  # fmt: skip
    """Whether one side's measured strides (``ic[rows]`` → ``nxt[rows]``, ``rows`` in the
    order of ``ic``; lengths m when ``has_length``, their median ``median_length``) walk
    through ``start``–``end`` (s): each stride's overlap ``np.clip(np.minimum(nxt, end) -
    np.maximum(ic, start), 0, None)`` (a NaN stays NaN), summed in NumPy's order."""
    if end <= start:
        return False
    lo = max(_searchsorted_left(ic, rows, start) - 1, 0)  # the strides that can overlap
    hi = _searchsorted_left(ic, rows, end)
    m = max(hi - lo, 0)
    overlap = np.empty(lo + m)  # the strides lo..hi-1's overlaps at lo..hi-1
    for j in range(lo, lo + m):
        i = rows[j]
        a = nxt[i] if (nxt[i] != nxt[i] or nxt[i] <= end) else end  # np.minimum
        if end != end:
            a = end
        b = ic[i] if (ic[i] != ic[i] or ic[i] >= start) else start  # np.maximum
        if start != start:
            b = start
        d = a - b
        overlap[j] = d if (d >= 0.0 or d != d) else 0.0  # np.maximum(d, 0.0)
    # (lo, m: the recursion's own argument types; a literal 0 made numba's cached code
    # segfault when loaded, docs/architecture.md)
    if pairwise_sum(overlap, lo, m) < WALKED_COVER * (end - start):
        return False
    if not has_length or not np.isfinite(median_length):
        return True
    covering = np.empty(m)
    k = 0
    for j in range(lo, lo + m):
        v = length[rows[j]]
        if overlap[j] > 0 and np.isfinite(v):
            covering[k] = v
            k += 1
    if k == 0:  # the side has lengths but none of these: shuffling is not ruled out
        return False
    return _median_sorted(covering, k) >= SHORT_STRIDE_FRACTION * median_length


@njit(cache=True, nogil=True)
def _walked_through(
    ic: FloatArray, nxt: FloatArray, length: FloatArray, has_length: bool, measured: BoolArray,
    left: BoolArray, right: BoolArray, order: np.ndarray, starts: FloatArray, ends: FloatArray,
) -> tuple[int, BoolArray]:  # fmt: skip
    """Which episodes ``starts``–``ends`` both sides' measured strides walk through, with a
    status: 0 done, 1 a side without measured strides (none is dropped), 2 a side's strides
    out of the order of ``ic`` with ``order`` empty (call again with their stable order)."""
    dropped = np.zeros(starts.shape[0], dtype=np.bool_)
    rows_l, in_order_l = _ordered_rows(ic, measured, left, order)
    if rows_l.shape[0] == 0:
        return 1, dropped
    rows_r, in_order_r = _ordered_rows(ic, measured, right, order)
    if rows_r.shape[0] == 0:
        return 1, dropped
    if not (in_order_l and in_order_r):
        return 2, dropped
    median_l = _side_median(length, rows_l) if has_length else np.nan
    median_r = _side_median(length, rows_r) if has_length else np.nan
    for e in range(starts.shape[0]):
        dropped[e] = _walked(
            starts[e], ends[e], ic, nxt, length, has_length, rows_l, median_l
        ) and _walked(starts[e], ends[e], ic, nxt, length, has_length, rows_r, median_r)
    return 0, dropped


_NO_ORDER = np.zeros(0, dtype=np.int64)
_NO_LENGTH = np.zeros(0)


def drop_walked_through(
    found: list[Episodes],
    strides: StrideFrame,
    measured: BoolArray,
    stride_length: FloatArray | None,
) -> tuple[list[Episodes], str | None]:
    """``found`` without the freezing episodes both legs walked through, and a note counting
    them (None when none was dropped)."""
    freezing = [e for episodes in found if episodes.kind == "freezing" for e in episodes.episodes]
    if not freezing:
        return found, None
    ic = np.ascontiguousarray(strides.ic, dtype=np.float64)
    args = (
        ic, np.ascontiguousarray(strides.next_ic, dtype=np.float64),
        _NO_LENGTH if stride_length is None
        else np.ascontiguousarray(stride_length, dtype=np.float64),
        stride_length is not None, np.ascontiguousarray(measured, dtype=np.bool_),
        strides.side == "left", strides.side == "right",
    )  # fmt: skip
    starts = np.array([e.start_s for e in freezing], dtype=np.float64)
    ends = np.array([e.end_s for e in freezing], dtype=np.float64)
    status, dropped = _walked_through(*args, _NO_ORDER, starts, ends)
    if status == 2:  # contacts out of order (or NaN): their stable sort's order
        order = np.argsort(ic, kind="stable").astype(np.int64)
        status, dropped = _walked_through(*args, order, starts, ends)
    if status == 1 or not dropped.any():
        return found, None
    kept: list[Episodes] = []
    durations: list[float] = []
    k = 0
    for episodes in found:
        if episodes.kind != "freezing":
            kept.append(episodes)
            continue
        keep = []
        for e in episodes.episodes:
            if dropped[k]:
                durations.append(e.end_s - e.start_s)
            else:
                keep.append(e)
            k += 1
        kept.append(replace(episodes, episodes=tuple(keep)))
    n = len(durations)
    return kept, (
        f"{n} possible freezing episode{'s' if n != 1 else ''} ({sum(durations):.1f} s) "
        f"dropped: both legs kept making measured strides through {'them' if n != 1 else 'it'}"
        " (walking, not a freeze)"
    )

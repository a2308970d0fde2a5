"""Walking bouts: runs of consecutive plausible strides, merged across the two sides.

A stride is plausible when it is not already excluded and its time lies between
``min_stride_s`` and ``max_stride_s`` (a longer one is a pause, or a missed contact; a time
that is no number, from a detector's NaN contact, is not plausible either). Each
side's consecutive plausible strides form runs; runs of both sides that overlap, or are less
than ``max_break_s`` apart, join into one bout. A bout needs a run of at least
``min_bout_strides`` strides on one side; the strides of shorter bouts, and implausible ones,
are not walking and say why.

Where no unit gives strides but a unit gives steps whose sides are unknown (a trunk unit
without a gyroscope), the bouts are runs of plausible step intervals, the same parameters
halved for a step (:mod:`gaitscope.gait.bouts._steps`).
"""

from __future__ import annotations

from typing import Any

import numpy as np
from numba import njit

from gaitscope.gait._registry import register
from gaitscope.gait._types import SIDES, Bout, BoutOutput, GaitContext
from gaitscope.gait.bouts._steps import side_less_steps, step_bouts
from gaitscope.params import ParamSpec

PARAMS = (
    ParamSpec(
        name="min_bout_strides", label="Shortest bout", type="int", default=3, min=1, max=100,
        help="Consecutive strides of one side a walking bout needs at least (twice as many "
        "steps where the steps' sides are unknown).",
    ),
    ParamSpec(
        name="min_stride_s", label="Shortest stride", default=0.5, min=0.1, max=3.0, unit="s",
        help="Strides shorter than this are not walking (an extra contact); half of it for a "
        "step whose side is unknown.",
    ),
    ParamSpec(
        name="max_stride_s", label="Longest stride", default=3.0, min=0.5, max=10.0, unit="s",
        help="Strides longer than this are a pause or a missed contact (cadence 60 steps/min "
        "is a 2 s stride); half of it for a step whose side is unknown.",
    ),
    ParamSpec(
        name="max_break_s", label="Longest break", default=1.0, min=0.0, max=30.0, unit="s",
        help="Runs of strides (or steps) closer than this join into one bout.",
    ),
)  # fmt: skip


@njit(cache=True, nogil=True)
def _runs(
    of_side: np.ndarray, ok: np.ndarray, ic: np.ndarray, next_ic: np.ndarray
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(start, end, strides) of each run of one side's (``of_side``) consecutive plausible
    strides (``ok``), in one pass over the strides: a stride continues the run of its side's
    stride before it when both are plausible and it starts by the earlier one's end (1 ns of
    slack)."""
    n = ok.shape[0]
    starts, ends = np.empty(n), np.empty(n)
    counts = np.empty(n, dtype=np.int64)
    m = 0
    prev = -1  # the side's stride before this one
    first = -1  # where the open run started (-1: none open)
    count = 0
    for r in range(n):
        if not of_side[r]:
            continue
        if prev >= 0 and ok[prev] and not (ok[r] and ic[r] <= next_ic[prev] + 1e-9):
            starts[m], ends[m], counts[m] = ic[first], next_ic[prev], count  # prev ends it
            m += 1
            first = -1
        if ok[r]:
            if first < 0:
                first, count = r, 0
            count += 1
        prev = r
    if prev >= 0 and ok[prev]:
        starts[m], ends[m], counts[m] = ic[first], next_ic[prev], count
        m += 1
    return starts[:m], ends[:m], counts[:m]


@njit(cache=True, nogil=True)
def _bouts(
    left: np.ndarray, right: np.ndarray, ok: np.ndarray, ic: np.ndarray, next_ic: np.ndarray,
    max_break: float, min_strides: int,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:  # fmt: skip
    """(start, end) of each bout and whether each stride lies inside one: each side's
    :func:`_runs`, in order of their starts, joined while one starts by ``max_break`` after
    the joined end (its end and longest run the largest), kept with a run of at least
    ``min_strides``; a stride is inside the latest bout starting by its start (1 ns of slack)
    when it ends by that bout's end (1 ns of slack)."""
    s0, e0, c0 = _runs(left, ok, ic, next_ic)
    s1, e1, c1 = _runs(right, ok, ic, next_ic)
    starts, ends = np.concatenate((s0, s1)), np.concatenate((e0, e1))
    counts = np.concatenate((c0, c1))
    order = np.argsort(starts, kind="mergesort")  # (runs starting together join either way)
    b_starts, b_ends = np.empty(starts.shape[0]), np.empty(starts.shape[0])
    m = 0
    start, end, longest = 0.0, 0.0, 0
    for j in range(order.shape[0]):
        r = order[j]
        if j > 0 and starts[r] <= end + max_break:
            end = max(end, ends[r])
            longest = max(longest, counts[r])
            continue
        if j > 0 and longest >= min_strides:
            b_starts[m], b_ends[m] = start, end
            m += 1
        start, end, longest = starts[r], ends[r], counts[r]
    if order.shape[0] and longest >= min_strides:
        b_starts[m], b_ends[m] = start, end
        m += 1
    inside = np.zeros(ic.shape[0], dtype=np.bool_)
    if m:
        for r in range(ic.shape[0]):
            latest = np.searchsorted(b_starts[:m], ic[r] + 1e-9, side="right") - 1
            inside[r] = latest >= 0 and next_ic[r] <= b_ends[latest] + 1e-9
    return b_starts[:m], b_ends[:m], inside


def detect_bouts(ctx: GaitContext, params: dict[str, Any]) -> BoutOutput:
    """Walking bouts of ``ctx.strides``, or of steps whose sides are unknown where no unit
    gives strides (see the module docstring)."""
    st = ctx.strides
    n = len(st)
    if n == 0 and not ctx.sources:
        found = side_less_steps(ctx.events)
        if found is not None:
            bouts, steps = step_bouts(*found, params, ctx.freezes)
            return BoutOutput(bouts, np.zeros(0, dtype=object), steps)
    reasons = np.full(n, "", dtype=object)
    duration = st.duration
    lo, hi = params["min_stride_s"], params["max_stride_s"]
    unknown = ~st.excluded & ~np.isfinite(duration)  # a contact time that is no number
    bad_time = ~st.excluded & ((duration < lo) | (duration > hi)) | unknown
    for i in np.flatnonzero(bad_time):
        reasons[i] = (
            "no stride time (a contact time is not a number)"
            if unknown[i]
            else _time_beyond(float(duration[i]), lo, hi)
        )
    ok = ~st.excluded & ~bad_time
    starts, ends, inside = _bouts(
        st.side == SIDES[0], st.side == SIDES[1], ok, np.ascontiguousarray(st.ic),
        np.ascontiguousarray(st.next_ic), float(params["max_break_s"]),
        int(params["min_bout_strides"]),
    )  # fmt: skip
    bouts = tuple(Bout(s, e) for s, e in zip(starts.tolist(), ends.tolist(), strict=True))
    short = f"not in a walking bout (fewer than {params['min_bout_strides']} consecutive strides)"
    reasons[ok & ~inside] = short
    return BoutOutput(bouts, reasons)


def _time_beyond(duration: float, lo: float, hi: float) -> str:
    """``stride time 0.498 s, below 0.5 s (not walking)``: the time with the digits that tell
    it from the bound it crosses (0.50 would hide why 0.498 is refused)."""
    side, bound = ("below", lo) if duration < lo else ("above", hi)
    text = f"{duration:.3g}"
    for digits in range(4, 10):
        if float(text) != bound:
            break
        text = f"{duration:.{digits}g}"
    return f"stride time {text} s, {side} {bound:g} s (not walking)"


register(
    name="walking_bouts",
    label="Walking bouts",
    family="bouts",
    params=PARAMS,
    outputs=("bouts",),
    help="Runs of consecutive strides of plausible duration, joined across both sides; a "
    "bout needs a minimum number of consecutive strides. Where no unit gives strides, runs "
    "of steps whose sides are unknown (a trunk unit without a gyroscope), with the stride "
    "limits halved and twice as many steps.",
    references=("Kluge F et al. (2021) PLoS ONE 16:e0256541 (bout definitions)",),
)(detect_bouts)

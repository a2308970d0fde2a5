"""The walker's turns, as the strides see them: the turns overlapping walking, clipped to it;
the turns of one walker seen by several units joined into one; the strides that overlap a turn
marked turning. Times in seconds from the recording's start.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping
from typing import Any

import numpy as np
from numba import njit

from gaitscope.gait._types import SIDES, GaitUnit, StrideFrame, Turn


def mark_turning(strides: StrideFrame, turns: list[Turn], units: Mapping[str, GaitUnit]) -> None:
    """Strides overlapping a turn turn; a turn seen by one foot's unit marks that foot's
    strides whose next contact falls inside it (start < next contact <= end: the strides
    whose mid-stance-to-mid-stance heading makes up its angle, not the one whose loading
    phase its last mid-stance ends)."""
    groups: dict[str, list[Turn]] = {}
    for turn in turns:
        side = units[turn.unit].side if turn.unit in units else "center"
        groups.setdefault(side if side in SIDES else "", []).append(turn)
    for side, group in groups.items():
        starts = np.array([t.start_s for t in group])
        ends = np.array([t.end_s for t in group])
        if side:
            nxt = strides.next_ic
            hit = overlaps_any(nxt, nxt, starts, ends) | np.isin(nxt, ends)
            strides.turning[hit & (strides.side == side)] = True
        else:
            strides.turning[overlaps_any(strides.ic, strides.next_ic, starts, ends)] = True


def overlaps_any(
    lo: np.ndarray, hi: np.ndarray, starts: np.ndarray, ends: np.ndarray
) -> np.ndarray:
    """Whether each span ``(lo, hi)`` overlaps some interval ``(starts[j], ends[j])``
    (``lo < ends[j]`` and ``hi > starts[j]``; NaN overlaps nothing): the intervals sorted by
    start, the latest end among those starting before ``hi`` compared with ``lo``."""
    if starts.shape[0] == 0:
        return np.zeros(lo.shape[0], dtype=bool)
    if starts.shape[0] <= FEW_INTERVALS:  # a few turns: every pair, in one numba pass
        return _overlaps_pairwise(
            *(np.ascontiguousarray(v, dtype=np.float64) for v in (lo, hi, starts, ends))
        )
    order = np.argsort(starts, kind="stable")
    reach = np.fmax.accumulate(ends[order])  # NaN ends reach nothing
    k = np.searchsorted(starts[order], hi, side="left")  # intervals starting before hi
    out = (k > 0) & (reach[np.maximum(k - 1, 0)] > lo)
    return np.asarray(out & ~np.isnan(hi))


#: Up to this many intervals :func:`overlaps_any` checks every pair (fewer operations than
#: its sort and search for the few turns of a recording).
FEW_INTERVALS = 16


@njit(cache=True, nogil=True)
def _overlaps_pairwise(
    lo: np.ndarray, hi: np.ndarray, starts: np.ndarray, ends: np.ndarray
) -> np.ndarray:
    """:func:`overlaps_any` by its definition: ``lo < ends[j]`` and ``hi > starts[j]`` for
    some ``j`` (a NaN compares False: it overlaps nothing)."""
    out = np.zeros(lo.shape[0], dtype=np.bool_)
    for i in range(lo.shape[0]):
        for j in range(starts.shape[0]):
            if lo[i] < ends[j] and hi[i] > starts[j]:
                out[i] = True
                break
    return out


#: Whether the walker's turns are only those that overlap walking, clipped to it (False: every
#: turn found, in calibration manoeuvres and standing too, as before issue 14 §6).
WALKING_TURNS_ONLY = True


def walking_turns(turns: list[Turn], strides: StrideFrame, bouts: Any) -> list[Turn]:
    """The turns that overlap walking — a walking bout (``start_s``, ``end_s``) or a measured
    stride (contact to next contact) — each clipped to the walking it overlaps (from the
    first such span's start to the last one's end; its angle and peak rate are the whole
    turn's): a turn in calibration manoeuvres or while standing is no walker's turn."""
    if not turns:
        return []
    hit, first, last = _walking_reach(
        np.array([b.start_s for b in bouts], dtype=np.float64),
        np.array([b.end_s for b in bouts], dtype=np.float64),
        np.ascontiguousarray(strides.ic, dtype=np.float64),
        np.ascontiguousarray(strides.next_ic, dtype=np.float64),
        np.ascontiguousarray(strides.excluded, dtype=np.bool_),
        np.array([t.start_s for t in turns], dtype=np.float64),
        np.array([t.end_s for t in turns], dtype=np.float64),
    )  # fmt: skip
    out = []
    for turn, overlaps, lo, hi in zip(
        turns, hit.tolist(), first.tolist(), last.tolist(), strict=True
    ):
        if not overlaps:
            continue
        start = lo if lo > turn.start_s else turn.start_s  # max(turn.start_s, lo)
        end = hi if hi < turn.end_s else turn.end_s  # min(turn.end_s, hi)
        out.append(
            turn if start is turn.start_s and end is turn.end_s
            else dataclasses.replace(turn, start_s=start, end_s=end)
        )  # fmt: skip
    return out


@njit(cache=True, nogil=True)
def _walking_reach(
    bout_start: np.ndarray, bout_end: np.ndarray, ic: np.ndarray, next_ic: np.ndarray,
    excluded: np.ndarray, start: np.ndarray, end: np.ndarray,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:  # fmt: skip
    """For each turn ``(start[j], end[j])``: whether a walking span overlaps it (a bout, or a
    stride not ``excluded`` from its contact to its next; ``lo < end[j]`` and ``hi > start[j]``,
    a NaN overlapping nothing), and the smallest start and largest end of those that do."""
    n = start.shape[0]
    hit = np.zeros(n, dtype=np.bool_)
    first = np.full(n, np.inf)
    last = np.full(n, -np.inf)
    for j in range(n):
        for k in range(bout_start.shape[0] + ic.shape[0]):
            if k < bout_start.shape[0]:
                lo, hi = bout_start[k], bout_end[k]
            else:
                i = k - bout_start.shape[0]
                if excluded[i]:
                    continue
                lo, hi = ic[i], next_ic[i]
            if lo < end[j] and hi > start[j]:
                hit[j] = True
                first[j] = min(first[j], lo)
                last[j] = max(last[j], hi)
    return hit, first, last


#: Largest gap (s) between two feet's turns of one walker that are one turn when the walker's
#: stride time is unknown (no measured stride): about one stride.
TURN_MERGE_GAP_S = 1.0


def _same_turn(a: Turn, b: Turn, gap_s: float) -> bool:
    """Two feet's turns that are one: one detector, no unit in common (a merged turn holds
    each foot's once), and overlapping, or turning
    the same way less than ``gap_s`` apart (the feet alternate: one foot's last turning
    stride can end before the other's first one starts)."""
    if a.algorithm != b.algorithm or set(a.unit.split("+")) & set(b.unit.split("+")):
        return False  # a unit's next turn is another turn, even after a merge
    if a.start_s < b.end_s and b.start_s < a.end_s:
        return True
    return bool(
        np.sign(a.angle_deg) == np.sign(b.angle_deg)
        and a.start_s < b.end_s + gap_s and b.start_s < a.end_s + gap_s
    )  # fmt: skip


def _union(a: Turn, b: Turn) -> Turn:
    angles = [x for x in (a.angle_deg, b.angle_deg) if np.isfinite(x)]
    units = list(dict.fromkeys(a.unit.split("+") + b.unit.split("+")))
    return Turn(
        min(a.start_s, b.start_s), max(a.end_s, b.end_s),
        float(np.mean(angles)) if angles else float("nan"),
        float(np.fmax(a.peak_rate_dps, b.peak_rate_dps)), "+".join(units), b.algorithm,
    )  # fmt: skip


def walker_turns(
    turns: list[Turn], units: Mapping[str, GaitUnit], gap_s: float = TURN_MERGE_GAP_S
) -> list[Turn]:
    """The walker's turns: the turns one detector found on the two feet's units that are the
    same turn (overlapping, or the same direction less than ``gap_s`` apart: a stride) are one
    turn (their union, the mean of the feet's angles and the larger peak rate)."""
    out: list[Turn] = []
    for turn in sorted(turns, key=lambda t: t.start_s):
        side = units[turn.unit].side if turn.unit in units else "center"
        if side not in SIDES:  # a trunk unit's turn joins none (no pass over the others)
            out.append(turn)
            continue
        for k, seen in enumerate(out):
            first = units.get(seen.unit.split("+")[0])
            if first is not None and first.side in SIDES and _same_turn(seen, turn, gap_s):
                out[k] = _union(seen, turn)
                break
        else:
            out.append(turn)
    return out


def stride_time_s(strides: StrideFrame) -> float:
    """The median time (s) of the measured strides, :data:`TURN_MERGE_GAP_S` without any."""
    return float(
        _median_duration(
            np.ascontiguousarray(strides.ic, dtype=np.float64),
            np.ascontiguousarray(strides.next_ic, dtype=np.float64),
            np.ascontiguousarray(strides.excluded, dtype=np.bool_), TURN_MERGE_GAP_S,
        )
    )  # fmt: skip


@njit(cache=True, nogil=True)
def _median_duration(
    ic: np.ndarray, next_ic: np.ndarray, excluded: np.ndarray, default: float
) -> float:
    """``np.median`` of the finite ``next_ic - ic`` of the rows not ``excluded`` (the middle
    one sorted, or the two middle ones' sum halved), ``default`` without any."""
    duration = np.empty(ic.shape[0])
    m = 0
    for k in range(ic.shape[0]):
        d = next_ic[k] - ic[k]
        if not excluded[k] and np.isfinite(d):
            duration[m] = d
            m += 1
    if m == 0:
        return default
    duration[:m].sort()
    half = m // 2
    return float(duration[half] if m % 2 else (duration[half - 1] + duration[half]) / 2.0)

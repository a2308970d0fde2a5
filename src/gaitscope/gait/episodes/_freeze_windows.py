"""What the freezing detectors share: dead units, the score, and episodes from window scores."""

from __future__ import annotations

import numpy as np
from numba import njit

from gaitscope.gait._types import Episode, FloatArray, GaitUnit


@njit(cache=True, nogil=True)
def _varies(x: FloatArray) -> bool:
    """Whether ``x`` holds two different finite values (its finite values' range is not 0)."""
    first = np.nan
    for v in x:
        if np.isfinite(v):
            if first != first:
                first = v
            elif v != first:
                return True
    return False


def dead_accelerometer(unit: GaitUnit) -> str | None:
    """Why the unit's vertical acceleration cannot be used (None when it can)."""
    if not unit.has("acc", ("z",)):
        return "has no vertical (z) accelerometer axis"
    if not _varies(unit.axis("acc", "z")):  # float64, any strides (no copy)
        return "its vertical accelerometer is dead (constant or without a finite value)"
    return None


def margin_score(*margins: FloatArray) -> FloatArray:
    """A 0–1 score that is above 0.5 exactly where every margin is positive: the logistic of
    the smallest margin (not a calibrated probability)."""
    return np.asarray(1.0 / (1.0 + np.exp(-np.minimum.reduce(margins))))


def smooth(x: FloatArray, windows: int) -> FloatArray:
    """Running mean over ``windows`` values (edges repeated)."""
    if windows <= 1 or x.shape[0] == 0:
        return x
    half = windows // 2
    # np.pad's "edge" values, without its Python-level machinery
    padded = np.concatenate((np.full(half, x[0]), x, np.full(windows - 1 - half, x[-1])))
    return np.asarray(np.convolve(padded, np.ones(windows) / windows, mode="valid"))


@njit(cache=True, nogil=True)
def _scored_runs(
    centres: FloatArray, score: FloatArray, hop_s: float, merge_gap_s: float, min_s: float
) -> tuple[FloatArray, FloatArray, FloatArray]:
    """Start, end (s) and largest score of each episode of :func:`episodes_from_scores`, in
    one pass: runs of windows above 0.5, joined when less than ``merge_gap_s`` apart, kept
    when at least ``min_s`` long (1 ns of slack); the largest as ``np.max`` takes it (NaN
    when a window's score is NaN)."""
    n = score.shape[0]
    first, last = np.empty(n, dtype=np.int64), np.empty(n, dtype=np.int64)
    m = 0
    i = 0
    while i < n:
        if not score[i] > 0.5:
            i += 1
            continue
        j = i
        while j + 1 < n and score[j + 1] > 0.5:
            j += 1
        if m > 0 and centres[i] - centres[last[m - 1]] - hop_s < merge_gap_s - 1e-9:
            last[m - 1] = j
        else:
            first[m], last[m] = i, j
            m += 1
        i = j + 1
    starts, ends, best = np.empty(m), np.empty(m), np.empty(m)
    k = 0
    for r in range(m):
        start, end = centres[first[r]] - hop_s / 2, centres[last[r]] + hop_s / 2
        if not end - start >= min_s - 1e-9:
            continue
        top = score[first[r]]
        for w in range(first[r] + 1, last[r] + 1):
            v = score[w]
            if np.isnan(v) or np.isnan(top):
                top = np.nan
            elif v > top:
                top = v
        starts[k], ends[k], best[k] = start, end, top
        k += 1
    return starts[:k], ends[:k], best[:k]


def episodes_from_scores(
    centres: FloatArray, score: FloatArray, hop_s: float, merge_gap_s: float, min_s: float,
    kind: str, unit: str,
) -> tuple[Episode, ...]:  # fmt: skip
    """Runs of windows scoring above 0.5 (each window covers its centre ± hop/2), runs less
    than ``merge_gap_s`` apart joined, runs shorter than ``min_s`` dropped; each episode's
    score is its largest window score."""
    starts, ends, best = _scored_runs(
        np.ascontiguousarray(centres, dtype=np.float64),
        np.ascontiguousarray(score, dtype=np.float64), float(hop_s), float(merge_gap_s),
        float(min_s),
    )  # fmt: skip
    return tuple(
        Episode(kind, start, end, unit, top)
        for start, end, top in zip(starts.tolist(), ends.tolist(), best.tolist(), strict=True)
    )

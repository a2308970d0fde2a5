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


@njit(cache=True, nogil=True)
def _negated_margin(
    log_fi: FloatArray, log_power: FloatArray, log_fi_threshold: float, fi_scale: float,
    log_min_power: float, power_scale: float,
) -> FloatArray:  # fmt: skip
    """Minus the smaller of each window's two log-margins, ``(log_fi - log_fi_threshold) /
    fi_scale`` and ``(log_power - log_min_power) / power_scale`` (a NaN margin when either
    is, the one ``np.minimum`` returns: the first)."""
    out = np.empty(log_fi.shape[0])
    for k in range(log_fi.shape[0]):
        a = (log_fi[k] - log_fi_threshold) / fi_scale
        b = (log_power[k] - log_min_power) / power_scale
        out[k] = -(a if a != a else b if b != b else a if a <= b else b)
    return out


def freeze_score(
    log_fi: FloatArray, log_power: FloatArray, fi_threshold: float, min_power_g2: float,
    fi_scale: float, power_scale: float,
) -> FloatArray:  # fmt: skip
    """Each window's 0–1 freezing score, above 0.5 exactly where both the log freeze index
    and the log power exceed their thresholds: the logistic of the smaller log-margin
    (scaled by ``fi_scale``, ``power_scale``; not a calibrated probability). The margins in
    numba, the logistic's exponential NumPy's."""
    neg = _negated_margin(
        np.ascontiguousarray(log_fi, dtype=np.float64),
        np.ascontiguousarray(log_power, dtype=np.float64), float(np.log(fi_threshold)),
        float(fi_scale), float(np.log(min_power_g2)), float(power_scale),
    )  # fmt: skip
    return np.asarray(1.0 / (1.0 + np.exp(neg)))


@njit(cache=True, nogil=True)
def _padded_votes(x: FloatArray, before: int, after: int) -> FloatArray:
    """``x`` with its values that are not finite made −inf (no vote), its first value
    repeated ``before`` times before it and its last ``after`` times after it."""
    n = x.shape[0]
    out = np.empty(n + before + after)
    for i in range(n):
        v = x[i]
        out[before + i] = v if np.isfinite(v) else -np.inf
    for i in range(before):
        out[i] = out[before]
    for i in range(after):
        out[before + n + i] = out[before + n - 1]
    return out


def smoothed_votes(x: FloatArray, windows: int) -> FloatArray:
    """Running mean over ``windows`` values (edges repeated) of ``x`` with its values that
    are not finite made −inf (no vote): the padding in numba, the mean NumPy's
    ``np.convolve``."""
    x = np.ascontiguousarray(x, dtype=np.float64)
    if windows <= 1 or x.shape[0] == 0:
        return _padded_votes(x, 0, 0)
    half = windows // 2
    padded = _padded_votes(x, half, windows - 1 - half)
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

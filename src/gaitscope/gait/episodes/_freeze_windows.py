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


def episodes_from_scores(
    centres: FloatArray, score: FloatArray, hop_s: float, merge_gap_s: float, min_s: float,
    kind: str, unit: str,
) -> tuple[Episode, ...]:  # fmt: skip
    """Runs of windows scoring above 0.5 (each window covers its centre ± hop/2), runs less
    than ``merge_gap_s`` apart joined, runs shorter than ``min_s`` dropped; each episode's
    score is its largest window score."""
    on = score > 0.5
    if not on.any():  # the usual case: no window scores
        return ()
    edges = np.diff(np.concatenate(([0], on.astype(np.int8), [0])))
    starts, stops = np.flatnonzero(edges == 1), np.flatnonzero(edges == -1) - 1
    runs: list[list[int]] = []
    for a, b in zip(starts, stops, strict=True):
        if runs and centres[a] - centres[runs[-1][1]] - hop_s < merge_gap_s - 1e-9:
            runs[-1][1] = int(b)
        else:
            runs.append([int(a), int(b)])
    out = []
    for first, last in runs:
        start, end = centres[first] - hop_s / 2, centres[last] + hop_s / 2
        if end - start >= min_s - 1e-9:
            out.append(
                Episode(
                    kind, float(start), float(end), unit, float(np.max(score[first : last + 1]))
                )
            )
    return tuple(out)

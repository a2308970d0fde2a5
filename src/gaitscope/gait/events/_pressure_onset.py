"""Load onset of pressure cells from their own baseline noise (no share of a walk maximum).

A force-sensing resistor reads nothing until its activation force, then rises non-linearly;
a share of the walk's peak load is therefore crossed late by a cell that rises slowly, and
how late depends on how strongly the rest of the foot loads. The onset here needs no peak:

* each live cell's *unloaded level* and *noise* are the median and the robust SD (1.4826 ×
  the median absolute deviation) of its load over the swings (every sample outside the
  stances found by the contact level), the SD at least half the reading's resolution (the
  smallest step between its distinct values: a noise-free cell, such as a force insole that
  reads exactly 0 in the air, is loaded from its first step up);
* a cell is *loaded* where its load exceeds the unloaded level by ``k`` × its noise;
* a stance's **initial contact** is the earliest onset over the cells loaded at the stance's
  first sample: searching back from there while the cell stays loaded (back to the previous
  stance's end at most; a cell that never unloaded in between is not used), its first loaded
  sample ``j``, refined between ``j − 1`` and ``j`` (sub-sample time):

  - ``extrapolated``: the rising edge through samples ``j`` and ``j + 1`` extended back to
    the unloaded level (exact for a load that rises linearly), kept within the interval;
  - ``crossing``: where the load rises through the loaded level, interpolated linearly
    (lands near the last unloaded sample).

Toe off is not placed this way: a cell's load fades slowly after push-off (on gaitpdb the
last cell returns to its noise several tens of ms after the total-force threshold that is
the reference for toe off), so the detector keeps the contact level's crossing for it.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from gaitscope.gait._types import FloatArray

#: Robust SD of a normal sample from its median absolute deviation.
MAD_TO_SD = 1.4826


@dataclass(frozen=True)
class CellNoise:
    """Per cell: the unloaded level and the noise (robust SD) of its load, sensor unit."""

    level: FloatArray
    sd: FloatArray

    def loaded(self, k: float) -> FloatArray:
        """(C,) the load above which each cell is loaded."""
        return np.asarray(self.level + k * self.sd)


def resolution(values: FloatArray) -> float:
    """The smallest step between the distinct finite values of a reading (0 when constant)."""
    v = np.unique(values[np.isfinite(values)])
    steps = np.diff(v)
    steps = steps[steps > 1e-9 * max(1.0, float(np.max(np.abs(v))) if v.size else 1.0)]
    return float(np.min(steps)) if steps.size else 0.0


def swing_mask(n: int, starts: np.ndarray, stops: np.ndarray) -> np.ndarray:
    """(N,) True outside the stances ``starts[i]:stops[i]``."""
    inside = np.zeros(n + 1, dtype=np.int64)
    np.add.at(inside, starts, 1)
    np.add.at(inside, stops, -1)
    return np.asarray(np.cumsum(inside[:-1]) == 0)


def cell_noise(loads: FloatArray, raw: FloatArray, swing: np.ndarray) -> CellNoise:
    """Unloaded level and noise of each cell (see the module) from its swing samples."""
    level = np.zeros(loads.shape[0])
    sd = np.zeros(loads.shape[0])
    for c in range(loads.shape[0]):
        x = loads[c][swing]
        x = x[np.isfinite(x)]
        floor = 0.5 * resolution(raw[c])
        if x.shape[0] == 0:
            sd[c] = floor
            continue
        level[c] = float(np.median(x))
        sd[c] = max(MAD_TO_SD * float(np.median(np.abs(x - level[c]))), floor)
    return CellNoise(level, sd)


def _refine(time: FloatArray, x: FloatArray, j: int, base: float, loaded: float, how: str) -> float:
    """Sub-sample onset between the unloaded sample ``j − 1`` and the loaded sample ``j``
    (``how``: ``extrapolated`` or ``crossing``, see the module)."""
    dt = time[j] - time[j - 1]
    if how == "extrapolated" and j + 1 < x.shape[0] and np.isfinite(x[j + 1]) and x[j + 1] > x[j]:
        back = (x[j] - base) / (x[j + 1] - x[j])  # samples back to the unloaded level
        return float(time[j] - min(max(back, 0.0), 1.0) * dt)
    a, b = x[j - 1], x[j]
    f = (loaded - a) / (b - a) if b > a else 1.0
    return float(time[j - 1] + min(max(f, 0.0), 1.0) * dt)


def onset_time(
    time: FloatArray, loads: FloatArray, noise: CellNoise, loaded: FloatArray, at: int,
    bound: int, how: str,
) -> float:  # fmt: skip
    """Earliest onset over the cells loaded at sample ``at``, searching back no further than
    sample ``bound + 1`` (a cell still loaded there, or next to a gap, is not used); NaN when
    no cell qualifies. ``loaded`` is ``noise.loaded(k)``, made once for all stances."""
    best = np.nan
    for c in range(loads.shape[0]):
        x = loads[c]
        if not x[at] > loaded[c]:
            continue
        j = at
        while j - 1 > bound and x[j - 1] > loaded[c]:
            j -= 1
        if j - 1 <= bound or not np.isfinite(x[j - 1]):
            continue
        t = _refine(time, x, j, noise.level[c], loaded[c], how)
        best = t if not best <= t else best
    return float(best)

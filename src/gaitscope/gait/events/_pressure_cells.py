"""Pressure cells of one foot: live cells, drift-adapting baselines, loads and cell regions.

Shared by the pressure event detector and the loading-pattern estimator. A cell's *baseline*
is its unloaded level, tracked as the running minimum over ``baseline_window_s`` (the foot
is in the air at least once per stride, so the minimum over a few strides is the unloaded
reading even as the cell drifts with temperature or creep), smoothed by a running mean over
the same window. Its *load* is the reading above the baseline (never negative), in the
sensor's calibrated unit (N for force sensors, counts for raw resistive cells).

A cell is *dead* when it is constant or has no finite value, and *weak* when its load never
reaches ``WEAK_FRACTION`` of the strongest cell's typical peak (a cell that lost contact with
the foot, or broke): both are left out, and the unit's notes say so.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field, replace

import numpy as np
from numba import njit

from gaitscope.gait._signal import fill_gaps
from gaitscope.gait._types import FloatArray, GaitUnit

#: A cell whose typical peak load is below this share of the strongest cell's is weak.
WEAK_FRACTION = 0.05
#: Percentile of a load taken as its typical peak (robust to single spikes).
PEAK_PERCENTILE = 99.0
#: Share of the layout's extent (along and across the foot) the live cells must span for a
#: centre-of-pressure path.
SPAN_FRACTION = 0.5


@njit(cache=True, nogil=True)
def running_min(x: FloatArray, half: int) -> FloatArray:
    """Minimum of ``x`` over ``i − half … i + half`` for every sample (monotonic deque)."""
    n = x.shape[0]
    out = np.empty(n)
    queue = np.empty(n, dtype=np.int64)
    head, tail = 0, 0
    j = 0  # next sample to enter the window
    for i in range(n):
        stop = min(n - 1, i + half)
        while j <= stop:
            while tail > head and x[queue[tail - 1]] >= x[j]:
                tail -= 1
            queue[tail] = j
            tail += 1
            j += 1
        while queue[head] < i - half:
            head += 1
        out[i] = x[queue[head]]
    return out


def running_mean(x: FloatArray, half: int) -> FloatArray:
    """Mean of ``x`` over ``i − half … i + half`` (shorter at the ends)."""
    c = np.concatenate(([0.0], np.cumsum(x)))
    n = x.shape[0]
    lo = np.maximum(np.arange(n) - half, 0)
    hi = np.minimum(np.arange(n) + half + 1, n)
    return np.asarray((c[hi] - c[lo]) / (hi - lo))


@dataclass(frozen=True, eq=False)
class CellLoads:
    """The live cells of one foot and their loads.

    Attributes
    ----------
    names
        Live cells, in the device's order.
    loads
        (C, N) load of each live cell above its baseline (sensor unit), NaN where the reading
        is not usable.
    baselines
        (C, N) the baselines.
    peaks
        (C,) typical peak load of each live cell.
    positions
        (C, 2) x forward, y right (m) of each live cell, NaN when the device gives none.
    unit
        The loads' unit.
    notes
        Sentences about dead or weak cells.
    layout
        Every cell of the device description with its position (x forward, y right, m),
        live or not: the regions are the layout's (which cell is the heel is anatomy, not
        what is alive).
    left_out
        The device's cells left out (dead or weak), in the device's order.
    """

    names: tuple[str, ...]
    loads: FloatArray
    baselines: FloatArray
    peaks: FloatArray
    positions: FloatArray
    unit: str
    notes: tuple[str, ...] = field(default=())
    layout: Mapping[str, tuple[float, float]] = field(default_factory=dict)
    left_out: tuple[str, ...] = field(default=())

    @property
    def total(self) -> FloatArray:
        """(N,) the foot's total load (sum of the live cells)."""
        return np.asarray(np.sum(self.loads, axis=0)) if self.names else np.zeros(0)

    def _layout_x(self) -> tuple[tuple[str, ...], FloatArray]:
        """The layout's cells and their forward positions (the live cells' own positions
        when the device gives no layout)."""
        if self.layout:
            names = tuple(self.layout)
            return names, np.array([self.layout[n][0] for n in names], dtype=np.float64)
        return self.names, np.asarray(self.positions[:, 0], dtype=np.float64)

    def region_cells(self, name: str) -> tuple[str, ...]:
        """The device's cells (live or not) in one region of the layout: ``heel`` (the rear
        third of the cells' span along the foot), ``forefoot`` (the front half), ``toe`` (the
        front-most 15 %) or ``metatarsal`` (forefoot without toe); empty without positions."""
        names, x = self._layout_x()
        if not np.isfinite(x).all() or x.shape[0] < 2 or np.ptp(x) <= 0:
            return ()
        lo, span = float(np.min(x)), float(np.ptp(x))
        masks = {
            "heel": x <= lo + span / 3,
            "forefoot": x >= lo + span / 2,
            "toe": x >= lo + 0.85 * span,
        }
        masks["metatarsal"] = masks["forefoot"] & ~masks["toe"]
        return tuple(n for n, m in zip(names, masks[name], strict=True) if m)

    def region(self, name: str) -> np.ndarray:
        """Indices (into :attr:`names`) of the live cells in one region of the layout
        (:meth:`region_cells`); empty without positions or when the region's cells are all
        left out."""
        inside = set(self.region_cells(name))
        return np.array([k for k, n in enumerate(self.names) if n in inside], dtype=np.intp)

    def dead_regions(self) -> tuple[str, ...]:
        """The regions (``heel``, ``metatarsal``, ``toe``) the layout has cells in but whose
        cells are all left out."""
        return tuple(r for r in ("heel", "metatarsal", "toe")
                     if self.region_cells(r) and self.region(r).shape[0] == 0)  # fmt: skip

    def spans_foot(self) -> bool:
        """Whether the live cells span the foot: at least half the layout's extent along and
        across it (a centre of pressure from cells on one part of the foot only moves
        between them: its path is not the foot's)."""
        if not np.isfinite(self.positions).all() or self.positions.shape[0] < 2:
            return False
        if not self.layout:
            return True
        every = np.array(list(self.layout.values()), dtype=np.float64)
        full = np.ptp(every, axis=0)
        live = np.ptp(self.positions, axis=0)
        return bool(np.all((full <= 0) | (live >= SPAN_FRACTION * full)))

    def heel_lost(self) -> bool:
        """Whether the layout has heel cells but none live: the foot's contacts are then the
        forefoot's landing, and times from the contact are not a heel strike's."""
        return bool(self.region_cells("heel")) and self.region("heel").shape[0] == 0

    def lost_note(self, label: str, dead: tuple[str, ...]) -> str | None:
        """One sentence for the foot when left-out cells cost parameters (the heel or the
        forefoot without a live cell: no foot flat or heel off; cells no longer spanning
        the foot: no centre-of-pressure path), else None. ``dead``: the left-out cells that
        read nothing (the others barely load)."""
        lost = []
        if any(self.region_cells(r) and self.region(r).shape[0] == 0
               for r in ("heel", "forefoot")):  # fmt: skip
            lost.append("foot flat, heel off")
        if self.heel_lost():
            lost.append("stance, swing, step and double-support times, metatarsal and toe loading")
        if not self.spans_foot():
            lost.append("the centre-of-pressure path")
        if not lost or not self.left_out:
            return None
        weak = tuple(n for n in self.left_out if n not in dead)
        said = [
            f"{_and(d)} {'cell reads' if len(d) == 1 else 'cells read'} nothing"
            for d in (tuple(n for n in self.left_out if n in dead),)
            if d
        ]
        if weak:
            said.append(
                f"{_and(weak)} {'cell barely loads' if len(weak) == 1 else 'cells barely load'}"
            )
        verb = "are" if len(lost) > 1 else "is"
        listed = lost[0] if len(lost) == 1 else f"{', '.join(lost[:-1])} and {lost[-1]}"
        landing = " (the forefoot's landing)" if "stance" in listed else ""
        return (f"{label}: {'; '.join(said)}: {listed} {verb} not reported; contacts from the "
                f"cells left{landing}")  # fmt: skip


def _and(names: tuple[str, ...]) -> str:
    return names[0] if len(names) == 1 else f"{', '.join(names[:-1])} and {names[-1]}"


def cell_loads(unit: GaitUnit, baseline_window_s: float, unit_name: str = "") -> CellLoads:
    """Live cells, baselines and loads of ``unit``'s pressure sensor (see the module),
    computed once per baseline window and shared (events, loading pattern, temporal)."""
    key = f"cell_loads:{baseline_window_s!r}"
    cells = unit.derived(key, lambda: _cell_loads(unit, baseline_window_s))
    return cells if cells.unit == unit_name else replace(cells, unit=unit_name)


def _cell_loads(unit: GaitUnit, baseline_window_s: float, unit_name: str = "") -> CellLoads:
    given = unit.pressure or {}
    names: list[str] = []
    rows: list[FloatArray] = []
    bases: list[FloatArray] = []
    notes: list[str] = []
    half = max(1, round(baseline_window_s * unit.fs / 2))
    usable = np.asarray(unit.valid, dtype=bool)
    for name, values in given.items():
        x = np.asarray(values, dtype=np.float64)
        finite = x[np.isfinite(x)]
        if finite.shape[0] < 2 or float(np.ptp(finite)) == 0.0:
            stuck = f"constant at {finite[0]:g}" if finite.shape[0] else "without a finite value"
            notes.append(f"{unit.label}: pressure cell {name} is dead ({stuck}); left out")
            continue
        filled = fill_gaps(x)
        base = running_mean(running_min(filled, half), half)
        load = np.maximum(filled - base, 0.0)
        load[~np.isfinite(x) | ~usable] = np.nan
        names.append(name)
        rows.append(load)
        bases.append(base)
    layout = {n: unit.cell_positions[n] for n in given if n in unit.cell_positions}
    if not names:
        empty = np.zeros((0, unit.n_samples))
        return CellLoads((), empty, empty, np.zeros(0), np.zeros((0, 2)), unit_name, tuple(notes),
                         layout, tuple(given))  # fmt: skip
    loads = np.vstack(rows)
    peaks = np.array([np.nanpercentile(r, PEAK_PERCENTILE) for r in loads])
    weak = peaks < WEAK_FRACTION * float(np.max(peaks))
    for k in np.flatnonzero(weak):
        share = 100 * peaks[k] / np.max(peaks)
        notes.append(
            f"{unit.label}: pressure cell {names[k]} barely loads ({share:.0f} % of the "
            "strongest cell's load); left out"
        )
    keep = ~weak
    positions = np.array(
        [unit.cell_positions.get(n, (np.nan, np.nan)) for n in names], dtype=np.float64
    ).reshape(-1, 2)
    live = {n for n, k in zip(names, keep, strict=True) if k}
    cells = CellLoads(
        tuple(n for n, k in zip(names, keep, strict=True) if k), loads[keep],
        np.vstack(bases)[keep], peaks[keep], positions[keep], unit_name, tuple(notes),
        layout, tuple(n for n in given if n not in live),
    )  # fmt: skip
    lost = cells.lost_note(unit.label, tuple(n for n in given if n not in names))
    return cells if lost is None else replace(cells, notes=(lost,))

"""Loading pattern, centre of pressure and per-cell curves from pressure insoles.

From each live cell's load above its drifting baseline (:mod:`gaitscope.gait.events.
_pressure_cells`) over a stride's stance (initial to final contact):

* **foot flat** and **heel off** (% of the stride): when the heel and the forefoot cells are
  first and last loaded together (:func:`gaitscope.gait.events.pressure_insole.flat_phase`);
* **loading pattern**: the delay from initial contact until the metatarsal cells and the toe
  cell(s) are loaded (more than ``cell_fraction`` of their region's typical peak), whether
  the heel loaded first (``heel_first``: 1 or 0) and whether the foot rolled over in the
  order heel → metatarsals → toe (``rollover``: 1 or 0);
* **centre of pressure** (CoP) from the cells' positions in the device description, the
  load-weighted mean position over the samples where the foot carries more than
  ``cop_min_fraction`` of its typical peak: its forward travel from the first to the last
  of them (``cop_progression``) and its medio-lateral range (``cop_ml_range``). With four
  cells (ECnsole) the CoP is a coarse estimate: it moves between the cells' positions only;
* **peak load** of every cell (the sensor's unit: N for force sensors, counts for raw
  resistive cells); in counts (or an unknown unit), or in different units on the two feet,
  the two insoles' peak loads are not comparable (``sides_comparable`` false: no symmetry
  index or ratio);
* cycle-normalised curves (101 points, initial contact to the next) of every cell's load
  and of the CoP's forward position (NaN in swing).

Regions (heel: rear third of the cells' span along the foot; forefoot: front half; toe: the
front-most 15 %; metatarsal: forefoot without toe) are those of the device's cell layout,
dead cells included (which cell is the heel is anatomy, not what is alive), and need the
cells' positions; without them only the peak loads and the load curves are given. A region
whose cells are all dead or weak gives none of the values that need it (foot flat and heel
off without a heel or forefoot cell), and the centre of pressure needs live cells spanning
half the layout along and across the foot; the foot's warning says which cells read nothing.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from gaitscope.gait._cycles import unit_cycles
from gaitscope.gait._registry import register
from gaitscope.gait._types import (
    CycleSet,
    FloatArray,
    GaitContext,
    GaitUnit,
    ParameterOutput,
    StrideColumn,
)
from gaitscope.gait.events._pressure_cells import PEAK_PERCENTILE, CellLoads, cell_loads
from gaitscope.gait.events.pressure_insole import BASELINE_WINDOW_S, flat_phase, region_load
from gaitscope.params import ParamSpec

PARAMS = (
    ParamSpec(
        name="cell_fraction", label="Cell loaded", default=0.1, min=0.01, max=0.9,
        help="Share of a region's typical peak load above which it is loaded.",
    ),
    ParamSpec(
        name="cop_min_fraction", label="CoP from", default=0.1, min=0.01, max=0.9,
        help="Share of the foot's typical peak load above which the centre of pressure is "
        "computed (lighter loads give a noisy position).",
    ),
    ParamSpec(
        name="baseline_window_s", label="Baseline window", default=BASELINE_WINDOW_S, min=0.5,
        max=60.0, unit="s", help="Window of each cell's running unloaded level.",
    ),
)  # fmt: skip

#: Pressure units that are a sensor's own, not a physical quantity (an uncalibrated resistive
#: cell's counts; an unknown unit): two insoles' values in them are not comparable.
RAW_UNITS = frozenset({"counts", ""})

#: Column name -> (label, unit or None for the sensor's, description).
DESCRIBED: dict[str, tuple[str, str | None, str]] = {
    "foot_flat_pct": ("Foot flat", "%", "Heel and forefoot first loaded together, from "
                      "initial contact, as a share of the stride."),
    "heel_off_pct": ("Heel off", "%", "Heel and forefoot last loaded together, as a share "
                     "of the stride."),
    "metatarsal_loading_s": ("Metatarsal loading", "s", "Initial contact to the metatarsal "
                             "cells' loading."),
    "toe_loading_s": ("Toe loading", "s", "Initial contact to the toe cell's loading."),
    "heel_first": ("Heel first", "", "1 when the heel cells loaded first, else 0."),
    "rollover": ("Heel-to-toe roll-over", "", "1 when the cells loaded heel, then "
                 "metatarsals, then toe, else 0."),
    "cop_progression": ("CoP progression", "m", "Forward travel of the centre of pressure "
                        "over the stance."),
    "cop_ml_range": ("CoP medio-lateral range", "m", "Side-to-side range of the centre of "
                     "pressure over the stance."),
}  # fmt: skip


def _onset(load: FloatArray | None, time: FloatArray, i: int, j: int, level: float) -> float:
    """Time of the first sample in ``[i, j)`` where ``load`` exceeds ``level`` (NaN if none)."""
    if load is None:
        return float("nan")
    above = np.flatnonzero(load[i:j] > level)
    return float(time[i + above[0]]) if above.shape[0] else float("nan")


def centre_of_pressure(cells: CellLoads, min_fraction: float) -> tuple[FloatArray, FloatArray]:
    """(N,) forward and rightward CoP position (m); NaN where the foot carries less than
    ``min_fraction`` of its typical peak, the cells have no positions or the live cells do
    not span the foot (:meth:`CellLoads.spans_foot`: a dead heel or lateral cell)."""
    total = cells.total
    n = total.shape[0]
    if not cells.spans_foot():
        return np.full(n, np.nan), np.full(n, np.nan)
    with np.errstate(invalid="ignore", divide="ignore"):
        x = cells.positions[:, 0] @ cells.loads / total
        y = cells.positions[:, 1] @ cells.loads / total
    light = ~(total > min_fraction * float(np.nanpercentile(total, PEAK_PERCENTILE)))
    x[light], y[light] = np.nan, np.nan
    return np.asarray(x), np.asarray(y)


def _side(
    ctx: GaitContext, unit: GaitUnit, cells: CellLoads, rows: np.ndarray, params: dict[str, Any]
) -> tuple[dict[str, FloatArray], list[CycleSet]]:
    st = ctx.strides
    ic, fc, nxt = st.ic[rows], st.fc[rows], st.next_ic[rows]
    t = unit.time
    m = rows.shape[0]
    out = {k: np.full(m, np.nan) for k in DESCRIBED}
    ff, ho = flat_phase(cells, t, ic, fc, params["cell_fraction"])
    out["foot_flat_pct"] = 100 * (ff - ic) / (nxt - ic)
    out["heel_off_pct"] = 100 * (ho - ic) / (nxt - ic)
    regions = {r: region_load(cells, r) for r in ("heel", "metatarsal", "toe")}
    cop_x, cop_y = centre_of_pressure(cells, params["cop_min_fraction"])
    peaks = {name: np.full(m, np.nan) for name in cells.names}
    level = params["cell_fraction"]
    heel_lost = cells.heel_lost()
    for k in range(m):
        if not (np.isfinite(ic[k]) and np.isfinite(fc[k])):
            continue
        i, j = (int(v) for v in np.searchsorted(t, [ic[k], fc[k]]))
        j = max(j, i + 1)
        for c, name in enumerate(cells.names):
            peaks[name][k] = float(np.nanmax(cells.loads[c, i:j]))
        onsets = {r: _onset(load, t, i, j, level) for r, load in regions.items()}
        if not heel_lost:  # else the contact is the forefoot's landing, not a heel strike
            out["metatarsal_loading_s"][k] = onsets["metatarsal"] - ic[k]
            out["toe_loading_s"][k] = onsets["toe"] - ic[k]
        h, mt, toe = onsets["heel"], onsets["metatarsal"], onsets["toe"]
        if np.isfinite([h, mt, toe]).all():
            out["heel_first"][k] = float(h <= mt and h <= toe)
            out["rollover"][k] = float(h <= mt <= toe)
        stance = np.flatnonzero(np.isfinite(cop_x[i:j]))
        if stance.shape[0] >= 2:
            out["cop_progression"][k] = cop_x[i + stance[-1]] - cop_x[i + stance[0]]
            out["cop_ml_range"][k] = float(np.ptp(cop_y[i + stance]))
    for name, v in peaks.items():
        out[f"peak_{name}"] = v
    cycles = [
        CycleSet(f"pressure_{name}", unit.side, f"Pressure, {name}", cells.unit,
                 rows.astype(np.int64), unit_cycles(unit, cells.loads[c], ic, nxt),
                 "pressure_loading")
        for c, name in enumerate(cells.names)
    ]  # fmt: skip
    if np.isfinite(cop_x).any():
        cycles.append(CycleSet("cop_forward", unit.side, "Centre of pressure, forward", "m",
                               rows.astype(np.int64), unit_cycles(unit, cop_x, ic, nxt),
                               "pressure_loading"))  # fmt: skip
    return out, cycles


def pressure_loading(ctx: GaitContext, params: dict[str, Any]) -> ParameterOutput:
    """Loading pattern, CoP and cell curves of every stride with a pressure insole."""
    st = ctx.strides
    n = len(st)
    cols: dict[str, FloatArray] = {}
    units: dict[str, str] = {}
    side_units: set[str] = set()
    cycles: list[CycleSet] = []
    for side in ("left", "right"):
        unit = ctx.unit_for(side, "foot")
        rows = st.of_side(side)
        if unit is None or not unit.has("pressure") or rows.shape[0] == 0:
            continue
        cells = cell_loads(unit, params["baseline_window_s"], unit.pressure_unit or "counts")
        if not cells.names:
            continue
        side_units.add(cells.unit)
        values, side_cycles = _side(ctx, unit, cells, rows, params)
        for name, v in values.items():
            cols.setdefault(name, np.full(n, np.nan))[rows] = v
            if name.startswith("peak_"):
                units[name] = cells.unit
        cycles.extend(side_cycles)
    columns = []
    for name, v in cols.items():
        if not np.isfinite(v).any():
            continue
        if name in DESCRIBED:
            label, unit_name, text = DESCRIBED[name]
        else:
            cell = name.removeprefix("peak_")
            label, unit_name, text = (
                f"Peak load, {cell}",
                units[name],
                f"Largest load of the {cell} cell over the stance (above its baseline).",
            )
        # peak loads of the two insoles: comparable in one physical unit only
        physical = len(side_units) == 1 and not side_units & RAW_UNITS
        comparable = name in DESCRIBED or physical
        columns.append(StrideColumn(name, label, unit_name or "", v, text,
                                    sides_comparable=comparable))  # fmt: skip
    return ParameterOutput(columns=tuple(columns), cycles=tuple(cycles))


register(
    name="pressure_loading",
    label="Loading pattern and centre of pressure (pressure insoles)",
    family="parameters",
    segments=("foot",),
    requires=("pressure",),
    params=PARAMS,
    outputs=(*DESCRIBED, "peak_<cell>"),
    help="Foot flat and heel off, the delay to metatarsal and toe loading, heel-first and "
    "heel-to-toe roll-over, the centre of pressure's progression and side-to-side range, each "
    "cell's peak load and cycle curve.",
    references=(
        "Hausdorff JM et al. (1995) J Biomech 28:347-351",
        "Chesnin KJ et al. (2000) Gait Posture 12:128-133 (centre-of-pressure progression)",
    ),
)(pressure_loading)

"""Temporal parameters of every stride, from its contacts.

For a stride of side S from initial contact IC to the next IC′, with final contact FC and the
other foot's initial contact OIC and final contact OFC inside it:

* stride time = IC′ − IC; cadence = 120 / stride time (steps per minute);
* stance time = FC − IC; swing time = IC′ − FC; both also as % of the stride time;
* step time = IC′ − OIC: the step of side S, from the other foot's contact to S's next one;
* double support = (OFC − IC) + (FC − OIC), as % of the stride time (initial plus terminal
  double support; NaN unless both feet's contacts are known and in order).

A foot whose contacts come from a pressure insole without a live heel cell lands, as the
cells see it, when its forefoot loads (late by the heel-to-forefoot time): its stance and
swing times are not reported, nor the step and double-support times (which join both feet's
contacts); its stride time and cadence (contact to contact) are.
"""

from __future__ import annotations

from typing import Any

import numpy as np
from numba import njit
from numpy.typing import NDArray

from gaitscope.gait._registry import register
from gaitscope.gait._types import GaitContext, ParameterOutput, StrideColumn
from gaitscope.gait.events._pressure_cells import cell_loads
from gaitscope.gait.events.pressure_insole import BASELINE_WINDOW_S

FloatArray = NDArray[np.float64]


@njit(cache=True, nogil=True, error_model="numpy")  # x / 0: inf or NaN, as NumPy gives
def _times(
    ic: FloatArray, fc: FloatArray, next_ic: FloatArray, opposite_ic: FloatArray,
    opposite_fc: FloatArray,
) -> tuple[FloatArray, FloatArray, FloatArray, FloatArray, FloatArray, FloatArray, FloatArray,
           FloatArray]:  # fmt: skip
    """Stride time, cadence, stance and swing time, stance and swing share, step time and
    double support per stride, in one pass: each value the operations of the NumPy
    statements (``100.0 * stance / stride``...), NaN where an event is missing or the
    support phases are out of order."""
    n = ic.shape[0]
    stride, cadence, stance, swing = np.empty(n), np.empty(n), np.empty(n), np.empty(n)
    stance_pct, swing_pct, step, double = np.empty(n), np.empty(n), np.empty(n), np.empty(n)
    for i in range(n):
        d = next_ic[i] - ic[i]
        st, sw = fc[i] - ic[i], next_ic[i] - fc[i]
        ids, tds = opposite_fc[i] - ic[i], fc[i] - opposite_ic[i]
        stride[i], cadence[i], stance[i], swing[i] = d, 120.0 / d, st, sw
        stance_pct[i], swing_pct[i] = 100.0 * st / d, 100.0 * sw / d
        step[i] = next_ic[i] - opposite_ic[i]
        in_order = ids >= 0 and tds >= 0 and opposite_fc[i] <= opposite_ic[i]
        double[i] = 100.0 * (ids + tds) / d if in_order else np.nan
    return stride, cadence, stance, swing, stance_pct, swing_pct, step, double


def late_contact_sides(ctx: GaitContext) -> set[str]:
    """Sides whose contacts come from a pressure insole whose layout has heel cells but none
    live (the contact is the forefoot's landing)."""
    out = set()
    for side, (unit_id, algorithm) in ctx.sources.items():
        unit = ctx.units.get(unit_id)
        if algorithm != "pressure_insole" or unit is None:
            continue
        events = ctx.events.get((unit_id, algorithm))
        given = events.params if events is not None else {}
        cells = cell_loads(unit, float(given.get("baseline_window_s", BASELINE_WINDOW_S)))
        if cells.heel_lost():
            out.add(side)
    return out


def temporal(ctx: GaitContext, params: dict[str, Any]) -> ParameterOutput:
    """Stride, stance, swing, step and double-support times (see the module docstring)."""
    st = ctx.strides
    stride, cadence, stance, swing, stance_pct, swing_pct, step, double = _times(
        *(np.ascontiguousarray(v, dtype=np.float64)
          for v in (st.ic, st.fc, st.next_ic, st.opposite_ic, st.opposite_fc))
    )  # fmt: skip
    late = late_contact_sides(ctx)
    for side in late:
        rows = st.of_side(side)
        for v in (stance, swing, stance_pct, swing_pct):
            v[rows] = np.nan
    if late:
        step[:], double[:] = np.nan, np.nan
    columns = (
        StrideColumn("stride_time", "Stride time", "s", stride, "Initial contact to the next "
                     "of the same foot."),
        StrideColumn("cadence", "Cadence", "steps/min", cadence, "120 / stride time."),
        StrideColumn("stance_time", "Stance time", "s", stance, "Initial to final contact."),
        StrideColumn("swing_time", "Swing time", "s", swing, "Final contact to the next "
                     "initial contact."),
        StrideColumn("stance_pct", "Stance", "%", stance_pct, "Stance time as a share of the "
                     "stride time."),
        StrideColumn("swing_pct", "Swing", "%", swing_pct, "Swing time as a share of the "
                     "stride time."),
        StrideColumn("step_time", "Step time", "s", step, "The other foot's initial contact "
                     "to this foot's next one."),
        StrideColumn("double_support_pct", "Double support", "%", double, "Initial plus "
                     "terminal double support as a share of the stride time."),
    )  # fmt: skip
    return ParameterOutput(columns=columns)


register(
    name="temporal",
    label="Temporal parameters",
    family="parameters",
    outputs=(
        "stride_time",
        "cadence",
        "stance_time",
        "swing_time",
        "stance_pct",
        "swing_pct",
        "step_time",
        "double_support_pct",
    ),
    help="Stride, stance, swing, step and double-support times from the contacts.",
)(temporal)

"""Arm swing per stride: amplitude, and its coordination with the opposite leg.

For a stride of side S, the arm on side S swings forward while leg S swings back, so its most
forward position falls near the other foot's initial contact. Over the stride (initial
contact to the next), the arm's sagittal rate (gyroscope Y, °/s) is integrated and its linear
drift removed (the arm is back where it started after one cycle); the swing range is the
angle's peak-to-peak range (degrees; twice the amplitude of a sinusoidal swing). The
arm–leg phase is when the arm is most forward, after the other foot's contact, as a share of
the stride in degrees (0° in perfect coordination, wrapped to ±180°): a ``circular`` column,
whose summary is the circular mean and SD (phases of 176° and −176° are about 180°, not 0°).
The summary's symmetry index of ``arm_swing`` is the left–right asymmetry (a Parkinson's
marker).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from gaitscope.gait._dropped import unless_dropped
from gaitscope.gait._registry import register
from gaitscope.gait._types import GaitContext, ParameterOutput, StrideColumn
from gaitscope.gait.parameters._stride_kernels import detrended_angles
from gaitscope.gait.parameters._stride_windows import window_indices


def arm_swing(ctx: GaitContext, params: dict[str, Any]) -> ParameterOutput:
    """Arm swing range (deg) and arm–leg phase (deg) of every stride with an arm on its side."""
    st = ctx.strides
    swing = np.full(len(st), np.nan)
    phase = np.full(len(st), np.nan)
    notes = []
    for side in ("left", "right"):
        arm = ctx.unit_for(side, "arm")
        rows = st.of_side(side)
        if arm is None or rows.shape[0] == 0:
            continue
        if not arm.has("gyr", ("y",)):
            notes += unless_dropped(
                arm, f"{arm.label}: arm swing needs gyroscope Y; not measured", "gyr"
            )
            continue
        a, b = window_indices(arm, st.ic[rows], st.next_ic[rows])
        ptp, t_max, _ = detrended_angles(arm.axis("gyr", "y"), arm.time, a, b)
        swing[rows] = ptp
        lag = (t_max - st.opposite_ic[rows]) / (st.next_ic[rows] - st.ic[rows])
        phase[rows] = (360.0 * lag + 180.0) % 360.0 - 180.0
    columns = (
        StrideColumn("arm_swing", "Arm swing", "deg", swing, "Peak-to-peak sagittal range of the "
                     "stride side's arm over the stride (drift-free integrated gyroscope Y)."),
        StrideColumn("arm_leg_phase", "Arm-leg phase", "deg", phase, "When the arm is most "
                     "forward after the other foot's contact, as a share of the stride (0 = in "
                     "phase with the opposite leg; an angle wrapped to +-180 deg, circular "
                     "statistics).", circular=True),
    )  # fmt: skip
    return ParameterOutput(columns=columns, notes=tuple(notes))


register(
    name="arm_swing",
    label="Arm swing",
    family="parameters",
    segments=("arm",),
    requires=("gyr",),
    outputs=("arm_swing", "arm_leg_phase"),
    help="Arm swing range per stride and its phase against the opposite leg's contact; the "
    "summary's symmetry index is the left-right arm swing asymmetry.",
    references=("Lewek MD et al. (2010) Gait Posture 31:256-260 (arm swing asymmetry in PD)",),
)(arm_swing)

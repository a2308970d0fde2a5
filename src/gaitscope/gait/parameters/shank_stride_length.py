"""Stride length and gait speed from a shank unit: its motion integrated between mid-stances.

During foot flat the ankle stands still while the shank rotates over it, so a shank sensor's
velocity there is known (the rotation about the ankle, ``ω × r``): a zero-velocity update at
the ankle. Each stride's length is the ankle's horizontal displacement from the mid-stance of
its own stance to the mid-stance of the next stance of the same leg (the two foot placements
the stride joins; :mod:`._strapdown_kernel`). Mid-stance is ``mid_stance_fraction`` of the way
from initial to final contact. A unit with 3-axis accelerometer and gyroscope is integrated in
3-D (sensor misalignment and turns do not matter); a GaitWatch shank (gyroscope Y,
accelerometer X and Z) in the sagittal plane. Gait speed is stride length / stride time.
A stride length outside 0.05–3 m, or over 2.5 times its side's median measured stride
(:data:`~gaitscope.gait.parameters._plausible.WALKER_FACTOR`: not this walker's stride), is
not reported, with a note. So is that of a stride whose next stance lasts over
``max_next_stance`` times its own (a stop, a freeze of gait, a missed step): that stance's
mid-stance is not where the ankle stands still (a freeze's trembling legs), so the end of the
integration is not known; and that of a stride whose next stance (contact to final contact)
holds unusable samples (a run of impossible samples, a gap: :attr:`GaitUnit.valid`), whose
events there are unknown. A turning stride integrated in the sagittal plane (a 1-axis
gyroscope) has none either unless ``sagittal_turns`` is ``keep``: the plane does not follow the
turn (simulated planted legs: 20-25 % mean error on turning strides, 0.7-1.3 % on straight ones).

``ankle_distance_m`` is how far up the shank the sensor sits above the ankle joint (APDM and
Mobilise-D "lower shank": ~0.1 m; GaitWatch's mid-shank units ~0.27 m); a device description
can set it for its mounting.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from gaitscope.gait._dropped import unless_dropped
from gaitscope.gait._registry import register
from gaitscope.gait._signal import fill_gaps
from gaitscope.gait._types import FloatArray, GaitContext, GaitUnit, ParameterOutput, StrideColumn
from gaitscope.gait.parameters._plausible import (
    beyond_walker,
    beyond_walker_note,
    implausible_note,
)
from gaitscope.gait.parameters._strapdown_kernel import strides_3d, strides_sagittal
from gaitscope.params import ParamSpec

#: Stride lengths outside this range (m) are not physically plausible and are not reported.
PLAUSIBLE_M = (0.05, 3.0)

PARAMS = (
    ParamSpec(
        name="ankle_distance_m", label="Sensor above ankle", default=0.08, min=0.0, max=0.6,
        unit="m", help="Distance along the shank from the ankle joint up to the sensor.",
    ),
    ParamSpec(
        name="mid_stance_fraction", label="Mid-stance", default=0.5, min=0.1, max=0.9,
        help="Where in the stance (0 initial contact, 1 toe off) the ankle is taken as still.",
    ),
    ParamSpec(
        name="tilt_window_s", label="Tilt window", default=0.1, min=0.0, max=0.5, unit="s",
        help="Window around each mid-stance over which the accelerometer's tilt is averaged.",
    ),
    ParamSpec(
        name="max_next_stance", label="Longest next stance", default=2.0, min=1.0, max=1000.0,
        help="A stride whose next stance lasts over this many times its own stance (a stop, a "
        "freeze, a missed step) has no stride length: where its ankle stands still is unknown.",
    ),
    ParamSpec(
        name="stride_model", label="Model", type="choice", default="auto",
        choices=("auto", "3d", "sagittal"),
        help="3-D integration (needs 3-axis accelerometer and gyroscope) or the sagittal plane; "
        "auto takes 3-D when the unit allows it.",
    ),
    ParamSpec(
        name="sagittal_turns", label="Turning strides (sagittal)", type="choice", default="drop",
        choices=("drop", "keep"),
        help="The sagittal integration cannot follow a turn: a turning stride's length is off "
        "by 20-25 % on average (up to 150 %) on simulated walks. 'drop' leaves it out.",
    ),
)  # fmt: skip


def following_fc(ctx: GaitContext, unit: GaitUnit, side: str, after: FloatArray) -> FloatArray:
    """The final contact following each time in ``after`` (the next stance's toe off)."""
    every = ctx.final_contacts(side)
    if every.shape[0] == 0:
        return np.full(after.shape[0], np.nan)
    i = np.searchsorted(every, after, side="right")
    return np.where(i < every.shape[0], every[np.minimum(i, every.shape[0] - 1)], np.nan)


def sagittal_signals(unit: GaitUnit) -> tuple[FloatArray, FloatArray, FloatArray]:
    """(pitch rate rad/s, acceleration X g, acceleration Z g) of a unit, gaps bridged: what the
    sagittal integration between mid-stances reads (computed once per unit, shared with the
    leg angles)."""

    def compute() -> tuple[FloatArray, FloatArray, FloatArray]:
        return (
            np.deg2rad(fill_gaps(unit.axis("gyr", "y"))),
            np.ascontiguousarray(fill_gaps(unit.axis("acc", "x")), dtype=np.float64),
            np.ascontiguousarray(fill_gaps(unit.axis("acc", "z")), dtype=np.float64),
        )

    return unit.derived("sagittal_signals", compute)


def unusable_next_stance_note(unit_label: str, count: int) -> str:
    """``Right Shank: 1 stride whose next stance holds unusable samples has no stride length
    (that stance's events are not known)``."""
    which = (
        "1 stride whose next stance holds"
        if count == 1
        else (f"{count} strides whose next stances hold")
    )
    has = "has" if count == 1 else "have"
    return (f"{unit_label}: {which} unusable samples (a gap or impossible samples) {has} no "
            "stride length (that stance's events are not known)")  # fmt: skip


def _unusable_between(unit: GaitUnit, lo: FloatArray, hi: FloatArray) -> np.ndarray:
    """Whether ``unit`` has a sample not :attr:`GaitUnit.valid` from ``lo`` to ``hi`` (s; NaN:
    False), per pair."""
    invalid = ~np.asarray(unit.valid, dtype=bool)
    if not invalid.any():
        return np.zeros(lo.shape[0], dtype=bool)
    count = np.concatenate(([0], np.cumsum(invalid)))
    ok = np.isfinite(lo) & np.isfinite(hi)
    a = np.searchsorted(unit.time, np.where(ok, lo, 0.0))
    b = np.searchsorted(unit.time, np.where(ok, hi, 0.0), side="right")
    return ok & (count[b] > count[a])


def long_next_stance_note(unit_label: str, count: int, factor: float) -> str:
    """``Right Shank: 1 stride whose next stance lasts over 2 times its own (a stop, a freeze
    or a missed step) has no stride length (the ankle's still moment in that stance is not
    known)``."""
    if count == 1:
        which = f"1 stride whose next stance lasts over {factor:g} times its own"
        rest = "has no stride length (the ankle's still moment in that stance is not known)"
    else:
        which = f"{count} strides whose next stances last over {factor:g} times their own"
        rest = "have no stride length (the ankle's still moment in those stances is not known)"
    return f"{unit_label}: {which} (a stop, a freeze or a missed step) {rest}"


def sagittal_turns_note(unit_label: str, count: int) -> str:
    """``Right Shank: 12 turning strides have no stride length (integrated in the sagittal
    plane, which a turn leaves)``."""
    strides = "1 turning stride has" if count == 1 else f"{count} turning strides have"
    return (
        f"{unit_label}: {strides} no stride length (integrated in the sagittal plane, "
        "which a turn leaves)"
    )


def _models_text(used: dict[str, str]) -> str:
    """``sagittal shank integration``, or per unit when the units differ: ``3-D shank
    integration for Left Shank, sagittal for Right Shank``."""
    models = set(used.values())
    if len(models) <= 1:
        return f"{next(iter(models), 'shank')} shank integration".replace("shank shank", "shank")
    parts = [f"{model} for {label}" for label, model in used.items()]
    return f"shank integration, {', '.join(parts)}"


def _positions(unit: GaitUnit, t: FloatArray) -> np.ndarray:
    out = np.full(t.shape[0], -1, dtype=np.int64)
    ok = np.isfinite(t)
    out[ok] = unit.sample(t[ok])
    return out


def stride_length(ctx: GaitContext, params: dict[str, Any]) -> ParameterOutput:
    """Stride length (m) and gait speed (m/s) of every stride with a shank unit on its side."""
    st = ctx.strides
    length = np.full(len(st), np.nan)
    notes: list[str] = []
    used: dict[str, str] = {}  # unit label -> the model its strides were integrated with
    alpha = params["mid_stance_fraction"]
    for side in ("left", "right"):
        unit = ctx.unit_for(side, "shank")
        rows = st.of_side(side)
        if unit is None or rows.shape[0] == 0:
            continue
        three_d = unit.has("acc", ("x", "y", "z")) and unit.has("gyr", ("x", "y", "z"))
        if params["stride_model"] == "3d" and not three_d:
            notes += unless_dropped(
                unit, f"{unit.label}: 3-D stride length needs 3-axis acc and gyr; not measured"
            )
            continue
        if not three_d and not (unit.has("acc", ("x", "z")) and unit.has("gyr", ("y",))):
            notes += unless_dropped(
                unit, f"{unit.label}: stride length needs acc X, Z and gyr Y; not measured"
            )
            continue
        ic, fc, nxt = st.ic[rows], st.fc[rows], st.next_ic[rows]
        fc_next = following_fc(ctx, unit, side, nxt)
        half = max(0, round(params["tilt_window_s"] * unit.fs / 2))
        a = _positions(unit, ic + alpha * (fc - ic))
        b = _positions(unit, nxt + alpha * (fc_next - nxt))
        used[unit.label] = "3-D" if three_d and params["stride_model"] != "sagittal" else "sagittal"
        if used[unit.label] == "3-D":
            gyr = np.column_stack([fill_gaps(unit.axis("gyr", x)) for x in "xyz"])
            acc = np.column_stack([fill_gaps(unit.axis("acc", x)) for x in "xyz"])
            values = strides_3d(
                np.deg2rad(gyr), acc, unit.time, a, b, params["ankle_distance_m"], half
            )
        else:
            values = strides_sagittal(
                *sagittal_signals(unit), unit.time, a, b, params["ankle_distance_m"], half
            )
        values[(a < 0) | (b < 0)] = np.nan
        measured = ~st.excluded[rows]
        unknown = _unusable_between(unit, nxt, fc_next)
        if (unknown & measured & np.isfinite(values)).any():
            count = int((unknown & measured & np.isfinite(values)).sum())
            notes.append(unusable_next_stance_note(unit.label, count))
        values[unknown] = np.nan
        with np.errstate(invalid="ignore"):
            long_next = (fc_next - nxt) > params["max_next_stance"] * (fc - ic)
        if (long_next & measured & np.isfinite(values)).any():
            count = int((long_next & measured & np.isfinite(values)).sum())
            notes.append(long_next_stance_note(unit.label, count, params["max_next_stance"]))
        values[long_next] = np.nan
        if used[unit.label] == "sagittal" and params["sagittal_turns"] == "drop":
            turning = st.turning[rows] & measured & np.isfinite(values)
            if turning.any():
                notes.append(sagittal_turns_note(unit.label, int(turning.sum())))
            values[st.turning[rows]] = np.nan
        implausible = np.isfinite(values) & ((values < PLAUSIBLE_M[0]) | (values > PLAUSIBLE_M[1]))
        if (implausible & measured).any():
            count = int((implausible & measured).sum())
            notes.append(implausible_note(unit.label, count, "stride length", *PLAUSIBLE_M, "m"))
        values[implausible] = np.nan
        beyond, median = beyond_walker(values, measured)
        if (beyond & measured).any():
            notes.append(beyond_walker_note(unit.label, int((beyond & measured).sum()),
                                            "stride length", median, "m"))  # fmt: skip
        values[beyond] = np.nan
        length[rows] = values
    with np.errstate(invalid="ignore", divide="ignore"):
        speed = length / st.duration
    described = f"Ankle displacement between mid-stances ({_models_text(used)})."
    columns = (
        StrideColumn("stride_length", "Stride length", "m", length, described),
        StrideColumn("gait_speed", "Gait speed", "m/s", speed, "Stride length / stride time."),
    )
    return ParameterOutput(columns=columns, notes=tuple(notes))


register(
    name="shank_stride_length",
    label="Stride length (shank)",
    family="parameters",
    segments=("shank",),
    requires=("acc", "gyr"),
    params=PARAMS,
    outputs=("stride_length", "gait_speed"),
    help="Stride length from the shank's motion integrated between two mid-stances, with the "
    "ankle still at both (3-D, or sagittal for 1-axis gyroscopes); gait speed from it.",
    references=(
        "Aminian K et al. (2002) J Biomech 35:689-699 (shank models)",
        "Trojaniello D et al. (2014) J NeuroEng Rehabil 11:152",
        "Skog I et al. (2010) IEEE Trans Biomed Eng 57:2657-2666 (zero-velocity updates)",
    ),
)(stride_length)

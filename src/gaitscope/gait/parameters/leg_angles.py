"""Leg angles per stride: knee flexion (thigh and shank), the thigh's flexion–extension cycle.

Sagittal angles (pitch, degrees; positive when the distal end is forward,
``docs/conventions.md``): knee flexion = thigh pitch − shank pitch (positive when the knee
bends), as in the signal catalogue. Per stride: knee flexion at initial contact, its peak in
swing (final contact to the next initial contact) and its range over the stride; the thigh's
range of pitch over the stride (hip flexion–extension relative to the vertical) and its most
flexed and most extended values. Cycle-normalised curves (101 points) of knee flexion, shank
pitch and thigh pitch per side. A stride whose knee flexion leaves :data:`KNEE_PLAUSIBLE_DEG`
(a unit worn reversed, a failed orientation) has none of its knee or thigh values or curves,
with a note; when most of a side's measured strides do, none of that side's has them.

Where the angles come from (``angle_source``):

* ``mid_stance`` (default): each leg unit's gyroscope Y integrated between its leg's
  consecutive mid-stances, starting on the accelerometer's pitch at one and its drift removed
  to the accelerometer's pitch at the next (:func:`~._strapdown_kernel.anchored_pitch`; the
  shank stride length's integration). The accelerometer is trusted only at mid-stance, where
  the leg moves slowly, so the swing's accelerations do not pull the angle and the result
  does not depend on the sampling rate. Its tilt there is gravity's once the leg's rotation
  over the still ankle is taken out (``anchor_rotation: remove``, :mod:`._anchor_gravity`:
  the shank about the ankle, ``ankle_distance_m`` below its unit; the thigh about the knee
  riding on that shank, ``shank_length_m`` and ``knee_distance_m``); left in, it read the
  shank's pitch 3.2° and the thigh's 4.1° high on average on simulated walks (VALIDATION.md,
  "Shank and thigh pitch level"). Simulated GaitWatch walks with hanging legs (VALIDATION.md,
  "Knee angles", before the anchor rotation): the peak knee flexion in swing within 0.4°
  (mean absolute 0.2–0.7°) at 50–400 Hz, where the lab's KF reads it 1.4–14.4° low, the lower
  the faster it samples (its gains are per sample).
* ``orientation``: the gait configuration's ``orientation`` algorithm (default the unit's KF,
  else the first of its algorithms), as before. A unit without accelerometer X, Z and
  gyroscope Y uses it too, as does a side whose strides have no final contact to place a
  mid-stance (its events from the lower back).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from gaitscope.gait._cycles import unit_cycles
from gaitscope.gait._dropped import unless_dropped
from gaitscope.gait._registry import register
from gaitscope.gait._types import (
    CycleSet,
    FloatArray,
    GaitContext,
    GaitUnit,
    ParameterOutput,
    StrideColumn,
)
from gaitscope.gait.parameters._anchor_gravity import corrected_shank, corrected_thigh
from gaitscope.gait.parameters._plausible import implausible_note
from gaitscope.gait.parameters._strapdown_kernel import anchored_pitch
from gaitscope.gait.parameters._stride_kernels import window_extremes
from gaitscope.gait.parameters._stride_windows import window_indices
from gaitscope.gait.parameters.shank_stride_length import PARAMS as STRIDE_PARAMS
from gaitscope.gait.parameters.shank_stride_length import following_fc, sagittal_signals
from gaitscope.params import ParamSpec

#: Column name -> (label, description).
DESCRIBED = {
    "knee_flexion_ic": ("Knee flexion at contact", "Thigh pitch - shank pitch at initial contact."),
    "knee_flexion_swing_peak": (
        "Peak knee flexion in swing",
        "Largest knee flexion from final contact to the next initial contact.",
    ),
    "knee_rom": ("Knee range of motion", "Knee flexion range over the stride."),
    "thigh_pitch_max": ("Thigh flexion", "Largest thigh pitch (hip flexed) over the stride."),
    "thigh_pitch_min": ("Thigh extension", "Smallest thigh pitch (hip extended) over the stride."),
    "thigh_rom": ("Hip flexion-extension range", "Thigh pitch range over the stride."),
}


#: Knee flexion (deg) walking stays within: a stride whose knee leaves it (a thigh or shank
#: unit worn reversed, a failed orientation) has none of its knee values or curve reported.
KNEE_PLAUSIBLE_DEG = (-30.0, 120.0)


def _plausible_knee(lo: FloatArray, hi: FloatArray, measured: np.ndarray) -> np.ndarray:
    """Which strides keep their knee values: those whose knee flexion (``lo``..``hi``, deg)
    stays within :data:`KNEE_PLAUSIBLE_DEG` — none of the side's when most of its measured
    strides leave it (a unit worn reversed or an orientation gone wrong spoils them all,
    including the few that happen to stay inside)."""
    low, high = KNEE_PLAUSIBLE_DEG
    bad = (lo < low) | (hi > high)  # NaN extremes stay: no stride, nothing to say
    if 2 * int((bad & measured).sum()) > int(measured.sum()):
        return np.zeros(bad.shape[0], dtype=bool)
    return ~bad


PARAMS = (
    ParamSpec(
        name="angle_source", label="Angles from", type="choice", default="mid_stance",
        choices=("mid_stance", "orientation"),
        help="mid_stance: the gyroscope integrated between the leg's mid-stances, anchored on "
        "the accelerometer there (independent of the sampling rate); orientation: the "
        "gait configuration's orientation algorithm (e.g. the lab's KF).",
    ),
    *(p for p in STRIDE_PARAMS if p.name in ("mid_stance_fraction", "tilt_window_s")),
    ParamSpec(
        name="anchor_rotation", label="Leg rotation at mid-stance", type="choice",
        default="remove", choices=("remove", "keep"),
        help="remove: the acceleration of the leg's rotation over the still ankle is taken out "
        "of the accelerometer's tilt at mid-stance (left in, it read the shank's pitch 3.2 deg "
        "and the thigh's 4.1 deg high on average on simulated walks); keep: the tilt as the "
        "accelerometer reads it.",
    ),
    *(p for p in STRIDE_PARAMS if p.name == "ankle_distance_m"),
    ParamSpec(
        name="shank_length_m", label="Shank length", default=0.43, min=0.2, max=0.7, unit="m",
        help="Ankle to knee joint (Winter's 0.246 x height: 0.43 m at 1.75 m); the knee's "
        "motion over the planted shank, removed from the thigh's tilt at mid-stance.",
    ),
    ParamSpec(
        name="knee_distance_m", label="Thigh sensor above knee", default=0.21, min=0.0,
        max=0.6, unit="m",
        help="Distance along the thigh from the knee joint up to the thigh sensor (mid-thigh: "
        "half of Winter's 0.245 x height, 0.21 m at 1.75 m).",
    ),
)  # fmt: skip
#: Consecutive mid-stances further apart than this (s; the walking bouts' longest stride) are
#: not joined: the walk stopped between them.
MAX_ANCHOR_GAP_S = 3.0
#: How far (s) before a walk's first mid-stance and after its last the rate is integrated.
REACH_S = 1.5


def _pitch(unit: GaitUnit | None) -> FloatArray | None:
    if unit is None or "pitch" not in unit.angles:
        return None
    return np.asarray(unit.angles["pitch"], dtype=np.float64)


def _sagittal(unit: GaitUnit | None) -> bool:
    return unit is not None and unit.has("acc", ("x", "z")) and unit.has("gyr", ("y",))


def _clock(unit: GaitUnit) -> FloatArray:
    return np.ascontiguousarray(unit.time, dtype=np.float64)


def _gravity(
    unit: GaitUnit, shank: GaitUnit | None, anchors: np.ndarray, half: int,
    params: dict[str, Any],
) -> tuple[FloatArray, FloatArray, FloatArray]:  # fmt: skip
    """(pitch rate rad/s, acc X g, acc Z g) the anchored pitch reads: the accelerometer at the
    anchors' windows with the leg's rotation over the still ankle removed
    (:mod:`._anchor_gravity`; ``shank`` is None for a shank unit, else the thigh's side's
    shank, without which a thigh keeps its accelerometer)."""
    rate, acc_x, acc_z = sagittal_signals(unit)
    if params["anchor_rotation"] == "keep":
        return rate, acc_x, acc_z
    if shank is None:
        if unit.segment != "shank":
            return rate, acc_x, acc_z
        x, z = corrected_shank(rate, acc_x, acc_z, _clock(unit), anchors, half,
                               params["ankle_distance_m"])  # fmt: skip
        return rate, x, z
    s_rate, s_x, s_z = sagittal_signals(shank)
    x, z = corrected_thigh(
        rate, acc_x, acc_z, _clock(unit), s_rate, s_x, s_z, _clock(shank), anchors, half,
        params["ankle_distance_m"], params["shank_length_m"], params["knee_distance_m"],
    )  # fmt: skip
    return rate, x, z


def _anchored(
    ctx: GaitContext, unit: GaitUnit, side: str, params: dict[str, Any],
    shank: GaitUnit | None = None,
) -> FloatArray | None:  # fmt: skip
    """``unit``'s pitch (deg) from its rate anchored at the mid-stances of ``side``'s stances
    (NaN away from walking), or None without accelerometer X, Z and gyroscope Y (``shank``:
    a thigh's side's shank unit, :func:`_gravity`)."""
    if not _sagittal(unit):
        return None
    st = ctx.strides
    rows = st.of_side(side)
    f = params["mid_stance_fraction"]
    ic, fc, nxt = st.ic[rows], st.fc[rows], st.next_ic[rows]
    times = np.concatenate(
        [ic + f * (fc - ic), nxt + f * (following_fc(ctx, unit, side, nxt) - nxt)]
    )
    times = times[np.isfinite(times)]
    if times.shape[0] == 0:
        return None
    anchors = np.unique(unit.sample(times)).astype(np.int64)
    time = np.ascontiguousarray(unit.time, dtype=np.float64)
    half = max(0, round(params["tilt_window_s"] * unit.fs / 2))
    rad = anchored_pitch(
        *_gravity(unit, shank, anchors, half, params), time, _broken(unit), anchors,
        round(MAX_ANCHOR_GAP_S * unit.fs), round(REACH_S * unit.fs), half,
    )  # fmt: skip
    return np.rad2deg(rad)


def _broken(unit: GaitUnit) -> np.ndarray:
    """Samples the anchored integration must not use: those the unit marks invalid (beside a
    gap of dropped samples, :attr:`GaitUnit.valid`) and those whose gyroscope Y or
    accelerometer X, Z value is not finite (a gap the signals bridge)."""
    ok = np.asarray(unit.valid, dtype=bool) & np.isfinite(unit.axis("gyr", "y"))
    ok &= np.isfinite(unit.axis("acc", "x")) & np.isfinite(unit.axis("acc", "z"))
    return np.ascontiguousarray(~ok)


def _leg_pitch(
    ctx: GaitContext, unit: GaitUnit | None, side: str, params: dict[str, Any],
    shank: GaitUnit | None = None,
) -> FloatArray | None:  # fmt: skip
    """The pitch (deg) the angle parameters use for ``unit`` (see the module docstring;
    ``shank``: a thigh's side's shank unit)."""
    if unit is None:
        return None
    if params["angle_source"] == "mid_stance":
        anchored = _anchored(ctx, unit, side, params, shank if _sagittal(shank) else None)
        if anchored is not None:
            return anchored
    return _pitch(unit)


def _extremes(
    unit: GaitUnit, angle: FloatArray, start: FloatArray, stop: FloatArray
) -> tuple[FloatArray, FloatArray]:
    return window_extremes(angle, *window_indices(unit, start, stop))


def leg_angles(ctx: GaitContext, params: dict[str, Any]) -> ParameterOutput:
    """Knee and thigh parameters and cycle curves of every stride with those units."""
    st = ctx.strides
    n = len(st)
    cols = {k: np.full(n, np.nan) for k in DESCRIBED}
    cycles: list[CycleSet] = []
    notes: list[str] = []
    for side in ("left", "right"):
        rows = st.of_side(side)
        if rows.shape[0] == 0:
            continue
        shank, thigh = ctx.unit_for(side, "shank"), ctx.unit_for(side, "thigh")
        s_pitch, t_pitch = (
            _leg_pitch(ctx, shank, side, params),
            _leg_pitch(ctx, thigh, side, params, shank),
        )
        for unit, pitch in ((shank, s_pitch), (thigh, t_pitch)):
            # (a failed or missing orientation is said once, by the unit's own note)
            said = unit is not None and any(
                w.startswith(f"{unit.label}: orientation ") for w in unit.warnings
            )
            if unit is not None and pitch is None and not said:
                notes += unless_dropped(
                    unit,
                    f"{unit.label}: no pitch angle (orientation not "
                    "computed or failed); its angle parameters are not measured",
                )
        ic, nxt, fc = st.ic[rows], st.next_ic[rows], st.fc[rows]
        curves: dict[str, tuple[GaitUnit, FloatArray, str]] = {}
        ok = np.ones(rows.shape[0], dtype=bool)  # strides whose knee stays plausible
        if shank is not None and s_pitch is not None:
            curves["shank_pitch"] = (shank, s_pitch, "Shank pitch")
        if thigh is not None and t_pitch is not None:
            curves["thigh_pitch"] = (thigh, t_pitch, "Thigh pitch")
            lo, hi = _extremes(thigh, t_pitch, ic, nxt)
            cols["thigh_pitch_min"][rows], cols["thigh_pitch_max"][rows] = lo, hi
            cols["thigh_rom"][rows] = hi - lo
        if thigh is not None and shank is not None and t_pitch is not None and s_pitch is not None:
            knee = t_pitch - s_pitch
            lo, hi = _extremes(thigh, knee, ic, nxt)
            ok = _plausible_knee(lo, hi, ~st.excluded[rows])
            if not ok.all():
                count = int((~ok & ~st.excluded[rows]).sum())
                if count:
                    notes.append(implausible_note(
                        f"{thigh.label} and {shank.label}", count, "knee flexion",
                        *KNEE_PLAUSIBLE_DEG, "deg",
                    ))  # fmt: skip
                for name in ("thigh_pitch_min", "thigh_pitch_max", "thigh_rom"):
                    cols[name][rows[~ok]] = np.nan  # the thigh's angles are as suspect
            knee_rows = rows[ok]
            curves["knee_flexion"] = (thigh, knee, "Knee flexion")
            cols["knee_flexion_ic"][knee_rows] = np.interp(ic[ok], thigh.time, knee)
            _, peak = _extremes(thigh, knee, fc[ok], nxt[ok])
            cols["knee_flexion_swing_peak"][knee_rows] = peak
            cols["knee_rom"][knee_rows] = hi[ok] - lo[ok]
        for name, (unit, angle, label) in curves.items():
            kept = ok if name in ("knee_flexion", "thigh_pitch") else np.ones_like(ok)
            values = unit_cycles(unit, angle, ic[kept], nxt[kept])
            cycles.append(CycleSet(
                name, side, label, "deg", rows[kept].astype(np.int64), values, "leg_angles"
            ))  # fmt: skip
    columns = tuple(
        StrideColumn(k, DESCRIBED[k][0], "deg", v, DESCRIBED[k][1])
        for k, v in cols.items()
        if np.isfinite(v).any()
    )
    return ParameterOutput(columns=columns, cycles=tuple(cycles), notes=tuple(notes))


register(
    name="leg_angles",
    label="Knee and thigh angles",
    family="parameters",
    segments=("shank", "thigh"),
    requires=("acc", "gyr"),
    params=PARAMS,
    outputs=tuple(DESCRIBED),
    help="Knee flexion at contact, its peak in swing and its range; the thigh's "
    "flexion-extension range; cycle-normalised knee, shank and thigh curves. Angles from the "
    "gyroscope integrated between mid-stances (default) or from the orientation algorithm.",
)(leg_angles)

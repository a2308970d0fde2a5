"""The report's data-quality section: what the readers flagged, the signal warnings, the
magnetic field's norm and dip over time, and the strides that were not measured and why.

**Magnetic disturbance.** For every unit with a 3-axis magnetometer and a 3-D orientation,
the field's norm and its dip (the angle below the horizontal in the earth frame of the unit's
orientation, ``kf`` when it has one: tilt from accelerometer and gyroscope) are compared
with their medians over the recording; a sample is disturbed where the norm departs by more
than ``norm_tol`` (5 %) or the dip by more than ``dip_tol`` (6°) — the acceptance
tolerances of the ``vqf_magref`` heading filter — and disturbed runs of at least 0.5 s are
the shaded periods (heading unreliable there).
"""

from __future__ import annotations

from collections import Counter

import numpy as np
from numpy.typing import NDArray

from gaitscope.gait import GaitResult, Table
from gaitscope.orientation import quat_rotate
from gaitscope.pipeline import Result
from gaitscope.report._model import ExclusionCount, Interval, MagneticTrace, Quality, QualityItem

#: Norm and dip tolerances of a disturbed field (those of the vqf_magref filter).
NORM_TOL = 0.05
DIP_TOL_DEG = 6.0
#: Rate the field is analysed at (decimated: disturbed periods last 0.5 s or more), Hz.
ANALYSIS_HZ = 50.0
#: Shortest disturbed period, seconds.
MIN_DISTURBED_S = 0.5
#: Points of a plotted trace (block means).
TRACE_POINTS = 600


def _runs(mask: NDArray[np.bool_], time: NDArray[np.float64], min_s: float) -> list[Interval]:
    edges = np.flatnonzero(np.diff(np.concatenate([[0], mask.astype(np.int8), [0]])))
    out = []
    for start, stop in zip(edges[::2], edges[1::2], strict=True):
        t0, t1 = float(time[start]), float(time[stop - 1])
        if t1 - t0 >= min_s:
            out.append(Interval(start_s=t0, end_s=t1))
    return out


def _blocks(x: NDArray[np.float64], n: int) -> list[float | None]:
    """``x`` as ``n`` means of consecutive blocks covering all of it (block lengths differ by
    one at most; None where a block holds no finite value), or ``x`` itself when it is not
    longer than ``n``."""
    if x.shape[0] <= n:
        return [None if not np.isfinite(v) else float(v) for v in x]
    starts = (np.arange(n) * x.shape[0]) // n
    finite = np.isfinite(x)
    sums = np.add.reduceat(np.where(finite, x, 0.0), starts)
    counts = np.add.reduceat(finite.astype(np.int64), starts)
    with np.errstate(invalid="ignore", divide="ignore"):
        means = sums / counts
    return [None if not np.isfinite(v) else round(float(v), 5) for v in means]


#: Orientation algorithms whose tilt is used to find the field's dip (not the magnetometer's
#: own heading filters), in order of preference.
TILT_ALGORITHMS = ("kf", "vqf", "ekf", "double_kf", "madgwick", "mahony")


def _down_component(
    processed: Result, unit: str, m: NDArray[np.float64], step: int
) -> NDArray[np.float64] | None:
    """The field ``m`` (every ``step``-th sample)'s downward component in the earth frame of
    the unit's orientation, or None without one."""
    outputs = processed.units[unit].orientation
    chosen = [outputs[a] for a in TILT_ALGORITHMS if a in outputs and outputs[a].quat is not None]
    if not chosen or chosen[0].quat is None:
        return None
    out, quat = chosen[0], chosen[0].quat
    earth = quat_rotate(np.asarray(quat[::step]), m)
    return np.asarray(earth[:, 2] if out.frame == "NED" else -earth[:, 2])


def magnetic_trace(processed: Result, unit: str) -> MagneticTrace | None:
    """The field's norm and dip of one unit and its disturbed periods (None without a 3-axis
    magnetometer and a 3-D orientation that does not use it for tilt)."""
    mag = processed.units[unit].calibrated.get("mag")
    if mag is None or mag.values.shape[1] != 3 or mag.dead_axes:
        return None
    step = max(1, round(processed.recording.fs / ANALYSIS_HZ))
    time = processed.recording.time[::step]
    m = np.asarray(mag.values[::step], dtype=np.float64)
    down = _down_component(processed, unit, m, step)
    if down is None:
        return None
    with np.errstate(invalid="ignore", divide="ignore"):
        norm = np.linalg.norm(m, axis=1)
        dip = np.degrees(np.arcsin(np.clip(down / norm, -1.0, 1.0)))
    ok = np.isfinite(norm) & np.isfinite(dip) & (norm > 0)
    if not ok.any():
        return None
    ref_norm, ref_dip = float(np.median(norm[ok])), float(np.median(dip[ok]))
    disturbed = ok & (
        (np.abs(norm - ref_norm) > NORM_TOL * ref_norm) | (np.abs(dip - ref_dip) > DIP_TOL_DEG)
    )
    periods = _runs(disturbed, time, MIN_DISTURBED_S)
    return MagneticTrace(
        unit=unit,
        time_s=[float(v) for v in _blocks(time, TRACE_POINTS) if v is not None],
        norm=_blocks(norm, TRACE_POINTS),
        norm_unit=mag.unit,
        dip_deg=_blocks(dip, TRACE_POINTS),
        reference_norm=ref_norm,
        reference_dip_deg=ref_dip,
        norm_tolerance_pct=100 * NORM_TOL,
        dip_tolerance_deg=DIP_TOL_DEG,
        disturbed=periods,
        disturbed_s=float(sum(p.end_s - p.start_s for p in periods)),
    )


def _measured_turning(strides: Table) -> int:
    """Turning strides that are measured (not excluded): those the statistics leave out only
    because they turn; an excluded turning stride is counted among the exclusions."""
    if not len(strides):
        return 0
    turning = np.asarray(strides["turning"], dtype=bool)
    excluded = np.asarray(strides["excluded"], dtype=bool)
    return int(np.sum(turning & ~excluded))


def _signal_name(processed: Result, signal_id: str) -> str:
    """A signal's name ("Pitch-Acc-Right Shank"): the report names units by their labels."""
    signal = processed.signals.get(signal_id)
    return signal.name if signal is not None else signal_id


def quality(gait: GaitResult, processed: Result | None) -> Quality:
    """The data-quality section of a report."""
    items: list[QualityItem] = []
    signal_warnings: list[str] = []
    magnetic: list[MagneticTrace] = []
    if processed is not None:
        for flag in processed.recording.warnings:
            items.append(
                QualityItem(
                    unit=flag.unit or "recording", kind=flag.kind, message=flag.message,
                    count=flag.count,
                )
            )  # fmt: skip
        flagged = [i.message for i in items]
        for message, ids in processed.warning_summary():
            if any(f in message for f in flagged):
                continue  # a reader's flag restated (a dead channel): its table row says it
            names = [_signal_name(processed, i) for i in ids[:4]]
            which = f" ({', '.join(names)}{' …' if len(ids) > 4 else ''})" if ids else ""
            signal_warnings.append(message + which)
        for unit in processed.units:
            trace = magnetic_trace(processed, unit)
            if trace is not None:
                magnetic.append(trace)
    strides = gait.strides
    reasons = (
        Counter(str(r) for r, x in zip(strides["reason"], strides["excluded"], strict=True) if x)
        if len(strides)
        else Counter()
    )
    return Quality(
        items=items,
        signal_warnings=signal_warnings,
        gait_warnings=gait.own_warnings(processed),
        magnetic=magnetic,
        excluded=[ExclusionCount(reason=r, count=n) for r, n in reasons.most_common()],
        n_strides=len(strides),
        n_turning=_measured_turning(strides),
    )

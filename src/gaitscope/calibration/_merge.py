"""Merging per-axis calibrations of different axes into one file (legs: X and Z separately)."""

from __future__ import annotations

import dataclasses

import numpy as np

from gaitscope.calibration._gyro import GyroCalibration
from gaitscope.calibration._model import Calibration
from gaitscope.calibration._quality import CalibrationQuality
from gaitscope.calibration._two_point import TwoPointCalibration

_ORDER = {"good": 0, "acceptable": 1, "poor": 2, "unknown": 3}


def _merged_quality(old: Calibration, new: Calibration) -> CalibrationQuality | None:
    parts = {}
    for cal in (old, new):
        if cal.quality is not None:
            parts["/".join(cal.axes)] = cal.quality
    if not parts:
        return None
    verdict = max((q.verdict for q in parts.values()), key=lambda v: _ORDER[v])
    return CalibrationQuality(
        verdict=verdict,
        summary="; ".join(f"{axes}: {q.summary}" for axes, q in parts.items()),
        warnings=tuple(w for q in parts.values() for w in q.warnings),
        saturated_samples=sum(q.saturated_samples for q in parts.values()),
        details={"by_axes": {axes: q.to_dict() for axes, q in parts.items()}},
    )


def merge_axes(old: Calibration, new: Calibration) -> Calibration | None:
    """``old`` extended with the axes of ``new``, or None when they cannot be merged.

    Only per-axis models (``two_point``, ``gyro_bias_scale``) of the same model and physical
    unit, with no axis in common, merge.
    """
    if type(old) is not type(new) or not isinstance(old, (TwoPointCalibration, GyroCalibration)):
        return None
    assert isinstance(new, (TwoPointCalibration, GyroCalibration))
    if set(old.axes) & set(new.axes) or old.physical_unit != new.physical_unit:
        return None
    axes = old.axes + new.axes
    k = np.concatenate([old.k, new.k])
    b = np.concatenate([old.b, new.b])
    order = sorted(range(len(axes)), key=lambda i: axes[i])
    notes = " ".join(n for n in (old.info.notes, new.info.notes) if n)
    info = dataclasses.replace(new.info, notes=notes)
    merged = dataclasses.replace(
        new,
        axes=tuple(axes[i] for i in order),
        k=k[order],
        b=b[order],
        quality=_merged_quality(old, new),
        info=info,
    )
    if isinstance(merged, GyroCalibration):
        merged = dataclasses.replace(merged, angles_deg=None)
    return merged

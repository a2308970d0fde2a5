"""Shaping a calibration outcome for the screens: downsampled signals, 3-D clouds, surfaces.

The fitted ellipsoid is drawn in raw units from the model's inverse (``raw = S·D·x + b`` with
``‖x‖`` the reference norm); the calibrated samples lie on the sphere of that radius. Each
projection (XY, XZ, YZ) shows the surface's outline, the ellipse that bounds its shadow on
the plane: for ``raw = b + A·u`` (``‖u‖ = 1``) and the rows ``M`` of ``A`` of the plane, the
shadow is ``b_p + L·v`` with ``‖v‖ ≤ 1`` and ``L·Lᵀ = M·Mᵀ``.
"""

from __future__ import annotations

from typing import Any

import numpy as np
from numpy.typing import NDArray

from gaitscope.calibration import EllipsoidCalibration
from gaitscope.devices import SENSOR_LABELS
from gaitscope.recording import Recording
from gaitscope.server._calibration_coverage import coverage, verdict
from gaitscope.server._calibration_flows import FlowOutcome
from gaitscope.server._calibration_schemas import (
    CalRecordingOut,
    CalSensorOut,
    CalUnitOut,
    FitOut,
    FlowUnitsOut,
    IntervalOut,
    PointCloudOut,
    SeriesOut,
    TurnOut,
)
from gaitscope.server._calibration_store import CalibrationRecording
from gaitscope.server._calibration_units import flow_units
from gaitscope.server._downsample import choose_indices

#: Signals longer than this are downsampled (min–max LTTB, extremes kept) for the time plots.
MAX_SERIES_POINTS = 8000
#: Points per signal after downsampling.
SERIES_POINTS = 3000
#: Significant digits kept in plot arrays.
DIGITS = 7
PLANES = {"xy": (0, 1), "xz": (0, 2), "yz": (1, 2)}


def rounded(values: NDArray[Any], digits: int = DIGITS) -> list[float | None]:
    """``values`` as a JSON list with about ``digits`` significant digits, NaN as null."""
    a = np.asarray(values, dtype=np.float64)
    finite = np.isfinite(a)
    top = float(np.max(np.abs(a[finite]))) if finite.any() else 0.0
    decimals = max(0, digits - 1 - int(np.floor(np.log10(top)))) if top > 0 else 0
    out = np.round(a, decimals)
    if finite.all():
        return list(out.tolist())
    return [float(v) if ok else None for v, ok in zip(out.tolist(), finite, strict=True)]


def _finite(values: list[float | None]) -> list[float]:
    return [0.0 if v is None else v for v in values]


def json_safe(obj: Any) -> Any:
    """``obj`` with NaN and infinities replaced by None (JSON has no NaN)."""
    if isinstance(obj, float):
        return obj if np.isfinite(obj) else None
    if isinstance(obj, dict):
        return {k: json_safe(v) for k, v in obj.items()}
    if isinstance(obj, list | tuple):
        return [json_safe(v) for v in obj]
    return obj


def series_out(
    time: NDArray[np.float64], name: str, unit: str, axes: Any, values: Any
) -> SeriesOut:
    """One time plot's samples, min–max-LTTB downsampled when long."""
    v = np.asarray(values, dtype=np.float64)
    n = time.shape[0]
    if n > MAX_SERIES_POINTS:
        idx = choose_indices(time, [v[:, j] for j in range(v.shape[1])], slice(0, n), SERIES_POINTS)
    else:
        idx = np.arange(n)
    return SeriesOut(
        name=name,
        unit=unit,
        axes=list(axes),
        time=np.round(time[idx], 6).tolist(),
        values=[rounded(v[idx, j]) for j in range(v.shape[1])],
    )


def _sphere_grid(n_lat: int = 7, n_lon: int = 12, n: int = 61) -> list[NDArray[np.float64]]:
    """Unit-sphere wireframe lines: parallels and meridians."""
    lines = []
    t = np.linspace(0.0, 2.0 * np.pi, n)
    for lat in np.radians(np.linspace(-75.0, 75.0, n_lat)):
        lines.append(
            np.column_stack(
                [np.cos(lat) * np.cos(t), np.cos(lat) * np.sin(t), np.full(n, np.sin(lat))]
            )
        )
    s = np.linspace(-np.pi / 2, np.pi / 2, n)
    for lon in np.linspace(0.0, np.pi, n_lon, endpoint=False):
        for side in (0.0, np.pi):
            lines.append(
                np.column_stack(
                    [np.cos(s) * np.cos(lon + side), np.cos(s) * np.sin(lon + side), np.sin(s)]
                )
            )
    return lines


def surface(
    A: NDArray[np.float64], b: NDArray[np.float64]
) -> tuple[list[list[float | None]], dict[str, list[list[float]]]]:
    """Wireframe (x, y, z lists with null breaks) and plane outlines of ``b + A·u``, ‖u‖ = 1."""
    wire: list[list[float | None]] = [[], [], []]
    for line in _sphere_grid():
        pts = line @ A.T + b
        for j in range(3):
            wire[j].extend(rounded(pts[:, j]))
            wire[j].append(None)
    t = np.linspace(0.0, 2.0 * np.pi, 121)
    circle = np.vstack([np.cos(t), np.sin(t)])
    outlines = {}
    for plane, (i, j) in PLANES.items():
        M = A[[i, j], :]
        L = np.linalg.cholesky(M @ M.T)
        pts = (L @ circle).T + b[[i, j]]
        outlines[plane] = [_finite(rounded(pts[:, 0])), _finite(rounded(pts[:, 1]))]
    return wire, outlines


def cloud(
    points: NDArray[np.float64],
    unit: str,
    shape: tuple[NDArray[np.float64], NDArray[np.float64]] | None,
) -> PointCloudOut:
    """Samples, with the surface ``b + A·u`` (``shape = (A, b)``) drawn over them if given."""
    wire: list[list[float | None]] = [[], [], []]
    outlines: dict[str, list[list[float]]] = {}
    if shape is not None:
        wire, outlines = surface(*shape)
    return PointCloudOut(
        unit=unit,
        x=_finite(rounded(points[:, 0])),
        y=_finite(rounded(points[:, 1])),
        z=_finite(rounded(points[:, 2])),
        wire_x=wire[0],
        wire_y=wire[1],
        wire_z=wire[2],
        outlines=outlines,
    )


def forward_matrix(cal: EllipsoidCalibration) -> NDArray[np.float64]:
    """``A`` with raw = b + A·u for unit vectors u: ``S·D·norm``."""
    norm = 1.0 if cal.norm is None else float(cal.norm)
    return np.asarray(cal.S @ np.diag(cal.signs) * norm)


def fit_out(outcome: FlowOutcome, rec: Recording, fit_id: str | None) -> FitOut:
    """The response of ``POST /api/calibrate/recordings/{id}/fit``."""
    time = rec.time
    cal = outcome.calibration
    q = cal.quality if cal is not None else None
    intervals = [
        IntervalOut(
            kind=s.kind,
            start=s.start,
            stop=s.stop,
            t0=float(time[s.start]),
            t1=float(time[s.stop - 1]),
            level=[float(v) if np.isfinite(v) else None for v in s.level],
            position=s.position,
            role=s.role,
            angle_deg=s.angle_deg,
        )
        for s in outcome.spans
    ]
    turns = []
    if cal is not None and outcome.rotation_deg is not None:
        done = [s for s in outcome.spans if s.kind == "turn" and s.angle_deg is not None]
        for k, s in enumerate(done):
            angle = float(s.angle_deg)  # type: ignore[arg-type]
            turns.append(
                TurnOut(
                    number=k + 1,
                    t0=float(time[s.start]),
                    t1=float(time[s.stop - 1]),
                    angle_deg=angle,
                    error_deg=abs(angle) - outcome.rotation_deg,
                )
            )
    raw_points = calibrated_points = cover = None
    missing: list[str] = []
    if outcome.raw_points is not None and outcome.raw_points.shape[0]:
        if isinstance(cal, EllipsoidCalibration) and outcome.calibrated_points is not None:
            norm = 1.0 if cal.norm is None else float(cal.norm)
            raw_points = cloud(outcome.raw_points, outcome.raw_unit, (forward_matrix(cal), cal.b))
            calibrated_points = cloud(
                outcome.calibrated_points, outcome.physical_unit, (norm * np.eye(3), np.zeros(3))
            )
            cover = coverage(outcome.calibrated_points, q.coverage if q is not None else None)
            missing = cover.missing_axes
        else:
            raw_points = cloud(outcome.raw_points, outcome.raw_unit, None)
    quality = json_safe(q.to_dict()) if q is not None else None
    return FitOut(
        fit_id=fit_id,
        flow=outcome.flow,
        unit=outcome.unit,
        sensor=outcome.sensor,
        axes=list(outcome.axes),
        raw_unit=outcome.raw_unit,
        physical_unit=outcome.physical_unit,
        refused=outcome.refusal,
        verdict=verdict(outcome.flow, cal, outcome.refusal, missing),
        summary=q.summary if q is not None else "",
        warnings=list(q.warnings) if q is not None else [],
        model=cal.model if cal is not None else None,
        parameters=json_safe(cal.parameters()) if cal is not None else None,
        standard_errors=quality["standard_errors"] if quality is not None else None,
        quality=quality,
        intervals=intervals,
        edited=outcome.edited,
        positions=outcome.positions,
        series=[series_out(time, *s) for s in outcome.series],
        turns=turns,
        spread_relative=json_safe(outcome.spread_relative),
        raw_points=raw_points,
        calibrated_points=calibrated_points,
        coverage=cover,
        field=outcome.field,
    )


def recording_out(item: CalibrationRecording) -> CalRecordingOut:
    """A calibration recording's description (no samples)."""
    rec = item.recording
    units = []
    for unit in rec.units:
        spec = rec.device.unit(unit)
        sensors = []
        for sensor in rec.sensors(unit):
            s = spec.sensors[sensor]  # type: ignore[index]
            arr = rec.raw(unit, sensor)
            sensors.append(
                CalSensorOut(
                    id=sensor,
                    label=SENSOR_LABELS.get(sensor, sensor),
                    axes=list(arr.axes),
                    signs=[s.axis_sign(a) for a in arr.axes],
                    raw_unit=arr.raw_unit,
                    unit=s.unit,
                    calibration=s.calibration,
                )
            )
        units.append(CalUnitOut(id=unit, label=spec.label, sensors=sensors))
    return CalRecordingOut(
        id=item.id,
        file_name=item.display_name,
        device=rec.device.id,
        device_name=rec.device.name,
        format=rec.metadata.format,
        fs=rec.fs,
        n_samples=rec.n_samples,
        duration_s=round(rec.duration, 6),
        start_date=rec.start_time.date().isoformat() if rec.start_time else None,
        units=units,
        flows=FlowUnitsOut(**flow_units(rec.device, rec)),
    )

"""The calibration screens' fits: the library driven exactly as ``gaitscope calibrate`` does.

Each flow takes one unit of a calibration recording (raw arrays as read, axis signs and
converter limits from the device description) and returns the fitted model — or the
library's refusal — with what the screens draw: the intervals the fit used (or that the
user chose), the raw and calibrated signals, the static or field samples in 3-D.

- ``acc1d``: :func:`~gaitscope.calibration.fit_two_point` on one axis (+1 g and −1 g rests).
- ``acc3d``: :func:`~gaitscope.calibration.detect_static` then
  :func:`~gaitscope.calibration.fit_ellipsoid` on the rests, reference norm 1 g.
- ``gyro``: :func:`~gaitscope.calibration.fit_gyro` on one axis (rests and known turns).
- ``mag``: :func:`~gaitscope.calibration.fit_ellipsoid` on every sample except flagged
  spikes, reference norm the local field (typed in, or IGRF at a place and date).

Without user intervals every call is the CLI's, so the numbers are those of the library.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field
from typing import Any, Literal

import numpy as np
from numpy.typing import NDArray

from gaitscope.calibration import (
    ELLIPSOID_PARAMS,
    GYRO_PARAMS,
    Calibration,
    EllipsoidCalibration,
    StaticInterval,
    detect_static_details,
    find_turns,
    fit_ellipsoid,
    fit_gyro,
    fit_two_point,
    intervals_from_pairs,
    observation_indices,
    rest_level,
    saturated,
    session_inputs,
    smooth,
    with_provenance,
)
from gaitscope.devices import SensorSpec
from gaitscope.exceptions import CalibrationError, ParameterError
from gaitscope.params import validate_params
from gaitscope.recording import Recording
from gaitscope.server._calibration_field import resolve_field
from gaitscope.server._calibration_schemas import FieldOut, FitRequest, Flow
from gaitscope.server._calibration_units import FLOW_SENSOR, axis_of, check_unit, to_pairs

#: Most 3-D samples drawn (and used for the coverage picture).
MAX_POINTS = 10_000


@dataclass(frozen=True)
class Span:
    """An interval to draw: ``start`` ≤ i < ``stop``."""

    kind: Literal["static", "rest", "turn"]
    start: int
    stop: int
    level: tuple[float, ...] = ()
    position: int | None = None
    role: Literal["up", "down"] | None = None
    angle_deg: float | None = None


@dataclass
class FlowOutcome:
    """The result of one flow, before it is shaped for the screen.

    Attributes
    ----------
    calibration
        The model with provenance and the recording's raw unit; None when refused.
    refusal
        The library's message when it refused the data.
    series
        (name, unit, axes, (N, k) values) on the recording's time axis.
    raw_points, calibrated_points
        (M, 3) samples for the 3-D views (3-axis flows).
    """

    flow: Flow
    unit: str
    sensor: str
    axes: tuple[str, ...]
    raw_unit: str
    physical_unit: str
    calibration: Calibration | None = None
    refusal: str | None = None
    spans: list[Span] = field(default_factory=list)
    edited: bool = False
    positions: int | None = None
    series: list[tuple[str, str, tuple[str, ...], NDArray[np.float64]]] = field(
        default_factory=list
    )
    raw_points: NDArray[np.float64] | None = None
    calibrated_points: NDArray[np.float64] | None = None
    field: FieldOut | None = None
    spread_relative: float | None = None
    rotation_deg: float | None = None


# -- provenance ----------------------------------------------------------------------------
def _given(req: FitRequest) -> str:
    given = {**req.static_params, **req.fit_params}
    text = ", ".join(f"{k}={v}" for k, v in sorted(given.items())) or "default parameters"
    if req.intervals is not None or req.rotations is not None:
        text += "; intervals chosen in the app"
    return text


def _stamped(
    cal: Calibration, rec: Recording, source: str, unit: str, sensor: str, notes: str
) -> Calibration:
    """The fit with its provenance, as the CLI writes it, made "(web app)"."""
    return with_provenance(cal, rec, source, unit, sensor, notes, via="web app")


# -- helpers ---------------------------------------------------------------------------------
def _static_spans(ivs: list[StaticInterval], kind: Literal["static", "rest"]) -> list[Span]:
    return [Span(kind, iv.start, iv.stop, tuple(iv.level), iv.position) for iv in ivs]


def _interval(d: dict[str, Any]) -> StaticInterval:
    return StaticInterval(
        d["start"], d["stop"], tuple(d["level"]), tuple(d["spread"]), d["position"]
    )


def _thin(idx: NDArray[np.int64], limit: int = MAX_POINTS) -> NDArray[np.int64]:
    if idx.size <= limit:
        return idx
    return idx[np.linspace(0, idx.size - 1, limit).astype(np.int64)]


def _outcome(
    rec: Recording, req: FitRequest, spec: SensorSpec, axes: tuple[str, ...]
) -> FlowOutcome:
    return FlowOutcome(
        flow=req.flow,
        unit=req.unit,
        sensor=FLOW_SENSOR[req.flow],
        axes=axes,
        raw_unit=rec.raw(req.unit, FLOW_SENSOR[req.flow]).raw_unit,
        physical_unit=spec.unit,
        edited=req.intervals is not None or req.rotations is not None,
    )


# -- the flows -------------------------------------------------------------------------------
def _acc1d(rec: Recording, req: FitRequest, name: str) -> FlowOutcome:
    spec = check_unit(rec, "acc1d", req.unit)
    axis = axis_of(spec, req.axis, req.unit)
    inputs = session_inputs(rec, req.unit, "acc")
    raw, axes, adc = inputs.values, inputs.axes, inputs.adc_range
    x = raw[:, [axes.index(axis)]]
    pairs = to_pairs(rec.time, req.intervals, "static interval")
    out = _outcome(rec, req, spec, (axis,))
    out.series.append((f"Raw accelerometer {axis.upper()}", out.raw_unit, (axis,), x))
    try:
        cal = fit_two_point(
            x,
            time=rec.time,
            axes=(axis,),
            signs=[spec.axis_sign(axis)],
            intervals=pairs,
            params=dict(req.static_params),
            adc_range=adc,
        )
    except CalibrationError as exc:
        out.refusal = str(exc)
        cal = None
    if pairs is not None:
        ivs = intervals_from_pairs(pairs, x, "static intervals")
    elif cal is not None and cal.quality is not None and cal.quality.details.get("detection"):
        ivs = [_interval(d) for d in cal.quality.details["detection"]["intervals"]]
    else:
        ivs = detect_static_details(
            x, time=rec.time, params=dict(req.static_params), adc_range=adc
        ).intervals
    roles: dict[tuple[int, int], Literal["up", "down"]] = {}
    if cal is not None and cal.quality is not None:
        chosen = cal.quality.details["positions"][axis]
        for d in chosen["up"]:
            roles[(d["start"], d["stop"])] = "up"
        for d in chosen["down"]:
            roles[(d["start"], d["stop"])] = "down"
    out.spans = [
        dataclasses.replace(s, role=roles.get((s.start, s.stop)))
        for s in _static_spans(ivs, "static")
    ]
    out.positions = len({iv.position for iv in ivs})
    if cal is not None:
        out.calibration = _stamped(
            cal, rec, name, req.unit, "acc", f"two-point fit of axis {axis} ({_given(req)})"
        )
        out.series.append((f"Calibrated accelerometer {axis.upper()}", "g", (axis,), cal.apply(x)))
    return out


def _gyro(rec: Recording, req: FitRequest, name: str) -> FlowOutcome:
    spec = check_unit(rec, "gyro", req.unit)
    axis = axis_of(spec, req.axis, req.unit)
    inputs = session_inputs(rec, req.unit, "gyr")
    raw, axes, adc = inputs.values, inputs.axes, inputs.adc_range
    x = raw[:, axes.index(axis)]
    params = validate_params(GYRO_PARAMS, dict(req.fit_params), f"gyroscope {axis} fit")
    rests = to_pairs(rec.time, req.intervals, "rest")
    turns = to_pairs(rec.time, req.rotations, "turn")
    out = _outcome(rec, req, spec, (axis,))
    out.rotation_deg = float(params["rotation_deg"])
    out.series.append((f"Raw gyroscope {axis.upper()}", out.raw_unit, (axis,), x[:, None]))
    try:
        cal = fit_gyro(
            x,
            time=rec.time,
            static=rests,
            rotations=turns,
            sign=spec.axis_sign(axis),
            axis=axis,
            params=dict(req.fit_params),
            static_params=dict(req.static_params),
            adc_range=adc,
        )
    except CalibrationError as exc:
        out.refusal = str(exc)
        if rests is not None:
            rest_ivs = intervals_from_pairs(rests, x[:, None], "rests")
        else:
            rest_ivs = detect_static_details(
                x[:, None], time=rec.time, params=dict(req.static_params), adc_range=adc
            ).intervals
        out.spans = _static_spans(rest_ivs, "rest")
        if turns is None:
            level = rest_level(smooth(x, rec.time, params["smoothing_s"]))
            turns = [(tn.start, tn.stop) for tn in find_turns(x, rec.time, level, params)]
        out.spans += [Span("turn", a, b) for a, b in turns]
        return out
    assert cal.quality is not None and cal.angles_deg is not None
    details = cal.quality.details
    out.spans = [
        Span("rest", d["start"], d["stop"], tuple(d["level"]), d["position"])
        for d in details["rests"]
    ]
    out.spans += [
        Span("turn", d["start"], d["stop"], angle_deg=float(a))
        for d, a in zip(details["rotations"], cal.angles_deg, strict=True)
    ]
    out.spread_relative = details["spread_relative"]
    out.calibration = _stamped(
        cal,
        rec,
        name,
        req.unit,
        "gyr",
        f"gyroscope fit of axis {axis}, turns of {params['rotation_deg']:g}° ({_given(req)})",
    )
    rate = cal.apply(x)
    steps = np.diff(rec.time) * 0.5 * (rate[1:] + rate[:-1])
    angle = np.concatenate([[0.0], np.cumsum(steps)])
    out.series.append((f"Calibrated gyroscope {axis.upper()}", "deg/s", (axis,), rate[:, None]))
    out.series.append((f"Integrated angle {axis.upper()}", "deg", (axis,), angle[:, None]))
    return out


def _ellipsoid_points(
    out: FlowOutcome, raw: NDArray[np.float64], idx: NDArray[np.int64], cal: Calibration | None
) -> None:
    idx = _thin(idx[np.isfinite(raw[idx]).all(axis=1)])
    out.raw_points = raw[idx]
    if cal is not None:
        out.calibrated_points = cal.apply(raw[idx])


def _acc3d(rec: Recording, req: FitRequest, name: str) -> FlowOutcome:
    spec = check_unit(rec, "acc3d", req.unit)
    inputs = session_inputs(rec, req.unit, "acc")
    raw, axes, adc = inputs.values, inputs.axes, inputs.adc_range
    pairs = to_pairs(rec.time, req.intervals, "static interval")
    out = _outcome(rec, req, spec, axes)
    out.series.append(("Raw accelerometer", out.raw_unit, axes, raw))
    if pairs is None:
        ivs = detect_static_details(
            raw, time=rec.time, params=dict(req.static_params), adc_range=adc
        ).intervals
    else:
        ivs = intervals_from_pairs(pairs, raw, "static intervals")
    out.spans = _static_spans(ivs, "static")
    out.positions = len({iv.position for iv in ivs})
    cal: EllipsoidCalibration | None = None
    try:
        cal = fit_ellipsoid(
            raw,
            1.0,
            intervals=ivs,
            signs=[spec.axis_sign(a) for a in axes],
            params=dict(req.fit_params),
            adc_range=adc,
            sensor="acc",
            physical_unit=spec.unit,
            axes=axes,  # type: ignore[arg-type]
        )
    except CalibrationError as exc:
        out.refusal = str(exc)
    if ivs:  # the static samples the fit used, picked as fit_ellipsoid picks them
        p = validate_params(ELLIPSOID_PARAMS, dict(req.fit_params), "ellipsoid fit")
        used, _ = observation_indices(
            ~saturated(raw, adc), ivs, p["samples_per_interval"], p["max_samples"]
        )
        _ellipsoid_points(out, raw, used, cal)
    if cal is not None:
        out.calibration = _stamped(
            cal,
            rec,
            name,
            req.unit,
            "acc",
            f"ellipsoid fit of {len(ivs)} rests ({_given(req)})",
        )
        out.series.append(("Calibrated accelerometer", spec.unit, axes, cal.apply(raw)))
    return out


def _mag(rec: Recording, req: FitRequest, name: str) -> FlowOutcome:
    spec = check_unit(rec, "mag", req.unit)
    if req.intervals is not None:
        raise ParameterError("the magnetometer fit uses every sample; it takes no intervals")
    inputs = session_inputs(rec, req.unit, "mag")
    raw, axes, adc = inputs.values, inputs.axes, inputs.adc_range
    ref = resolve_field(req.field, rec)
    out = _outcome(rec, req, spec, axes)
    out.field = ref
    out.series.append(("Raw magnetometer", out.raw_unit, axes, raw))
    spikes = rec.spike_mask(req.unit, "mag")
    excluded = None if spikes is None else np.asarray(spikes).any(axis=1)
    cal: EllipsoidCalibration | None = None
    try:
        cal = fit_ellipsoid(
            raw,
            ref.gauss,
            exclude=excluded,
            signs=[spec.axis_sign(a) for a in axes],
            params=dict(req.fit_params),
            adc_range=adc,
            sensor="mag",
            physical_unit=spec.unit,
            axes=axes,  # type: ignore[arg-type]
        )
    except CalibrationError as exc:
        out.refusal = str(exc)
    keep = ~saturated(raw, adc) & (True if excluded is None else ~excluded)
    _ellipsoid_points(out, raw, np.flatnonzero(keep), cal)
    if cal is not None:
        out.calibration = _stamped(
            cal, rec, name, req.unit, "mag", f"ellipsoid fit, {ref.source} ({_given(req)})"
        )
        out.series.append(("Calibrated magnetometer", spec.unit, axes, cal.apply(raw)))
    return out


_FLOWS = {"acc1d": _acc1d, "acc3d": _acc3d, "gyro": _gyro, "mag": _mag}


def run_flow(rec: Recording, req: FitRequest, display_name: str) -> FlowOutcome:
    """Run one calibration flow on ``rec``.

    Raises
    ------
    ParameterError
        For a unit, axis, interval or parameter the request gets wrong (a refusal of the data
        by the library is not raised: it is the outcome's ``refusal``).
    """
    return _FLOWS[req.flow](rec, req, display_name)

"""Which units of a calibration recording each calibration screen can fit, and the screens'
intervals (seconds) as sample ranges."""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from gaitscope.devices import DeviceSpec, SensorSpec, UnitSpec
from gaitscope.exceptions import ParameterError
from gaitscope.recording import Recording

#: The sensor each flow calibrates.
FLOW_SENSOR: dict[str, str] = {"acc1d": "acc", "acc3d": "acc", "gyro": "gyr", "mag": "mag"}
FLOW_NAMES: dict[str, str] = {
    "acc1d": "1-axis accelerometer",
    "acc3d": "3-axis accelerometer",
    "gyro": "gyroscope",
    "mag": "magnetometer",
}
#: Times within this of a sample are that sample (round trips through JSON and the plots).
TIME_TOLERANCE_S = 1e-9


def _flows_of(unit: UnitSpec) -> list[str]:
    sensors = unit.sensors
    out = []
    acc = sensors.get("acc")
    if acc is not None:
        if acc.calibration == "two_point" or len(acc.axis_names) < 3:
            out.append("acc1d")
        if len(acc.axis_names) == 3:
            out.append("acc3d")
    if "gyr" in sensors:
        out.append("gyro")
    mag = sensors.get("mag")
    if mag is not None and len(mag.axis_names) == 3:
        out.append("mag")
    return out


def flow_units(device: DeviceSpec, rec: Recording | None = None) -> dict[str, list[str]]:
    """Unit ids each flow can calibrate (those with data in ``rec`` when given)."""
    out: dict[str, list[str]] = {f: [] for f in FLOW_SENSOR}
    for unit in device.units:
        for flow in _flows_of(unit):
            if rec is None or rec.has(unit.id, FLOW_SENSOR[flow]):
                out[flow].append(unit.id)
    return out


def check_unit(rec: Recording, flow: str, unit: str) -> SensorSpec:
    allowed = flow_units(rec.device, rec)[flow]
    if unit not in allowed:
        have = ", ".join(allowed) or "none"
        raise ParameterError(
            f"unit {unit!r} of this {rec.device.name} recording cannot be calibrated as a "
            f"{FLOW_NAMES[flow]}; units that can: {have}"
        )
    return rec.device.unit(unit).sensors[FLOW_SENSOR[flow]]  # type: ignore[index]


def axis_of(spec: SensorSpec, axis: str | None, unit: str) -> str:
    axes = spec.axis_names
    if axis is None:
        return axes[0]
    if axis not in axes:
        raise ParameterError(f"{unit} has no axis {axis!r}; its axes are {', '.join(axes)}")
    return axis


def to_pairs(
    time: NDArray[np.float64], spans: list[tuple[float, float]] | None, what: str
) -> list[tuple[int, int]] | None:
    """Intervals [t0, t1] in seconds → sample (start, stop) pairs, stop exclusive.

    The pair holds every sample with ``t0 <= time <= t1``: an interval drawn from the
    ``t0``/``t1`` of a detected interval (first and last sample times) gives it back exactly.
    """
    if spans is None:
        return None
    n = time.shape[0]
    pairs = []
    for t0, t1 in spans:
        if not (np.isfinite(t0) and np.isfinite(t1) and t0 < t1):
            raise ParameterError(f"{what} [{t0}, {t1}] s: expected t0 < t1 (seconds)")
        start = int(np.searchsorted(time, t0 - TIME_TOLERANCE_S, side="left"))
        stop = int(np.searchsorted(time, t1 + TIME_TOLERANCE_S, side="right"))
        start, stop = min(max(start, 0), n), min(max(stop, 0), n)
        if stop - start < 2:
            raise ParameterError(
                f"{what} [{t0:g}, {t1:g}] s holds {max(stop - start, 0)} sample(s) of the "
                f"recording ({time[0]:g}–{time[-1]:g} s); expected at least 2"
            )
        pairs.append((start, stop))
    return sorted(pairs)

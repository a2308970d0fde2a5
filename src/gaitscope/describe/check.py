"""What a device description reads from a sample: units, sensors, rate, values, warnings.

>>> from gaitscope.describe.check import check_device
>>> report = check_device("my_imu.yaml", "sample.csv")                  # doctest: +SKIP
>>> report.fs, report.n_samples, [s.sensor for s in report.sensors]    # doctest: +SKIP

The sample is read exactly as ``gaitscope.read(sample, device=...)`` reads it; the report
adds each axis's range of raw values and hints where the values do not look like the unit
the description gives (an accelerometer "in g" whose vector reads 9.8 at rest is in m/s²).
Reading errors are raised as they are (:class:`~gaitscope.exceptions.ReadError`, naming the
file and the field).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
from numpy.typing import NDArray
from pydantic import BaseModel, ConfigDict

from gaitscope.constants import UNIT_TO_SI
from gaitscope.devices._registry import load_device
from gaitscope.devices._spec import DeviceSpec, SensorSpec
from gaitscope.recording._unit_check import value_unit_hints


class _Model(BaseModel):
    model_config = ConfigDict(
        frozen=True, extra="forbid", json_schema_serialization_defaults_required=True
    )


class CheckedAxis(_Model):
    """One axis as read: its channel and the range of its raw values."""

    axis: str
    channel: int | str | None
    sign: int
    min: float | None
    max: float | None
    mean: float | None
    n_invalid: int


class CheckedSensor(_Model):
    """One sensor as read."""

    unit: str
    unit_label: str
    segment: str
    sensor: str
    raw_unit: str
    calibrated_unit: str
    calibration: str
    adc_range: tuple[float, float] | None
    axes: list[CheckedAxis]


class DescriptionCheck(_Model):
    """What the description reads from the sample."""

    device: str
    name: str
    sample: str
    format: str
    fs: float
    n_samples: int
    duration_s: float
    start_time: str | None
    sensors: list[CheckedSensor]
    warnings: list[str]
    hints: list[str]


def _axis(name: str, spec: SensorSpec, values: NDArray[np.float64]) -> CheckedAxis:
    finite = values[np.isfinite(values)]
    channel = spec.axes[name].channel if spec.axes is not None else None
    return CheckedAxis(
        axis=name,
        channel=channel,
        sign=spec.axis_sign(name),
        min=float(finite.min()) if finite.size else None,
        max=float(finite.max()) if finite.size else None,
        mean=float(finite.mean()) if finite.size else None,
        n_invalid=int(values.size - finite.size),
    )


def unit_hints(where: str, sensor: str, spec: SensorSpec, values: NDArray[np.float64]) -> list[str]:
    """Where the values do not look like the raw unit the description gives."""
    hints = []
    if spec.raw_unit not in UNIT_TO_SI or spec.unit not in UNIT_TO_SI:
        known = ", ".join(UNIT_TO_SI)
        hints.append(
            f"{where}: unit {spec.raw_unit!r} -> {spec.unit!r}: give known units ({known})"
        )
        return hints
    if spec.raw_unit == "counts":
        if spec.calibration == "none" and spec.unit != "counts":
            hints.append(f"{where}: counts cannot become {spec.unit} without a calibration model")
        return hints
    hints += value_unit_hints(where, sensor, spec, values)
    return hints


def check_device(device: str | Path | DeviceSpec, sample: str | Path) -> DescriptionCheck:
    """Read ``sample`` through ``device`` and report what it reads."""
    from gaitscope.readers import read

    spec = load_device(device)
    rec = read(sample, spec)
    sensors = []
    hints: list[str] = []
    for unit in spec.units:
        for sensor, sensor_spec in unit.sensors.items():
            if not rec.has(unit.id, sensor):
                continue
            values = np.asarray(rec.raw(unit.id, sensor).values, dtype=np.float64)
            axes = [
                _axis(a, sensor_spec, values[:, i]) for i, a in enumerate(sensor_spec.axis_names)
            ]
            sensors.append(
                CheckedSensor(
                    unit=unit.id,
                    unit_label=unit.label,
                    segment=unit.segment,
                    sensor=sensor,
                    raw_unit=sensor_spec.raw_unit,
                    calibrated_unit=sensor_spec.unit,
                    calibration=sensor_spec.calibration,
                    adc_range=sensor_spec.adc_range,
                    axes=axes,
                )
            )
            hints += unit_hints(f"{unit.id} {sensor}", sensor, sensor_spec, values)
            if sensor_spec.calibration not in ("none", "lookup") and spec.calibration_set is None:
                hints.append(
                    f"{unit.id} {sensor}: calibration {sensor_spec.calibration} needs a "
                    "calibration file (gaitscope calibrate) before processing"
                )
    return DescriptionCheck(
        device=spec.id,
        name=spec.name,
        sample=str(sample),
        format=spec.format.kind,
        fs=rec.fs,
        n_samples=rec.n_samples,
        duration_s=rec.duration,
        start_time=rec.start_time.isoformat() if rec.start_time else None,
        sensors=sensors,
        # a wrong unit is among the hints (the reader's flag says the same)
        warnings=[f"{w.kind}: {w.message}" for w in rec.warnings if w.kind != "wrong_unit"],
        hints=hints,
    )

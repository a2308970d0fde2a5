"""Applying a calibration set to a recording: raw counts → physical signals, unit by unit.

The raw arrays are never modified. Flagged magnetometer spikes (the recording's automatic
mask, or an edited one) are replaced by linear interpolation in the calibrated signal; dead
channels give NaN and a warning, never made-up numbers. Each unit is calibrated on its own
(:func:`calibrate_unit`), so the processing pipeline can run and cache units in parallel.
"""

from __future__ import annotations

import functools
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from numpy.typing import ArrayLike, NDArray

from gaitscope._words import word_for
from gaitscope.calibration.models.ellipsoid import EllipsoidCalibration
from gaitscope.calibration.models.full_imu import FullImuCalibration
from gaitscope.calibration.models.gyro import GyroCalibration
from gaitscope.calibration.models.identity import IdentityCalibration, unit_factor
from gaitscope.calibration.models.lookup import LookupCalibration
from gaitscope.calibration.models.model import Calibration
from gaitscope.calibration.models.two_point import TwoPointCalibration
from gaitscope.calibration.storage.sets import CalibrationSet, load_set
from gaitscope.constants import UNIT_TO_SI
from gaitscope.devices import sensor_display_name
from gaitscope.exceptions import CalibrationError
from gaitscope.recording import Recording

#: Models whose every output depends on one raw axis only.
_PER_AXIS = (TwoPointCalibration, GyroCalibration, IdentityCalibration, LookupCalibration)


@dataclass(frozen=True, eq=False)
class CalibratedArray:
    """Calibrated samples of one sensor of one unit.

    Attributes
    ----------
    values
        (N, n_axes) float64 in :attr:`unit` (the sensor's display unit: g, deg/s, G, deg,
        counts); NaN on dead channels.
    axes
        Axis ids, one per column.
    unit
        Physical unit of ``values``.
    unit_id, sensor
        Which body unit and sensor.
    replaced
        (N, n_axes) True where a flagged spike was replaced by interpolation.
    dead_axes
        Axes that are NaN because a raw channel is dead.
    """

    values: NDArray[np.float64]
    axes: tuple[str, ...]
    unit: str
    unit_id: str = ""
    sensor: str = ""
    replaced: NDArray[np.bool_] | None = None
    dead_axes: tuple[str, ...] = ()

    def __post_init__(self) -> None:
        self.values.setflags(write=False)

    def __getitem__(self, axis: str) -> NDArray[np.float64]:
        try:
            return self.values[:, self.axes.index(axis)]
        except ValueError:
            raise CalibrationError(
                f"{self.unit_id}/{self.sensor} has no axis {axis!r}; its axes are "
                f"{', '.join(self.axes)}"
            ) from None

    def __len__(self) -> int:
        return int(self.values.shape[0])

    def to_si(self) -> CalibratedArray:
        """The same samples in SI units: m/s², rad/s, µT (fields), rad; counts stay counts."""
        try:
            si_unit, factor = UNIT_TO_SI[self.unit]
        except KeyError:
            raise CalibrationError(
                f"{self.unit_id}/{self.sensor}: no SI conversion for unit {self.unit!r}"
            ) from None
        return CalibratedArray(
            values=self.values * factor,
            axes=self.axes,
            unit=si_unit,
            unit_id=self.unit_id,
            sensor=self.sensor,
            replaced=self.replaced,
            dead_axes=self.dead_axes,
        )


@dataclass
class CalibratedUnit:
    """Every calibrated sensor of one unit, with the calibrations used and the warnings."""

    unit_id: str
    signals: dict[str, CalibratedArray] = field(default_factory=dict)
    calibrations: dict[str, Calibration] = field(default_factory=dict)
    warnings: list[str] = field(default_factory=list)


def _interpolate(
    values: NDArray[np.float64], time: NDArray[np.float64], mask: NDArray[np.bool_]
) -> None:
    """Replace ``values[mask]`` (per column) by linear interpolation in time, in place (a
    column without a flagged sample is not scanned further: the usual case)."""
    if not mask.any():
        return
    for j in range(values.shape[1]):
        bad = mask[:, j]
        if not bad.any():
            continue
        good = ~bad & np.isfinite(values[:, j])
        if good.sum() >= 2:
            values[bad, j] = np.interp(time[bad], time[good], values[good, j])


@functools.lru_cache(maxsize=256)
def _identity(
    axes: tuple[str, ...], raw_unit: str, physical_unit: str, signs: tuple[int, ...]
) -> IdentityCalibration:
    """The ``none`` model of these axes, units and signs, made once (it is immutable and
    holds nothing else; its checks cost ~8 µs a sensor)."""
    return IdentityCalibration(
        axes=axes, raw_unit=raw_unit, physical_unit=physical_unit, signs=signs
    )


def _model_for(
    recording: Recording, cal_set: CalibrationSet | None, unit: str, sensor: str
) -> Calibration:
    spec = recording.device.unit(unit).sensors[sensor]  # type: ignore[index]
    raw = recording.raw(unit, sensor)
    if spec.calibration == "none":
        axis_signs = tuple(spec.axis_sign(a) for a in raw.axes)
        return _identity(
            tuple(raw.axes), raw.raw_unit, spec.unit, axis_signs if -1 in axis_signs else ()
        )
    if cal_set is None:
        raise CalibrationError(
            f"unit {unit!r} sensor {sensor!r} needs a {spec.calibration} calibration, but device "
            f"{recording.device.id!r} has no calibration set; give one (--calibration DIR)"
        )
    cal = cal_set.get(unit, sensor)
    where = f"calibration set {cal_set.id!r}, {unit}/{sensor}"
    if set(cal.axes) != set(raw.axes):
        raise CalibrationError(
            f"{where}: the calibration has axes {', '.join(cal.axes)} but the recording has "
            f"{', '.join(raw.axes)}; is it a file for another device?"
        )
    if cal.raw_unit != raw.raw_unit:
        raise CalibrationError(
            f"{where}: calibration expects raw {cal.raw_unit}, the recording holds {raw.raw_unit}"
        )
    if isinstance(cal, EllipsoidCalibration):
        signs = np.array([spec.axis_sign(a) for a in cal.axes], dtype=float)
        if not np.array_equal(signs, cal.signs):
            raise CalibrationError(
                f"{where}: the file's axis signs {cal.signs.astype(int).tolist()} differ from the "
                f"device description's {signs.astype(int).tolist()}; it was made for another "
                "description"
            )
    return cal


def calibrate_unit(
    recording: Recording,
    calibration_set: CalibrationSet | None,
    unit: str,
    *,
    spike_masks: Mapping[tuple[str, str], ArrayLike] | None = None,
) -> CalibratedUnit:
    """Calibrate every sensor of one unit (see :func:`calibrate_recording`)."""
    out = CalibratedUnit(unit_id=unit)
    if cal_set_device(calibration_set) not in (None, recording.device.id):
        raise CalibrationError(
            f"calibration set {calibration_set.id!r} is for device {calibration_set.device!r}, "  # type: ignore[union-attr]
            f"but the recording is from {recording.device.id!r}"
        )
    spec = recording.device.unit(unit)
    dead = recording.dead_channels()
    sensors = sorted(recording.sensors(unit), key=lambda s: 0 if s == "acc" else 1)
    for sensor in sensors:
        cal = _model_for(recording, calibration_set, unit, sensor)
        raw = recording.raw(unit, sensor)
        order = [cal.axes.index(a) for a in raw.axes]  # calibration columns in recording order
        same_order = order == sorted(order)
        # No permutation copies when the orders agree (they do for every built-in device):
        # each one is a fresh (N, k) array, and fresh memory is what a long recording costs.
        # the raw dtype (int16 counts) as it is: each model converts to float64 itself, the
        # column-major ones value by value while they calibrate, without a float64 copy
        raw_cal_order = raw.values
        if not same_order:
            raw_cal_order = raw_cal_order[:, np.argsort(order)]
        if isinstance(cal, FullImuCalibration) and cal.needs_acceleration:
            if "acc" not in out.signals:
                raise CalibrationError(
                    f"{unit}/{sensor}: the full-IMU gyroscope calibration needs the unit's "
                    "accelerometer"
                )
            values = cal.apply(raw_cal_order, acc=out.signals["acc"].values)
        else:
            # column-major where the model writes it: the orientation inputs are then the
            # calibrated columns themselves, not a contiguous copy of each (see freeze below)
            values = cal.apply_by_axis(raw_cal_order)
        values = values if same_order else values[:, order]
        if values.dtype != np.float64 or np.may_share_memory(values, raw.values):
            values = np.array(values, dtype=np.float64)  # edited in place below: never the raw
        display = spec.sensors[sensor].unit  # type: ignore[index]
        if cal.physical_unit != display:
            values *= unit_factor(cal.physical_unit, display, f"{unit}/{sensor}")
        # spikes: the edited mask if given, else the automatic one
        mask = None
        if spike_masks is not None and (unit, sensor) in spike_masks:
            mask = np.asarray(spike_masks[(unit, sensor)], dtype=bool)
        elif recording.spike_mask(unit, sensor) is not None:
            mask = np.asarray(recording.spike_mask(unit, sensor), dtype=bool)
        replaced = None
        if mask is not None:
            if mask.ndim == 1:
                mask = np.repeat(mask[:, None], values.shape[1], axis=1)
            if mask.shape != values.shape:
                raise CalibrationError(
                    f"{unit}/{sensor}: spike mask of shape {mask.shape}; expected {values.shape} "
                    "(samples × axes)"
                )
            if not isinstance(cal, _PER_AXIS):
                mask = np.repeat(mask.any(axis=1, keepdims=True), values.shape[1], axis=1)
            _interpolate(values, recording.time, mask)
            replaced = mask
        dead_axes = tuple(a for a in raw.axes if (unit, sensor, a) in dead)
        if dead_axes:
            # a model mixing axes spreads a dead raw axis into every output
            nan_axes = dead_axes if isinstance(cal, _PER_AXIS) else raw.axes
            for a in nan_axes:
                values[:, raw.axes.index(a)] = np.nan
            out.warnings.append(
                f"{sensor_display_name(recording.device, unit, sensor)}: raw "
                f"{word_for(len(dead_axes), 'channel')} "
                f"{'/'.join(dead_axes)} constant over the whole "
                "recording (dead); calibrated "
                f"{'/'.join(nan_axes)} set to NaN"
            )
        _freeze(values)
        out.signals[sensor] = CalibratedArray(
            values=values,
            axes=raw.axes,
            unit=display,
            unit_id=unit,
            sensor=sensor,
            replaced=replaced,
            dead_axes=tuple(nan_axes) if dead_axes else (),
        )
        out.calibrations[sensor] = cal
    return out


def _freeze(values: NDArray[np.float64]) -> None:
    """Make the calibrated ``values`` and the array owning their memory read-only.

    They are made here, shared with no other array, and never written again: frozen, no
    array can write them (without first making it writeable), so a
    :class:`~gaitscope.orientation.SegmentSignals` keeps their contiguous columns as they
    are instead of copying them."""
    owner = values.base
    if (
        isinstance(owner, np.ndarray)
        and owner.base is None
        and owner.shape == values.shape[::-1]  # the column-major buffer, nothing larger
    ):
        owner.setflags(write=False)
    values.setflags(write=False)


def cal_set_device(cal_set: CalibrationSet | None) -> str | None:
    """Device id of a set (None for no set)."""
    return None if cal_set is None else cal_set.device


class CalibratedRecording:
    """Calibrated signals of a recording, per unit and sensor (raw arrays untouched).

    Attributes
    ----------
    recording
        The raw recording.
    calibration_set
        The set used (None when every sensor needed none).
    units
        Unit ids calibrated, in device order.
    warnings
        Sentences about dead channels and other problems found.
    """

    def __init__(
        self,
        recording: Recording,
        calibration_set: CalibrationSet | None,
        units: Mapping[str, CalibratedUnit],
    ) -> None:
        self.recording = recording
        self.calibration_set = calibration_set
        self._units = dict(units)
        self.units = tuple(u for u in recording.units if u in self._units)
        self.warnings = [w for u in self.units for w in self._units[u].warnings]

    @property
    def time(self) -> NDArray[np.float64]:
        """(N,) sample times in seconds."""
        return self.recording.time

    @property
    def fs(self) -> float:
        """Nominal sampling rate in Hz."""
        return self.recording.fs

    def unit(self, unit: str) -> CalibratedUnit:
        """Everything calibrated for one unit."""
        try:
            return self._units[unit]
        except KeyError:
            raise CalibrationError(
                f"unit {unit!r} was not calibrated; calibrated units: {', '.join(self.units)}"
            ) from None

    def sensors(self, unit: str) -> tuple[str, ...]:
        """Calibrated sensors of ``unit`` in the device's order."""
        have = self.unit(unit).signals
        return tuple(s for s in self.recording.sensors(unit) if s in have)

    def signal(self, unit: str, sensor: str) -> CalibratedArray:
        """Calibrated samples of one sensor of one unit, in the sensor's display unit."""
        signals = self.unit(unit).signals
        if sensor not in signals:
            raise CalibrationError(
                f"unit {unit!r} has no calibrated {sensor!r}; it has: "
                f"{', '.join(signals) or 'none'}"
            )
        return signals[sensor]

    def calibration(self, unit: str, sensor: str) -> Calibration:
        """The calibration that produced :meth:`signal`."""
        return self.unit(unit).calibrations[sensor]

    def __repr__(self) -> str:
        set_id = self.calibration_set.id if self.calibration_set else None
        return (
            f"CalibratedRecording(device={self.recording.device.id!r}, set={set_id!r}, "
            f"units={list(self.units)})"
        )


def resolve_set(
    recording: Recording, calibration_set: CalibrationSet | str | Path | None
) -> CalibrationSet | None:
    """The set to use: the one given (object, id or folder), else the device's default."""
    if isinstance(calibration_set, CalibrationSet):
        return calibration_set
    if calibration_set is not None:
        return load_set(calibration_set)
    if recording.device.calibration_set:
        return load_set(recording.device.calibration_set)
    return None


def calibrate_recording(
    recording: Recording,
    calibration_set: CalibrationSet | str | Path | None = None,
    *,
    units: list[str] | tuple[str, ...] | None = None,
    spike_masks: Mapping[tuple[str, str], ArrayLike] | None = None,
) -> CalibratedRecording:
    """Calibrate a recording.

    Parameters
    ----------
    recording
        The raw recording (not modified).
    calibration_set
        A set, a set id or folder; None uses the device's default set
        (``calibration_set:`` in its description).
    units
        Units to calibrate (default: all the recording has).
    spike_masks
        Edited spike masks by (unit, sensor): (N, n_axes) booleans replacing the recording's
        automatic ones.

    Raises
    ------
    CalibrationError
        When a selected unit's sensor has no calibration in the set (naming unit, sensor and
        set), or a calibration file does not fit the recording.
    """
    cal_set = resolve_set(recording, calibration_set)
    chosen = recording.units if units is None else tuple(units)
    for unit in chosen:
        recording.device.unit(unit)  # raises naming the device's units
        if unit not in recording.units:
            raise CalibrationError(
                f"unit {unit!r} has no data in this recording; it has: {', '.join(recording.units)}"
            )
    done = {
        unit: calibrate_unit(recording, cal_set, unit, spike_masks=spike_masks) for unit in chosen
    }
    return CalibratedRecording(recording, cal_set, done)

"""The recording model: raw samples of every unit and sensor on one time grid."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from datetime import datetime
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from gaitscope.devices import DeviceSpec
from gaitscope.exceptions import GaitScopeError
from gaitscope.recording._flags import QualityFlag
from gaitscope.recording._sensor_array import SensorArray


@dataclass(frozen=True)
class Metadata:
    """Where a recording came from.

    Attributes
    ----------
    source
        Path of the file that was read (None for recordings made in memory).
    sha256
        SHA-256 of that file's bytes (hex), or of the raw arrays for in-memory recordings.
    format
        Reader that produced it (``gaitwatch-mat``, ``gaitwatch-sd``, ``csv``).
    file_id
        The logger's file number, when the file says.
    prefix
        The logger's file prefix, when the file says.
    header
        Every header field as read, JSON-friendly.
    """

    source: Path | None
    sha256: str
    format: str
    file_id: int | None = None
    prefix: str | None = None
    header: dict[str, Any] = field(default_factory=dict)


@dataclass(frozen=True)
class NativeSamples:
    """Samples of a multiplexed axis at their true times, before resampling (seconds, raw)."""

    time: NDArray[np.float64]
    values: NDArray[np.float64]


class Recording:
    """Raw data of one recording of one device.

    Raw arrays are read-only: everything derived from them is a new array.

    Parameters
    ----------
    device
        The device description the data follows.
    time
        (N,) sample times in seconds from the first sample (strictly increasing; may be
        non-uniform when the logger dropped samples).
    sensors
        Raw arrays by (unit id, sensor id).
    metadata
        Source file, hash and header.
    fs
        Sampling rate in Hz (the nominal one; ``time`` holds the true times).
    start_time
        Wall-clock time of the first sample when the file says, else None.
    warnings
        Quality flags found while reading.
    spikes
        Automatically flagged spike samples by (unit, sensor): (N, n_axes) boolean masks.
    native
        Multiplexed axes at their true times by (unit, sensor, axis).
    """

    def __init__(
        self,
        device: DeviceSpec,
        time: NDArray[np.float64],
        sensors: Mapping[tuple[str, str], SensorArray],
        metadata: Metadata,
        fs: float,
        *,
        start_time: datetime | None = None,
        warnings: list[QualityFlag] | None = None,
        spikes: Mapping[tuple[str, str], NDArray[np.bool_]] | None = None,
        native: Mapping[tuple[str, str, str], NativeSamples] | None = None,
    ) -> None:
        time = np.asarray(time, dtype=np.float64)
        time.setflags(write=False)
        for key, arr in sensors.items():
            if len(arr) != time.shape[0]:
                raise ValueError(f"{key}: {len(arr)} samples but {time.shape[0]} time stamps")
        self.device = device
        self.time = time
        self.fs = float(fs)
        self.metadata = metadata
        self.start_time = start_time
        self.warnings: list[QualityFlag] = list(warnings or [])
        self._sensors = dict(sensors)
        self._spikes = {k: v.copy() for k, v in (spikes or {}).items()}
        for mask in self._spikes.values():
            mask.setflags(write=False)
        self._native = dict(native or {})

    # -- shape -------------------------------------------------------------------------
    @property
    def n_samples(self) -> int:
        """Number of samples N."""
        return int(self.time.shape[0])

    @property
    def duration(self) -> float:
        """Duration in seconds: last time stamp plus one nominal period."""
        if self.n_samples == 0:
            return 0.0
        return float(self.time[-1] + 1.0 / self.fs)

    @property
    def units(self) -> tuple[str, ...]:
        """Ids of the units with data, in device order."""
        present = {unit for unit, _ in self._sensors}
        return tuple(u for u in self.device.unit_ids if u in present)

    def sensors(self, unit: str) -> tuple[str, ...]:
        """Sensor ids of ``unit``, in the device description's order."""
        spec = self.device.unit(unit)
        return tuple(s for s in spec.sensors if (unit, s) in self._sensors)

    def has(self, unit: str, sensor: str) -> bool:
        """Whether ``unit`` has data for ``sensor``."""
        return (unit, sensor) in self._sensors

    # -- data --------------------------------------------------------------------------
    def raw(self, unit: str, sensor: str) -> SensorArray:
        """Raw samples of one sensor of one unit: (N, n_axes) with ``axes`` names."""
        try:
            return self._sensors[(unit, sensor)]
        except KeyError:
            self.device.unit(unit)  # raises naming the known units
            have = ", ".join(self.sensors(unit)) or "none"
            raise GaitScopeError(
                f"unit {unit!r} has no {sensor!r} data in this recording; it has: {have}"
            ) from None

    def spike_mask(self, unit: str, sensor: str) -> NDArray[np.bool_] | None:
        """Automatically flagged spikes of a sensor, (N, n_axes) booleans, or None."""
        return self._spikes.get((unit, sensor))

    def native(self, unit: str, sensor: str, axis: str) -> NativeSamples | None:
        """A multiplexed axis at its true sample times (before resampling), or None."""
        return self._native.get((unit, sensor, axis))

    def flags(self, kind: str | None = None) -> list[QualityFlag]:
        """Quality flags, optionally of one ``kind``."""
        return [w for w in self.warnings if kind is None or w.kind == kind]

    def dead_channels(self) -> set[tuple[str, str, str]]:
        """(unit, sensor, axis) of every channel that is constant over the whole recording."""
        return {
            (w.unit or "", w.sensor or "", a) for w in self.flags("dead_channel") for a in w.axes
        }

    # -- description -------------------------------------------------------------------
    def summary(self) -> dict[str, Any]:
        """A JSON-friendly description (what ``gaitscope info --json`` prints)."""
        units = []
        for unit in self.units:
            spec = self.device.unit(unit)
            units.append(
                {
                    "id": unit,
                    "label": spec.label,
                    "sensors": [
                        {
                            "id": s,
                            "axes": list(self.raw(unit, s).axes),
                            "raw_unit": self.raw(unit, s).raw_unit,
                            "unit": spec.sensors[s].unit,  # type: ignore[index]
                        }
                        for s in self.sensors(unit)
                    ],
                }
            )
        return {
            "file": str(self.metadata.source) if self.metadata.source else None,
            "sha256": self.metadata.sha256,
            "device": self.device.id,
            "format": self.metadata.format,
            "fs": self.fs,
            "n_samples": self.n_samples,
            "duration_s": round(self.duration, 6),
            "start_time": self.start_time.isoformat() if self.start_time else None,
            "file_id": self.metadata.file_id,
            "prefix": self.metadata.prefix,
            "units": units,
            "warnings": [w.to_dict() for w in self.warnings],
        }

    def __repr__(self) -> str:
        return (
            f"Recording(device={self.device.id!r}, fs={self.fs:g} Hz, n_samples={self.n_samples}, "
            f"units={list(self.units)})"
        )

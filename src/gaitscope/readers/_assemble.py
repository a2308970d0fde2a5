"""Turning the columns a reader found into a :class:`Recording`, following the device map.

Readers only know their file format; this module applies the device description (which
channel is which sensor axis, multiplexing, quality checks, spike detection), so that a new
device needs a YAML file and no code.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from datetime import datetime
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from gaitscope.devices import DeviceSpec, SensorSpec
from gaitscope.exceptions import ReadError
from gaitscope.readers._multiplex import demultiplex, native_spikes_on_grid
from gaitscope.recording import Metadata, NativeSamples, QualityFlag, Recording, SensorArray
from gaitscope.recording._quality import check_sensor
from gaitscope.recording._spikes import hampel_mask


@dataclass(frozen=True)
class ChannelTable:
    """Columns of a file, addressable by 1-based index or (when the file names them) name."""

    columns: Sequence[NDArray[np.number]]
    names: Sequence[str] | None = None

    def find(self, ref: int | str) -> NDArray[np.number] | None:
        """The column ``ref`` refers to, or None when the file has no such column."""
        if isinstance(ref, int):
            return self.columns[ref - 1] if 1 <= ref <= len(self.columns) else None
        if self.names is None:
            return None
        try:
            return self.columns[list(self.names).index(ref)]
        except ValueError:
            return None


def _axes_values(
    path: Path, table: ChannelTable, unit: str, sensor: str, spec: SensorSpec
) -> NDArray[np.number] | None:
    assert spec.axes is not None
    cols = {axis: table.find(src.channel) for axis, src in spec.axes.items()}
    missing = [str(spec.axes[a].channel) for a, c in cols.items() if c is None]
    if missing and spec.optional and len(missing) == len(cols):
        return None
    if missing:
        raise ReadError(
            path,
            f"{unit} {sensor}: column(s) {', '.join(missing)} required by the device description "
            "are not in the file",
        )
    return np.column_stack([cols[a] for a in spec.axes])


def _spike_flag(unit: str, sensor: str, axes: tuple[str, ...], mask: NDArray[np.bool_]) -> QualityFlag:
    idx = np.flatnonzero(mask.any(axis=1))
    return QualityFlag(
        kind="mag_spikes",
        message=(
            f"{unit} {sensor}: {idx.size} sample(s) flagged as spikes; they are replaced by "
            "interpolation in derived signals (review and edit the flags before processing)"
        ),
        unit=unit,
        sensor=sensor,
        axes=tuple(a for i, a in enumerate(axes) if mask[:, i].any()),
        count=int(idx.size),
        samples=tuple(int(i) for i in idx[:20]),
    )


def assemble(
    path: Path,
    device: DeviceSpec,
    table: ChannelTable,
    time: NDArray[np.float64],
    fs: float,
    metadata: Metadata,
    *,
    start_time: datetime | None = None,
    warnings: list[QualityFlag] | None = None,
) -> Recording:
    """Build a recording from file columns according to ``device``."""
    warnings = list(warnings or [])
    sensors: dict[tuple[str, str], SensorArray] = {}
    spikes: dict[tuple[str, str], NDArray[np.bool_]] = {}
    native: dict[tuple[str, str, str], NativeSamples] = {}
    n = time.shape[0]
    for unit in device.units:
        for sensor, spec in unit.sensors.items():
            mask: NDArray[np.bool_] | None = None
            if spec.multiplexed is not None:
                stream = table.find(spec.multiplexed.channel)
                if stream is None:
                    raise ReadError(
                        path, f"{unit.id} {sensor}: channel {spec.multiplexed.channel} not in the file"
                    )
                demux = demultiplex(stream, time, spec.multiplexed)
                values: NDArray[np.number] = demux.grid
                for axis, samples in demux.native.items():
                    native[(unit.id, sensor, axis)] = samples
                if demux.n_dropped:
                    warnings.append(
                        QualityFlag(
                            kind="dropped_values",
                            message=(
                                f"{unit.id} {sensor}: {demux.n_dropped} multiplexed value(s) in no "
                                "axis range were dropped"
                            ),
                            unit=unit.id,
                            sensor=sensor,
                            count=demux.n_dropped,
                        )
                    )
                if spec.detect_spikes:
                    mask = native_spikes_on_grid(demux, n, spec.multiplexed.resample)
            else:
                found = _axes_values(path, table, unit.id, sensor, spec)
                if found is None:
                    continue
                values = found
                if spec.detect_spikes:
                    mask = np.column_stack(
                        [hampel_mask(values[:, i]) for i in range(values.shape[1])]
                    )
            axes = spec.axis_names
            warnings.extend(check_sensor(unit.id, sensor, axes, values, spec))
            if mask is not None:
                dead = {i for i, a in enumerate(axes) if np.all(values[:, i] == values[0, i])}
                for i in dead:
                    mask[:, i] = False
                spikes[(unit.id, sensor)] = mask
                if mask.any():
                    warnings.append(_spike_flag(unit.id, sensor, axes, mask))
            sensors[(unit.id, sensor)] = SensorArray(
                unit=unit.id, sensor=sensor, axes=axes, values=values, raw_unit=spec.raw_unit
            )
    return Recording(
        device,
        time,
        sensors,
        metadata,
        fs,
        start_time=start_time,
        warnings=warnings,
        spikes=spikes,
        native=native,
    )

"""The raw data of a recording as a :class:`SignalTable` (``gaitscope convert``)."""

from __future__ import annotations

from typing import Any

from gaitscope.exports._table import Column, SignalTable
from gaitscope.recording import Recording


def raw_signal_id(unit: str, sensor: str, axis: str) -> str:
    """Stable id of a raw signal: ``right_shank/acc/x/raw``."""
    return f"{unit}/{sensor}/{axis}/raw"


def recording_metadata(rec: Recording) -> dict[str, Any]:
    """What every export says about its source recording."""
    return {
        "source": str(rec.metadata.source) if rec.metadata.source else None,
        "sha256": rec.metadata.sha256,
        "device": rec.device.id,
        "format": rec.metadata.format,
        "fs_hz": rec.fs,
        "start_time": rec.start_time.isoformat() if rec.start_time else None,
        "file_id": rec.metadata.file_id,
        "prefix": rec.metadata.prefix,
        "header": rec.metadata.header,
        "warnings": [w.to_dict() for w in rec.warnings],
    }


def raw_table(rec: Recording) -> SignalTable:
    """Every raw channel of ``rec`` with its unit."""
    columns = []
    for unit in rec.units:
        label = rec.device.unit(unit).label
        for sensor in rec.sensors(unit):
            arr = rec.raw(unit, sensor)
            for axis in arr.axes:
                columns.append(
                    Column(
                        id=raw_signal_id(unit, sensor, axis),
                        unit=arr.raw_unit,
                        values=arr[axis],
                        label=f"{label} {sensor} {axis}",
                    )
                )
    return SignalTable(time=rec.time, columns=columns, metadata=recording_metadata(rec))

"""Turning the columns a reader found into a :class:`Recording`, following the device map.

Readers only know their file format; this module applies the device description (which
channel is which sensor axis, multiplexing, quality checks, spike detection), so that a new
device needs a YAML file and no code.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from concurrent.futures import Executor, Future, ThreadPoolExecutor
from dataclasses import dataclass, replace
from datetime import datetime
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from gaitscope._threads import max_threads
from gaitscope._words import counted, word_for
from gaitscope.devices import DeviceSpec, SensorSpec, sensor_display_name
from gaitscope.exceptions import ReadError
from gaitscope.readers._multiplex import axis_spikes, demultiplex, spikes_on_grid
from gaitscope.readers._refs import sensor_in_file
from gaitscope.readers._values import screen_values
from gaitscope.recording import Metadata, NativeSamples, QualityFlag, Recording, SensorArray
from gaitscope.recording._quality import check_sensor
from gaitscope.recording._spikes import hampel_mask


@dataclass(frozen=True)
class ChannelTable:
    """Columns of a file, addressable by 1-based index or (when the file names them) name."""

    columns: Sequence[NDArray[np.number]]
    names: Sequence[str] | None = None
    matrix: NDArray[np.number] | None = None
    positions: Sequence[int] | None = None  # 1-based file column of each, when not 1, 2, ...

    def index(self, ref: int | str) -> int | None:
        """0-based position of column ``ref``, or None when the file has no such column."""
        if isinstance(ref, int) and self.positions is not None:
            return list(self.positions).index(ref) if ref in self.positions else None
        if isinstance(ref, int):
            return ref - 1 if 1 <= ref <= len(self.columns) else None
        if self.names is None or ref not in self.names:
            return None
        return list(self.names).index(ref)

    def find(self, ref: int | str) -> NDArray[np.number] | None:
        """The column ``ref`` refers to, or None when the file has no such column."""
        i = self.index(ref)
        return None if i is None else self.columns[i]

    def take(self, refs: Sequence[int | str]) -> NDArray[np.number]:
        """(N, len(refs)) array of the given columns (all must exist)."""
        idx = [i for i in (self.index(r) for r in refs) if i is not None]
        if len(idx) != len(refs):
            raise KeyError(f"columns missing among {list(refs)}")
        if self.matrix is not None:
            return self.matrix[:, idx]
        return np.column_stack([self.columns[i] for i in idx])


def _axes_values(
    path: Path, table: ChannelTable, unit: str, sensor: str, spec: SensorSpec
) -> NDArray[np.number] | None:
    assert spec.axes is not None
    refs = [src.channel for src in spec.axes.values()]
    missing = [str(r) for r in refs if table.index(r) is None]
    if missing and spec.optional and len(missing) == len(refs):
        return None
    if missing:
        raise ReadError(
            path,
            f"{unit} {sensor}: {word_for(len(missing), 'column')} {', '.join(missing)} "
            f"required by the device description {word_for(len(missing), 'is', 'are')} not in the "
            "file",
        )
    return table.take(refs)


def _spike_flag(
    unit: str, sensor: str, axes: tuple[str, ...], mask: NDArray[np.bool_]
) -> QualityFlag:
    idx = np.flatnonzero(mask.any(axis=1))
    return QualityFlag(
        kind="mag_spikes",
        message=(
            f"{unit} {sensor}: {counted(idx.size, 'sample')} flagged as spikes, replaced by "
            "interpolation in derived signals (review and edit the flags before processing)"
        ),
        unit=unit,
        sensor=sensor,
        axes=tuple(a for i, a in enumerate(axes) if mask[:, i].any()),
        count=int(idx.size),
        samples=tuple(int(i) for i in idx[:20]),
    )


def _filled(values: NDArray[np.number], invalid: NDArray[np.bool_]) -> NDArray[np.float64]:
    """``values`` with the invalid samples linearly interpolated (for spike detection)."""
    out = np.array(values, dtype=np.float64)
    index = np.arange(out.shape[0])
    for j in range(out.shape[1]):
        bad = invalid[:, j]
        if bad.any():
            out[bad, j] = np.interp(index[bad], index[~bad], out[~bad, j])
    return out


#: A queued spike scan of one axis: its future and the native samples it scans.
_Scan = tuple[Future[NDArray[np.bool_] | None], NDArray[np.float64]]


def _collect_scans(scans: Sequence[_Scan], floor: float) -> list[NDArray[np.bool_] | None]:
    """The spike scans' results, in order: those no other worker has started are taken back
    from the queue and run here (the last first), then those running elsewhere are waited
    for, so this job never waits for work queued behind it. ``floor``: the smallest spread
    a scan assumes, in the raw unit (1 count for counts, else 0)."""
    here: dict[int, NDArray[np.bool_] | None] = {}
    for i in reversed(range(len(scans))):
        future, values = scans[i]
        if future.cancel():  # not started elsewhere: run it here
            here[i] = axis_spikes(values, floor)
    return [here[i] if i in here else future.result() for i, (future, _) in enumerate(scans)]


@dataclass
class _SensorResult:
    array: SensorArray
    flags: list[QualityFlag]
    spikes: NDArray[np.bool_] | None
    native: dict[str, NativeSamples]


def _read_sensor(
    path: Path,
    table: ChannelTable,
    time: NDArray[np.float64],
    unit: str,
    sensor: str,
    spec: SensorSpec,
    pool: Executor,
) -> _SensorResult | None:
    """Raw array, quality flags, spike mask and native samples of one sensor (None if absent).

    A multiplexed sensor's spike scans (one per axis, on its native samples) are queued on
    ``pool`` once the stream is split, while this job resamples the axes: a worker done with
    the other sensors takes them, and this job runs any still waiting."""
    flags: list[QualityFlag] = []
    mask: NDArray[np.bool_] | None = None
    invalid: NDArray[np.bool_] | None = None
    native: dict[str, NativeSamples] = {}
    floor = 1.0 if spec.raw_unit == "counts" else 0.0  # spike scans' smallest spread
    if spec.multiplexed is not None:
        stream = table.find(spec.multiplexed.channel)
        if stream is None:
            raise ReadError(
                path, f"{unit} {sensor}: channel {spec.multiplexed.channel} not in the file"
            )
        scans: list[_Scan] = []

        def queue_scans(axes: dict[str, NativeSamples]) -> None:
            for axis in axes.values():
                scans.append((pool.submit(axis_spikes, axis.values, floor), axis.values))

        demux = demultiplex(
            stream, time, spec.multiplexed, queue_scans if spec.detect_spikes else None
        )
        values: NDArray[np.number] = demux.grid
        native = dict(demux.native)
        if demux.n_dropped:
            flags.append(
                QualityFlag(
                    kind="dropped_values",
                    message=(
                        f"{unit} {sensor}: {counted(demux.n_dropped, 'multiplexed value')} in no "
                        "axis "
                        f"range {word_for(demux.n_dropped, 'was', 'were')} dropped"
                    ),
                    unit=unit,
                    sensor=sensor,
                    count=demux.n_dropped,
                )
            )
        if spec.detect_spikes:
            spikes = _collect_scans(scans, floor)
            mask = spikes_on_grid(demux, spikes, time.shape[0], spec.multiplexed.resample)
    else:
        found = _axes_values(path, table, unit, sensor, spec)
        if found is None:
            return None
        screened = screen_values(path, unit, sensor, spec.axis_names, found, spec)
        values, invalid = screened.values, screened.invalid
        if screened.flag is not None:
            flags.append(screened.flag)
        if spec.detect_spikes:
            clean = values if invalid is None else _filled(values, invalid)
            mask = np.column_stack(
                [hampel_mask(clean[:, i], floor=floor) for i in range(values.shape[1])]
            )
    axes = spec.axis_names
    flags.extend(check_sensor(unit, sensor, axes, values, spec))
    if mask is not None:
        for i in range(len(axes)):
            if np.all(values[:, i] == values[0, i]):  # a dead channel has no spikes
                mask[:, i] = False
        if mask.any():
            flags.append(_spike_flag(unit, sensor, axes, mask))
    if invalid is not None:  # impossible samples: interpolated like spikes
        mask = invalid if mask is None else mask | invalid
    array = SensorArray(unit=unit, sensor=sensor, axes=axes, values=values, raw_unit=spec.raw_unit)
    return _SensorResult(array=array, flags=flags, spikes=mask, native=native)


def in_words(flag: QualityFlag, device: DeviceSpec) -> QualityFlag:
    """``flag`` with the channel its message starts with (``"trunk mag: …"``, ``"trunk mag
    x/y: …"``: the unit's id and the sensor's, as the checks write them) named as a person
    reads it: the unit's label in ``device`` and the sensor as a word (``"Center Trunk
    magnetometer: …"``). A message that does not start so is kept."""
    if flag.unit is None or flag.sensor is None:
        return flag
    prefix = f"{flag.unit} {flag.sensor}"
    if not flag.message.startswith((f"{prefix}:", f"{prefix} ")):
        return flag
    named = sensor_display_name(device, flag.unit, flag.sensor)
    return replace(flag, message=named + flag.message.removeprefix(prefix))


def assemble(
    path: Path,
    device: DeviceSpec,
    table: ChannelTable,
    time: NDArray[np.float64],
    fs: float,
    metadata: Metadata | Callable[[], Metadata],
    *,
    start_time: datetime | None = None,
    warnings: list[QualityFlag] | None = None,
) -> Recording:
    """Build a recording from file columns according to ``device``.

    Sensors are processed on a thread pool (the numba kernels and large numpy operations
    release the GIL); results are collected in device order, so the output is deterministic.
    ``metadata`` may be a function making it, called once the sensors are read: the file's
    hash it waits for (hashed on a thread of its own) then runs beside the sensors' jobs
    instead of before them.
    """
    jobs = [
        (unit.id, sensor, spec)
        for unit in device.units
        for sensor, spec in unit.sensors.items()
        if sensor_in_file(spec, path)
    ]
    # Longest first: a multiplexed sensor (demultiplexing, the spline onto the time axis, its
    # spike detection) is ten times a plain sensor's work, and submitted in device order the
    # last unit's magnetometer started when the others were done (0.1-0.2 s of a 1-hour
    # card's read on two threads). The results are still taken in device order.
    order = sorted(range(len(jobs)), key=lambda i: jobs[i][2].multiplexed is None)
    with ThreadPoolExecutor(max_workers=max_threads()) as pool:
        futures = {i: pool.submit(_read_sensor, path, table, time, *jobs[i], pool) for i in order}
        results = [futures[i].result() for i in range(len(jobs))]
    if all(r is None for r in results):
        raise ReadError(
            path, f"none of the sensors of device {device.id!r} is in the file (no column matches)"
        )
    all_flags = list(warnings or [])
    sensors: dict[tuple[str, str], SensorArray] = {}
    spikes: dict[tuple[str, str], NDArray[np.bool_]] = {}
    native: dict[tuple[str, str, str], NativeSamples] = {}
    for (unit, sensor, _), result in zip(jobs, results, strict=True):
        if result is None:
            continue
        sensors[(unit, sensor)] = result.array
        all_flags.extend(in_words(f, device) for f in result.flags)
        if result.spikes is not None:
            spikes[(unit, sensor)] = result.spikes
        for axis, samples in result.native.items():
            native[(unit, sensor, axis)] = samples
    return Recording(
        device,
        time,
        sensors,
        metadata if isinstance(metadata, Metadata) else metadata(),
        fs,
        start_time=start_time,
        warnings=all_flags,
        spikes=spikes,
        native=native,
    )

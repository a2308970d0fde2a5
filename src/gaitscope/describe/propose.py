"""A device description proposed from a sniffed sample, to be checked and edited by hand.

>>> from gaitscope.describe.sniff import sniff_file
>>> from gaitscope.describe.propose import propose_device
>>> proposal = propose_device(sniff_file("my_imu.csv"), device_id="my-imu")  # doctest: +SKIP
>>> print(proposal.yaml)            # the YAML, with the hand edits it needs listed on top
>>> proposal.spec                   # the same, validated (a DeviceSpec)

The format comes from the sniffed layout; the time column from the column that looks like
time; units, sensors and axes from the column names (see :mod:`gaitscope.describe.sniff`).
Integer columns are raw ``counts`` (with a calibration model to fit; when accelerometer or
gyroscope values fill the upper half of an unsigned 10–16-bit range, that ``adc_range`` is
suggested as an edit, never written: a range too narrow would refuse good samples); physical
values get their unit
from their size (an accelerometer near 9.8 is m/s², near 1 is g). Columns nothing suggests a
role for become ``aux`` channels of the unit, so the description reads every numeric column.
What cannot be guessed (axis signs, segments, a sample counter's rate) is listed as an edit.
"""

from __future__ import annotations

import itertools
import math
import re
from collections.abc import Iterable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import yaml

from gaitscope.describe._sniff_names import ARBITRARY_UNIT
from gaitscope.describe.sniff import SniffedColumn, SniffResult
from gaitscope.devices._spec import DeviceSpec

#: Body-diagram boxes (x, y, width, height) of the built-in descriptions, by side and segment.
BODY_POSITIONS: dict[tuple[str, str], tuple[float, float, float, float]] = {
    ("right", "shank"): (0.43, 0.79, 0.07, 0.15),
    ("left", "shank"): (0.57, 0.79, 0.07, 0.15),
    ("right", "thigh"): (0.43, 0.59, 0.08, 0.15),
    ("left", "thigh"): (0.57, 0.59, 0.08, 0.15),
    ("right", "foot"): (0.42, 0.95, 0.08, 0.06),
    ("left", "foot"): (0.58, 0.95, 0.08, 0.06),
    ("right", "arm"): (0.30, 0.36, 0.06, 0.17),
    ("left", "arm"): (0.70, 0.36, 0.06, 0.17),
    ("center", "trunk"): (0.50, 0.36, 0.14, 0.18),
    ("center", "head"): (0.50, 0.08, 0.10, 0.08),
}
#: Where a unit whose segment is unknown goes (then shifted right per further unit).
DEFAULT_POSITION = (0.50, 0.40, 0.12, 0.12)
#: Calibrated unit and calibration model for raw counts, per sensor.
COUNT_SENSORS: dict[str, tuple[str, str]] = {
    "acc": ("g", "two_point"),
    "gyr": ("deg/s", "gyro_bias_scale"),
    "mag": ("G", "ellipsoid"),
    "pressure": ("counts", "none"),
    "reference": ("counts", "none"),
    "aux": ("counts", "none"),
}
#: Display unit of a sensor holding physical values.
DISPLAY_UNITS = {"acc": "g", "gyr": "deg/s", "mag": "G"}
#: A unit placeholder for physical values nothing tells the quantity of.
UNKNOWN_UNIT = "unknown"
#: Orientation algorithms proposed for every segment (as generic-csv).
ORIENTATION = ["madgwick", "vqf"]
VECTOR_AXES = ("x", "y", "z")


@dataclass(frozen=True)
class Proposal:
    """A proposed description: validated, as YAML with its notes, and the edits it needs."""

    spec: DeviceSpec
    yaml: str
    edits: tuple[str, ...]


def _magnitude(columns: Iterable[SniffedColumn]) -> float:
    return math.sqrt(sum(c.stats.rms**2 for c in columns if c.stats is not None))


def _largest(columns: Iterable[SniffedColumn]) -> float:
    return max((max(abs(c.stats.min), abs(c.stats.max)) for c in columns if c.stats), default=0)


#: The largest rate (rad/s) a body-worn gyroscope reads (±2000 °/s is 34.9 rad/s).
MAX_RAD_S = 35.0


def _physical_unit(sensor: str, columns: list[SniffedColumn]) -> str:
    """The raw unit physical values are in, from their size (UNKNOWN_UNIT when unclear)."""
    if sensor == "acc":
        m = _magnitude(columns)
        return "m/s^2" if 4 < m < 30 else "g" if 0.3 < m < 3 else UNKNOWN_UNIT
    if sensor == "gyr":
        return "deg/s" if _largest(columns) > 15 else "rad/s"
    if sensor == "mag":
        m = _magnitude(columns)
        return "uT" if 10 < m < 200 else "G" if 0.05 < m < 2 else UNKNOWN_UNIT
    if sensor == "pressure":
        return "N"
    return UNKNOWN_UNIT


def _adc_range(columns: list[SniffedColumn], whole: bool) -> list[int] | None:
    """[0, 2^k - 1] when unsigned counts fill the upper half of a k-bit range (10-16 bits)."""
    stats = [c.stats for c in columns if c.stats is not None]
    if not whole or not stats or min(s.min for s in stats) < 0:
        return None
    top = max(s.max for s in stats)
    for bits in range(10, 17):
        if top <= (1 << bits) - 1:
            return [0, (1 << bits) - 1] if top >= 1 << (bits - 1) else None
    return None


@dataclass
class _Unit:
    side: str
    segment: str | None
    words: tuple[str, ...]
    sensors: dict[str, dict[str, SniffedColumn]]

    @property
    def id(self) -> str:
        parts = [self.side] if self.side != "center" else []
        parts += [self.segment] if self.segment else list(self.words)
        return "_".join(parts) or "imu"

    @property
    def label(self) -> str:
        return "IMU" if self.id == "imu" else self.id.replace("_", " ").title()


def _units(sniff: SniffResult) -> list[_Unit]:
    units: dict[tuple[str, str | None, tuple[str, ...]], _Unit] = {}
    for c in sniff.columns:
        g = c.guess
        if g.role == "time" or c.dtype not in ("int", "float"):
            continue
        key = (g.side or "center", g.segment, g.unit_words)
        unit = units.setdefault(key, _Unit(key[0], key[1], key[2], {}))
        sensor = g.sensor if g.role == "sensor" and g.sensor else "aux"
        axis = g.axis if g.role == "sensor" and g.axis else c.axis_name
        axes = unit.sensors.setdefault(sensor, {})
        if axis in axes:  # the same axis twice: keep the second as an auxiliary channel
            sensor, axis = "aux", c.axis_name
            axes = unit.sensors.setdefault(sensor, {})
        if axis in axes:  # that name taken too (acc_x in m/s^2 and in mg): number it
            axis = next(f"{axis}_{k}" for k in itertools.count(2) if f"{axis}_{k}" not in axes)
        axes[axis] = c
    # a unit without a segment joins the one unit of its side that has one (IMU + insole)
    for key, unit in list(units.items()):
        if unit.segment is None:
            peers = [u for k, u in units.items() if k[0] == key[0] and u.segment and k != key]
            if len(peers) == 1 and not set(peers[0].sensors) & set(unit.sensors):
                peers[0].sensors.update(unit.sensors)
                del units[key]
    return list(units.values())


def _sensor_spec(
    sensor: str, axes: dict[str, SniffedColumn], whole: bool, edits: list[str], where: str
) -> dict[str, Any]:
    columns = list(axes.values())
    if sensor in ("acc", "gyr", "mag"):
        order = sorted(axes, key=lambda a: VECTOR_AXES.index(a) if a in VECTOR_AXES else 9)
        axes = {a: axes[a] for a in order}
    spec: dict[str, Any] = {"axes": {a: {"channel": c.ref} for a, c in axes.items()}}
    stated = {c.guess.unit for c in columns}
    named = stated.pop() if len(stated) == 1 else None
    if stated:  # more than one
        said = ", ".join(f"{c.name}: {c.guess.unit or 'none'}" for c in columns)
        edits.append(f"{where}: the axes' names state different units ({said}); check raw_unit")
    whole_numbers = all(c.dtype == "int" for c in columns)
    if named == "counts" and not whole_numbers:
        edits.append(
            f"{where}: the header says raw counts but the values are not whole numbers; read "
            "as physical values by their size, check raw_unit"
        )
        named = None
    if named == "counts" or (named is None and whole_numbers):
        unit, calibration = COUNT_SENSORS[sensor]
        spec.update(raw_unit="counts", unit=unit, calibration=calibration)
        adc = _adc_range(columns, whole) if sensor in ("acc", "gyr") else None
        if adc is not None:  # only suggested: a range too narrow would refuse good samples
            bits = adc[1].bit_length()
            edits.append(
                f"{where}: the values fit a {bits}-bit converter; if it is one, add "
                f"adc_range: {adc} (saturated samples are then flagged)"
            )
        if calibration != "none":
            edits.append(f"{where}: raw counts; calibrate them ({calibration} model)")
    elif named == ARBITRARY_UNIT:  # a scale nobody states: never guessed from the size
        spec.update(raw_unit=UNKNOWN_UNIT, unit=DISPLAY_UNITS.get(sensor, UNKNOWN_UNIT))
        spec["calibration"] = "none"
        edits.append(
            f"{where}: the header states arbitrary units (a.u., local_flux: no scale, and none "
            "guessed from the values' size); give raw_unit and unit if the scale is known"
        )
    else:
        by_size = _physical_unit(sensor, columns)
        raw = named or by_size
        if named and by_size not in (UNKNOWN_UNIT, named) and sensor in ("acc", "mag"):
            edits.append(
                f"{where}: the names say {named} but the values' size looks like {by_size}; "
                "check raw_unit"
            )
        if named == "rad/s" and _largest(columns) > MAX_RAD_S:
            edits.append(
                f"{where}: the names say rad/s but values reach {_largest(columns):g}, beyond "
                f"any gyroscope's range in rad/s (~{MAX_RAD_S:g}); deg/s? check raw_unit"
            )
        unit = DISPLAY_UNITS.get(sensor, raw)
        spec.update(raw_unit=raw, unit=unit, calibration="none")
        if raw == UNKNOWN_UNIT:
            edits.append(f"{where}: raw_unit and unit unknown; give them (g, m/s^2, N, deg, ...)")
    return spec


def _position(side: str, segment: str | None, spare: list[int]) -> dict[str, float]:
    if segment is not None and (side, segment) in BODY_POSITIONS:
        x, y, w, h = BODY_POSITIONS[(side, segment)]
    else:
        x, y, w, h = DEFAULT_POSITION
        x = min(0.9, x + 0.15 * spare[0])
        spare[0] += 1
    return {"x": x, "y": y, "width": w, "height": h}


def _format(sniff: SniffResult, time: SniffedColumn | None) -> dict[str, Any]:
    time_spec = None
    if time is not None:
        time_spec = time_spec_of(time.ref, time.guess.time_unit or "s", time.guess.wrap)
    return format_spec(sniff, time_spec)


def time_spec_of(ref: int | str, unit: str, wrap: int | None) -> dict[str, Any]:
    """A ``time`` mapping of a format (the wrap only when the counter wraps)."""
    spec: dict[str, Any] = {"column": ref, "unit": unit}
    if wrap:
        spec["wrap"] = wrap
    return spec


def format_spec(sniff: SniffResult, time_spec: dict[str, Any] | None) -> dict[str, Any]:
    """The ``format`` mapping of the sniffed layout, with ``time_spec`` as its time column."""
    if sniff.binary is not None:
        b = sniff.binary
        fmt: dict[str, Any] = {"kind": "binary", "header_bytes": b.header_bytes}
        fmt["frame"] = [f.model_dump() for f in b.frame]
    else:
        assert sniff.text is not None
        t = sniff.text
        fmt = {"kind": "csv", "delimiter": t.delimiter}
        if t.skip_rows:
            fmt["skip_rows"] = t.skip_rows
        if not t.column_names:
            fmt["column_names"] = False
        elif t.header_rows > 1:
            fmt["header_rows"] = t.header_rows
        if t.compression == "gzip" and not sniff.path.lower().endswith(".gz"):
            fmt["compression"] = "gzip"
    if time_spec is not None:
        fmt["time"] = time_spec
    return fmt


def _detection(sniff: SniffResult, used: list[SniffedColumn]) -> dict[str, Any]:
    path = Path(sniff.path)
    detect: dict[str, Any] = {"extensions": [path.suffix.lower()] if path.suffix else []}
    names = [c.name for c in used if c.name]
    if sniff.text is not None and sniff.text.preamble:
        first = re.split(r"[,;\t| ]", sniff.text.preamble[0].strip())[0]
        sep = "" if sniff.text.delimiter == "whitespace" else re.escape(sniff.text.delimiter)
        detect["first_line"] = f"^{re.escape(first)}{sep}"
    if names and sniff.kind == "text":
        detect["header_columns"] = names
    if "first_line" not in detect and "header_columns" not in detect:
        stem = re.match(r"[A-Za-z]*", path.stem)
        detect["file_names"] = [f"{stem.group(0) if stem else ''}*{path.suffix}"]
    detect["priority"] = 3
    return detect


def propose_device(
    sniff: SniffResult,
    *,
    device_id: str,
    name: str | None = None,
    sampling_rate_hz: float | None = None,
) -> Proposal:
    """A description of the sniffed sample's device (validated; YAML with the edits needed).

    Parameters
    ----------
    sniff
        What :func:`~gaitscope.describe.sniff.sniff_file` found.
    device_id
        The new description's id (``[a-z][a-z0-9_-]*``).
    name
        Its human name (default: from the id).
    sampling_rate_hz
        The nominal rate; needed when the time column counts samples or there is none.
    """
    edits: list[str] = []
    time = sniff.column(sniff.time_column) if sniff.time_column else None
    rate = sampling_rate_hz
    if rate is None and sniff.sampling_rate_hz is not None:
        rate = float(f"{sniff.sampling_rate_hz:.6g}")
    if rate is None:
        why = "the time column counts samples" if time is not None else "there is no time column"
        edits.append(f"sampling_rate_hz: give the sampling rate in Hz ({why}; or --rate)")
    units = _units(sniff)
    if not units:
        from gaitscope.exceptions import DeviceError

        raise DeviceError(f"{sniff.path}: no numeric column besides time: nothing to describe")
    spare = [0]
    unit_specs = []
    used = [time] if time is not None else []
    for u in units:
        sensors = {}
        for sensor, axes in u.sensors.items():
            where = f"{u.id} {sensor}"
            sensors[sensor] = _sensor_spec(sensor, axes, sniff.whole_file, edits, where)
            used += list(axes.values())
        segment = u.segment or "body"
        if u.segment is None:
            edits.append(f"{u.id}: segment unknown (shank, thigh, foot, arm, trunk, ...); 'body'")
        unit_specs.append(
            {
                "id": u.id,
                "label": u.label,
                "side": u.side,
                "segment": segment,
                "body": _position(u.side, u.segment, spare),
                "sensors": sensors,
            }
        )
    if any(s in ("acc", "gyr", "mag") for u in units for s in u.sensors):
        edits.append(
            "axis signs: map the sensor's axes onto GaitScope's body axes (X forward, Y right, "
            "Z down) with channels and sign: -1 (docs/conventions.md)"
        )
    data: dict[str, Any] = {
        "id": device_id,
        "name": name or device_id.replace("-", " ").replace("_", " ").title(),
        "title": name or device_id,
        "description": f"Proposed from the columns of {Path(sniff.path).name}.",
        "sampling_rate_hz": rate,
        "format": _format(sniff, time),
        "detect": _detection(sniff, used),
        "orientation_defaults": {s: list(ORIENTATION) for s in {u["segment"] for u in unit_specs}},
        "units": unit_specs,
    }
    if rate is None:
        del data["sampling_rate_hz"]
    spec = DeviceSpec.model_validate(data)
    left_out = [c for c in sniff.columns if c.dtype in ("text", "empty")]
    notes = [f"# Proposed by `gaitscope devices new` from {Path(sniff.path).name}; check it all."]
    if edits:
        notes.append("# Edit by hand:")
        notes += [f"#   - {e}" for e in edits]
    for c in left_out:
        notes.append(f"# Not read: {c.name or f'column {c.position}'} ({c.dtype}).")
    body = yaml.safe_dump(data, sort_keys=False, default_flow_style=None, width=100)
    if rate is None:
        body = body.replace("format:", "sampling_rate_hz: null  # EDIT: Hz\nformat:", 1)
    return Proposal(spec, "\n".join(notes) + "\n" + body, tuple(edits))

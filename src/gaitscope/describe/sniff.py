"""Sniffing a sample file of a new IMU: its layout, its columns and what each one holds.

>>> from gaitscope.describe.sniff import sniff_file
>>> found = sniff_file("my_imu.csv")                                    # doctest: +SKIP
>>> found.text.delimiter, found.text.skip_rows, found.text.header_rows   # doctest: +SKIP
(';', 1, 1)
>>> [(c.name, c.guess.sensor, c.guess.axis) for c in found.columns][:2]  # doctest: +SKIP
[('Time', None, None), ('Ax', 'acc', 'x')]

Text samples (comma, semicolon, tab, ``|`` or whitespace separated, plain or gzip, with or
without column names, with a preamble) are sniffed from their first lines; binary samples
need their frame layout (:func:`parse_frame`: ``"counter:u2,ax:i2,ay:i2,az:i2"``). The
result is a typed model (JSON-ready: the app's device editor receives it through the server)
that :func:`gaitscope.describe.propose.propose_device` turns into a description. Everything
is a guess to be checked: each column's guess says why (``reason``).
"""

from __future__ import annotations

import re
from pathlib import Path
from typing import Literal

import numpy as np
from numpy.typing import NDArray
from pydantic import BaseModel, ConfigDict

from gaitscope._words import counted, word_for
from gaitscope.describe._sniff_columns import (
    SECONDS_PER,
    ColumnStats,
    guess_time,
    stats_of,
    to_numbers,
)
from gaitscope.describe._sniff_header import split_header
from gaitscope.describe._sniff_names import (
    ARBITRARY_UNIT,
    NameGuess,
    guess_from_name,
    name_without_unit,
)
from gaitscope.describe._sniff_text import sniff_shape
from gaitscope.devices._spec import BinaryFormat, CsvFormat, FrameField
from gaitscope.exceptions import DeviceError

#: Bytes of a text sample sniffed (its first lines; decompressed for gzip).
SNIFF_BYTES = 4 << 20
#: Rows shown in the preview.
PREVIEW_ROWS = 10


class _Model(BaseModel):
    model_config = ConfigDict(
        frozen=True, extra="forbid", json_schema_serialization_defaults_required=True
    )


class ColumnGuess(_Model):
    """What a column probably holds (every field None when nothing suggests it)."""

    role: Literal["time", "sensor", "unknown"] = "unknown"
    sensor: str | None = None
    axis: str | None = None
    side: str | None = None
    segment: str | None = None
    unit_words: tuple[str, ...] = ()
    time_unit: Literal["s", "ms", "us", "samples"] | None = None
    wrap: int | None = None
    step: float | None = None
    #: The unit a sensor column's name states (``acc_x [m/s^2]``), when it suits the sensor.
    unit: str | None = None
    reason: str = ""


class SniffedColumn(_Model):
    """One column: where it is, its name, numeric type, statistics and the guess."""

    position: int
    name: str | None
    ref: int | str
    dtype: Literal["int", "float", "text", "empty"]
    n_text: int = 0
    n_empty: int = 0
    stats: ColumnStats | None = None
    guess: ColumnGuess = ColumnGuess()
    #: The name an axis or channel made of this column gets (``acc_x [m/s^2]`` → ``acc_x``;
    #: no name: ``c<position>``), in the proposal and in the app's editor alike.
    axis_name: str = ""


class TextLayout(_Model):
    """How a text sample is laid out (the fields of a ``csv`` format)."""

    delimiter: str
    skip_rows: int
    column_names: bool
    header_rows: int
    compression: Literal["none", "gzip"]
    line_ending: Literal["LF", "CRLF"]
    preamble: list[str]


class BinaryLayout(_Model):
    """How a binary sample is laid out (the fields of a ``binary`` format)."""

    header_bytes: int
    frame: list[FrameField]
    frame_bytes: int
    leftover_bytes: int


class SniffResult(_Model):
    """Everything sniffed from a sample file."""

    path: str
    kind: Literal["text", "binary"]
    text: TextLayout | None = None
    binary: BinaryLayout | None = None
    columns: list[SniffedColumn]
    preview: list[list[str]]
    n_rows: int
    whole_file: bool
    time_column: int | None = None
    sampling_rate_hz: float | None = None
    warnings: list[str] = []

    def column(self, position: int) -> SniffedColumn:
        """The column at 1-based ``position``."""
        return self.columns[position - 1]


def parse_frame(text: str) -> list[FrameField]:
    """A frame layout from ``NAME:TYPE,…`` (types i1 u1 i2 u2 i4 u4 i8 u8 f4 f8).

    A field given as ``TYPE`` alone is named ``c<position>``.
    """
    fields = []
    for k, item in enumerate(i.strip() for i in text.split(",")):
        name, _, kind = item.rpartition(":")
        try:
            fields.append(FrameField(name=name.strip() or f"c{k + 1}", type=kind.strip()))
        except ValueError:
            raise DeviceError(
                f"frame field {item!r}: expected NAME:TYPE with TYPE one of i1, u1, i2, u2, i4, "
                "u4, i8, u8, f4, f8 (little-endian) and NAME a letter then letters, digits, _ . -"
            ) from None
    if not fields:
        raise DeviceError("the frame layout names no field")
    return fields


def _guess(
    name: str | None, values: NDArray[np.float64], position: int, unit_cell: str | None = None
) -> ColumnGuess:
    by_name = guess_from_name(name, unit_cell) if name else NameGuess()
    time_ok = by_name.role == "time" or (by_name.role is None and position == 1)
    timing = guess_time(values, by_name.time_unit) if time_ok else None
    if timing is not None:
        why = f"{by_name.reason}; " if by_name.reason else ""
        return ColumnGuess(
            role="time",
            time_unit=timing.unit,
            wrap=timing.wrap,
            step=timing.step,
            reason=f"{why}{timing.reason}",
        )
    if by_name.role == "sensor":
        unit, why = _sensor_unit(by_name)
        return ColumnGuess(
            role="sensor",
            sensor=by_name.sensor,
            axis=by_name.axis,
            side=by_name.side,
            segment=by_name.segment,
            unit_words=by_name.unit_words,
            unit=unit,
            reason=by_name.reason + why,
        )
    return ColumnGuess(reason="nothing in its name or values says what it holds")


#: The units each sensor's values can be in (``counts``: from a converter, calibrated later).
SENSOR_UNITS: dict[str, tuple[str, ...]] = {
    "acc": ("g", "mg", "m/s^2", "counts"),
    "gyr": ("deg/s", "rad/s", "counts"),
    "mag": ("uT", "G", "counts"),
    "pressure": ("N", "counts"),
    "reference": ("deg", "rad", "counts"),
    "aux": ("counts",),
}


def _sensor_unit(guess: NameGuess) -> tuple[str | None, str]:
    """The unit a sensor column's name states, if it suits the sensor, and a note when not."""
    stated, sensor = guess.stated_unit, guess.sensor or "aux"
    if stated is None:
        return None, ""
    if stated == ARBITRARY_UNIT and sensor in ("acc", "gyr", "mag"):
        return stated, ""
    if sensor == "acc" and stated == "G":  # a capital G on an accelerometer is gravity
        return "g", " (G read as g, gravity)"
    if stated in SENSOR_UNITS.get(sensor, ()):
        return stated, ""
    return None, f"; {stated} is not a unit of {sensor} values: left out"


def axis_name_of(position: int, name: str | None) -> str:
    """An axis or channel name from a column's name: lower case, its unit left out (in
    brackets, or a last word read as one), every other run of characters that are not
    letters or digits one ``_`` (``c<position>`` when the name is empty or starts with a
    digit)."""
    bare = name_without_unit(name) if name else ""
    text = re.sub(r"[^a-z0-9]+", "_", bare.lower()).strip("_")
    return text if text[:1].isalpha() else f"c{text}" if text else f"c{position}"


def _column(
    position: int,
    name: str | None,
    cells_or_values: list[str] | NDArray[np.float64],
    label: str | None = None,
    unit_cell: str | None = None,
) -> SniffedColumn:
    """One sniffed column; ``label`` is its name without the header's unit rows (``name``,
    the reader's, joins them all) and ``unit_cell`` what those rows say (``column_unit``)."""
    if isinstance(cells_or_values, list):
        values, n_text, n_empty = to_numbers(cells_or_values)
    else:
        values, n_text, n_empty = cells_or_values.astype(np.float64), 0, 0
    stats = stats_of(values)
    if stats is None:
        dtype: Literal["int", "float", "text", "empty"] = "text" if n_text else "empty"
    elif n_text:
        dtype = "text"
    else:
        dtype = "int" if stats.integer else "float"
    label = label or name
    guess = (
        _guess(label, values, position, unit_cell)
        if dtype in ("int", "float")
        else ColumnGuess(reason="not numeric: left out")
    )
    return SniffedColumn(
        position=position,
        name=name,
        ref=name if name else position,
        dtype=dtype,
        n_text=n_text,
        n_empty=n_empty,
        stats=stats,
        guess=guess,
        axis_name=axis_name_of(position, label),
    )


def _finish(
    path: Path,
    columns: list[SniffedColumn],
    preview: list[list[str]],
    n_rows: int,
    whole: bool,
    **layout: object,
) -> SniffResult:
    warnings = []
    times = [c for c in columns if c.guess.role == "time"]
    for extra in times[1:]:  # one time column: the first
        i = extra.position - 1
        columns[i] = extra.model_copy(
            update={
                "guess": ColumnGuess(reason=f"a second time-like column ({extra.guess.reason})")
            }
        )
    time_col = times[0] if times else None
    fs = None
    if time_col is not None and time_col.guess.step and time_col.guess.time_unit in SECONDS_PER:
        fs = 1.0 / (time_col.guess.step * SECONDS_PER[time_col.guess.time_unit])
    for c in columns:
        label = c.name or f"column {c.position}"
        if c.stats is not None and c.stats.constant and c.guess.role != "time":
            warnings.append(
                f"{label}: constant ({c.stats.min:g}) in the rows sniffed: a dead channel?"
            )
        if c.dtype == "text" and c.stats is not None:
            verb = word_for(c.n_text, "is not a number", "are not numbers")
            warnings.append(f"{label}: {counted(c.n_text, 'cell')} {verb}")
        if c.n_empty and c.dtype != "empty":
            warnings.append(f"{label}: {counted(c.n_empty, 'empty cell')}")
    return SniffResult(
        path=str(path),
        columns=columns,
        preview=preview,
        n_rows=n_rows,
        whole_file=whole,
        time_column=time_col.position if time_col else None,
        sampling_rate_hz=fs,
        warnings=warnings,
        **layout,
    )


def sniff_text(path: Path) -> SniffResult:
    """Sniff a delimited text sample (plain or gzip)."""
    from gaitscope.readers._text import head_bytes, is_gzip, split_cells

    raw = head_bytes(path, SNIFF_BYTES + 1)
    whole = len(raw) <= SNIFF_BYTES
    text = raw[:SNIFF_BYTES].decode("utf-8-sig", errors="replace")
    lines = text.splitlines()
    if not whole and lines:
        lines = lines[:-1]  # cut mid-line
    crlf = "\r\n" in text[:4096]
    shape = sniff_shape(lines)
    if shape is None:
        raise DeviceError(
            f"{path}: no columns found: expected lines of numbers separated by commas, "
            "semicolons, tabs, | or spaces"
        )
    fmt = CsvFormat(
        delimiter=shape.delimiter,
        skip_rows=shape.skip_rows,
        column_names=shape.header_rows > 0,
        header_rows=max(1, shape.header_rows),
    )
    from gaitscope.readers._text import header_names

    names = header_names(lines, fmt) if shape.header_rows else None
    first = shape.skip_rows
    header = split_header(
        [split_cells(lines[first + k], shape.delimiter) for k in range(shape.header_rows)]
    )
    body = [split_cells(ln, shape.delimiter) for ln in lines[shape.skip_rows + shape.header_rows :]]
    body = [row for row in body if row]
    width = max(len(names or []), shape.n_cells)
    columns = []
    for k in range(width):
        cells = [row[k] if k < len(row) else "" for row in body]
        name = names[k] if names and k < len(names) and names[k] else None
        label = header.labels[k] if k < len(header.labels) else None
        unit_cell = header.units[k] if k < len(header.units) else None
        columns.append(_column(k + 1, name, cells, label, unit_cell))
    layout = TextLayout(
        delimiter=shape.delimiter,
        skip_rows=shape.skip_rows,
        column_names=shape.header_rows > 0,
        header_rows=max(1, shape.header_rows),
        compression="gzip" if is_gzip(path) else "none",
        line_ending="CRLF" if crlf else "LF",
        preamble=lines[: shape.skip_rows],
    )
    preview = lines[shape.skip_rows : shape.skip_rows + shape.header_rows + PREVIEW_ROWS]
    return _finish(
        path,
        columns,
        [split_cells(ln, shape.delimiter) for ln in preview],
        len(body),
        whole,
        kind="text",
        text=layout,
    )


def sniff_binary(path: Path, frame: list[FrameField], header_bytes: int = 0) -> SniffResult:
    """Sniff a binary sample of fixed-size little-endian frames with the given layout."""
    from gaitscope.exceptions import ReadError
    from gaitscope.readers._binary import read_frames

    fmt = BinaryFormat(frame=frame, header_bytes=header_bytes)
    try:
        frames, leftover = read_frames(path, fmt)
    except ReadError as exc:
        raise DeviceError(str(exc)) from None
    columns = []
    for k, f in enumerate(frame):
        values = frames[f.name].astype(np.float64)
        columns.append(_column(k + 1, f.name, values))
    preview = [[f.name for f in frame]] + [
        [f"{frames[f.name][i]}" for f in frame] for i in range(min(PREVIEW_ROWS, frames.shape[0]))
    ]
    layout = BinaryLayout(
        header_bytes=header_bytes, frame=frame, frame_bytes=fmt.frame_bytes, leftover_bytes=leftover
    )
    result = _finish(
        path, columns, preview, int(frames.shape[0]), True, kind="binary", binary=layout
    )
    if leftover:
        note = f"the file ends {leftover} bytes into a frame: is the frame layout right?"
        result = result.model_copy(update={"warnings": [*result.warnings, note]})
    return result


def sniff_file(
    path: str | Path, *, frame: list[FrameField] | str | None = None, header_bytes: int = 0
) -> SniffResult:
    """Sniff a sample: text unless ``frame`` (a binary frame layout) is given.

    Raises :class:`~gaitscope.exceptions.DeviceError` naming the file for an empty file, a
    binary file without a frame layout, or text in which no columns are found.
    """
    path = Path(path)
    if not path.is_file():
        raise DeviceError(f"{path}: no such sample file")
    if path.stat().st_size == 0:
        raise DeviceError(f"{path}: the sample file is empty")
    if frame is not None:
        fields = parse_frame(frame) if isinstance(frame, str) else list(frame)
        return sniff_binary(path, fields, header_bytes)
    from gaitscope.readers._text import head_bytes

    if b"\0" in head_bytes(path, 1 << 16):
        raise DeviceError(
            f"{path}: a binary file; give its frame layout (--frame NAME:TYPE,..., e.g. "
            "counter:u2,ax:i2,ay:i2,az:i2) and the bytes before the first frame (--header-bytes)"
        )
    return sniff_text(path)


__all__ = [
    "BinaryLayout",
    "ColumnGuess",
    "ColumnStats",
    "SniffResult",
    "SniffedColumn",
    "TextLayout",
    "parse_frame",
    "sniff_binary",
    "sniff_file",
    "sniff_text",
]

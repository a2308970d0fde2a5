"""Delimited text recordings read through a device description (ECnsole, Wagyromag, any CSV).

Everything format-specific (delimiter, lines to skip, column names, the time column and its
counter) comes from the description's ``format`` section, so a new CSV device needs no code.
"""

from __future__ import annotations

import io
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from gaitscope.devices import CsvFormat, DeviceSpec
from gaitscope.exceptions import ReadError
from gaitscope.readers._assemble import ChannelTable, assemble
from gaitscope.readers._hashing import start_sha256
from gaitscope.readers._time import resolve_time
from gaitscope.recording import Metadata, QualityFlag, Recording


def read_text(path: Path) -> str:
    """The file's text; errors for empty or binary files."""
    data = path.read_bytes()
    if not data.strip():
        raise ReadError(path, "the file is empty")
    if b"\0" in data[:65536]:
        raise ReadError(path, "a binary file, not delimited text")
    try:
        return data.decode("utf-8-sig")
    except UnicodeDecodeError:
        return data.decode("latin-1")


def _split(line: str, delimiter: str) -> list[str]:
    cells = [c.strip() for c in line.rstrip("\r\n").split(delimiter)]
    while cells and cells[-1] == "":
        cells.pop()
    return cells


def _locate_bad_cell(
    path: Path, lines: list[str], first_line: int, fmt: CsvFormat, names: list[str]
) -> None:
    for k, line in enumerate(lines):
        if not line.strip():
            continue
        cells = _split(line, fmt.delimiter)
        where = f"line {first_line + k}"
        if len(cells) != len(names):
            raise ReadError(path, f"expected {len(names)} cells, found {len(cells)}", where)
        for name, cell in zip(names, cells, strict=True):
            try:
                float(cell)
            except ValueError:
                raise ReadError(
                    path,
                    f"column {name!r}: {cell!r} is not a number; expected numeric cells",
                    where,
                ) from None


def parse_table(
    path: Path, text: str, fmt: CsvFormat
) -> tuple[list[str], NDArray[np.float64], int]:
    """Column names, (N, k) values and the file line number of the first data row."""
    lines = text.splitlines()
    pos = fmt.skip_rows
    if fmt.column_names:
        if pos >= len(lines):
            raise ReadError(path, "no column-name line: the file is shorter than its header")
        names = _split(lines[pos], fmt.delimiter)
        pos += 1
    else:
        first = next((ln for ln in lines[pos:] if ln.strip()), "")
        names = [str(i + 1) for i in range(len(_split(first, fmt.delimiter)))]
    body = [ln for ln in lines[pos:]]
    while body and not body[-1].strip():
        body.pop()
    if not body:
        raise ReadError(path, "no data rows after the header")
    try:
        values = np.loadtxt(
            io.StringIO("\n".join(body)),
            delimiter=fmt.delimiter,
            usecols=range(len(names)),
            dtype=np.float64,
            ndmin=2,
        )
    except ValueError:
        _locate_bad_cell(path, body, pos + 1, fmt, names)
        raise ReadError(path, "the data rows could not be parsed as numbers") from None
    if values.shape[1] != len(names):
        _locate_bad_cell(path, body, pos + 1, fmt, names)
    if not np.all(np.isfinite(values)):
        r, c = np.argwhere(~np.isfinite(values))[0]
        raise ReadError(
            path, f"column {names[c]!r} holds a non-finite value", f"line {pos + 1 + r}"
        )
    return names, values, pos + 1


def _as_counts(values: NDArray[np.float64]) -> NDArray[np.number]:
    if np.all(values == np.round(values)) and np.all(np.abs(values) < 2**31):
        return values.astype(np.int32)
    return values


def read_csv(path: Path, device: DeviceSpec) -> Recording:
    """Read a delimited text recording following ``device``."""
    fmt = device.format
    assert isinstance(fmt, CsvFormat)
    digest = start_sha256(path)
    text = read_text(path)
    names, values, first_line = parse_table(path, text, fmt)
    flags: list[QualityFlag] = []
    if fmt.time is not None:
        t_col = ChannelTable(columns=list(values.T), names=names).find(fmt.time.column)
        if t_col is None:
            raise ReadError(
                path,
                f"time column {fmt.time.column!r} is not in the file (columns: {', '.join(names)})",
            )
        t_index = (
            names.index(fmt.time.column)
            if isinstance(fmt.time.column, str)
            else fmt.time.column - 1
        )
        others = np.delete(values, t_index, axis=1)
        resolved = resolve_time(
            path,
            np.asarray(t_col, dtype=np.float64),
            fmt.time,
            others,
            first_line,
            device.sampling_rate_hz,
            fmt.max_gap_s,
        )
        values = values[resolved.keep]
        time, fs = resolved.time, resolved.fs
        flags.extend(resolved.flags)
    else:
        if device.sampling_rate_hz is None:
            raise ReadError(
                path, f"device {device.id!r} gives neither a time column nor a sampling rate"
            )
        fs = device.sampling_rate_hz
        time = np.arange(values.shape[0]) / fs
    metadata = Metadata(
        source=path,
        sha256=digest.result(),
        format="csv",
        header={"columns": names, "first_data_line": first_line},
    )
    table = ChannelTable(columns=[_as_counts(c) for c in values.T], names=names)
    return assemble(path, device, table, time, fs, metadata, warnings=flags)

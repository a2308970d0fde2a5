"""Delimited text recordings read through a device description (ECnsole, Wagyromag, any CSV).

Everything format-specific (delimiter, lines to skip, header rows, compression, the time
column and its counter) comes from the description's ``format`` section, so a new text device
needs no code. Only the columns the description uses are parsed.
"""

from __future__ import annotations

from concurrent.futures import Future
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from gaitscope.devices import CsvFormat, DeviceSpec
from gaitscope.readers._assemble import ChannelTable, assemble
from gaitscope.readers._hashing import start_sha256
from gaitscope.readers._refs import used_channels
from gaitscope.readers._start_time import sidecar_start_time
from gaitscope.readers._text import parse_table, read_text
from gaitscope.readers._timeline import timeline
from gaitscope.recording import Metadata, QualityFlag, Recording


def _as_counts(values: NDArray[np.float64]) -> NDArray[np.number]:
    if np.all(values == np.round(values)) and np.all(np.abs(values) < 2**31):
        return values.astype(np.int32)
    return values


def read_csv(path: Path, device: DeviceSpec, *, sha256: Future[str] | None = None) -> Recording:
    """Read a delimited text recording following ``device``."""
    fmt = device.format
    assert isinstance(fmt, CsvFormat)
    digest = sha256 if sha256 is not None else start_sha256(path)
    refs = used_channels(device, path)
    parsed = parse_table(path, read_text(path, fmt), fmt, refs)
    table = ChannelTable(
        columns=list(parsed.values.T), names=parsed.names, positions=parsed.positions
    )
    line = timeline(path, device, fmt.time, fmt.max_gap_s, table, parsed.first_line)
    values = parsed.values[line.keep]
    metadata = Metadata(
        source=path,
        sha256=digest.result(),
        format="csv",
        header={"columns": parsed.names, "first_data_line": parsed.first_line},
    )
    table = ChannelTable(
        columns=[_as_counts(c) for c in values.T], names=parsed.names, positions=parsed.positions
    )
    start = sidecar_start_time(path, fmt.start_time)
    flags = list(line.flags)
    if parsed.truncated is not None:
        number, cells, before = parsed.truncated
        flags.insert(
            0,
            QualityFlag(
                kind="truncated",
                message=(
                    f"the file ends inside line {number} ({cells} of its {before} cells, no line "
                    f"end: cut off while being written?): that line was dropped and the "
                    f"{parsed.values.shape[0]} complete rows before it were read"
                ),
                count=1,
            ),
        )
    return assemble(
        path, device, table, line.time, line.fs, metadata, start_time=start, warnings=flags
    )

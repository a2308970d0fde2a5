"""Binary recordings of fixed-size little-endian frames (``format: {kind: binary}``).

The description lists the frame's fields in order (name and type: ``i2``, ``u4``, ``f4`` …)
and the bytes before the first frame; every frame is one sample. The fields become the
columns of a table that the usual time resolution and device map take from there, so a new
binary logger needs a YAML file and no code. A file ending inside a frame keeps its complete
frames and says how many bytes were left over.
"""

from __future__ import annotations

from concurrent.futures import Future
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from gaitscope.devices import BinaryFormat, DeviceSpec
from gaitscope.exceptions import ReadError
from gaitscope.readers._assemble import ChannelTable, assemble
from gaitscope.readers._hashing import start_sha256
from gaitscope.readers._refs import used_channels
from gaitscope.readers._timeline import timeline
from gaitscope.recording import Metadata, QualityFlag, Recording


def frame_dtype(fmt: BinaryFormat) -> np.dtype:
    """The numpy structured type of one frame (little-endian, packed)."""
    return np.dtype([(f.name, "<" + f.type) for f in fmt.frame])


def read_frames(path: Path, fmt: BinaryFormat) -> tuple[NDArray[np.void], int]:
    """The file's complete frames and the number of bytes after the last one."""
    size = path.stat().st_size
    body = size - fmt.header_bytes
    if body < fmt.frame_bytes:
        raise ReadError(
            path,
            f"{size} bytes: shorter than {fmt.header_bytes} header bytes and one "
            f"{fmt.frame_bytes}-byte frame",
        )
    n = body // fmt.frame_bytes
    frames = np.fromfile(path, dtype=frame_dtype(fmt), count=n, offset=fmt.header_bytes)
    return frames, body - n * fmt.frame_bytes


def _column(frames: NDArray[np.void], name: str) -> NDArray[np.number]:
    values = frames[name]
    if values.dtype.kind == "f":
        return values.astype(np.float64)
    if values.dtype.kind == "u" and values.dtype.itemsize == 8:
        return values.astype(np.float64)  # beyond int64: kept as doubles
    return values.astype(np.int64)


def read_binary(path: Path, device: DeviceSpec, *, sha256: Future[str] | None = None) -> Recording:
    """Read a binary frame recording following ``device``."""
    fmt = device.format
    assert isinstance(fmt, BinaryFormat)
    digest = sha256 if sha256 is not None else start_sha256(path)
    frames, leftover = read_frames(path, fmt)
    names = [f.name for f in fmt.frame]
    wanted = used_channels(device, path)
    used = [n for i, n in enumerate(names) if n in wanted or (i + 1) in wanted]
    positions = [names.index(n) + 1 for n in used]
    columns = [_column(frames, n) for n in used]
    table = ChannelTable(columns=columns, names=used, positions=positions)
    line = timeline(path, device, fmt.time, fmt.max_gap_s, table, 1)
    flags = list(line.flags)
    if leftover:
        flags.append(
            QualityFlag(
                kind="truncated",
                message=(
                    f"the file ends {leftover} bytes into a {fmt.frame_bytes}-byte frame: read "
                    f"the {frames.shape[0]} complete frames"
                ),
                count=1,
            )
        )
    metadata = Metadata(
        source=path,
        sha256=digest.result(),
        format="binary",
        header={"frame": [f.model_dump() for f in fmt.frame], "frames": int(frames.shape[0])},
    )
    kept = ChannelTable(columns=[c[line.keep] for c in columns], names=used, positions=positions)
    return assemble(path, device, kept, line.time, line.fs, metadata, warnings=flags)

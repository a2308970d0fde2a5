"""The binary form of plot data: a small JSON header, then Float64 times, Float32 values and
Uint32 sample indices (little endian).

Layout of the response body::

    uint32   header length H (bytes, the JSON text padded with spaces to a multiple of 8)
    uint32   0 (reserved, keeps the arrays 8-byte aligned)
    H bytes  JSON header: {"n": n, "signals": [{"id", "name", "unit", "group"}...], ...}
    n × float64            time in seconds
    k × n × float32        values of the k signals, in header order (NaN where undefined)
    n × uint32             index of each point in the recording (for clicking a sample)
"""

from __future__ import annotations

import json
from collections.abc import Sequence
from typing import Any

import numpy as np
from numpy.typing import NDArray

#: Media type of the binary plot data.
MEDIA_TYPE = "application/x-gaitscope-series"


def encode_series(
    time: NDArray[np.float64],
    values: Sequence[NDArray[Any]],
    indices: NDArray[np.int64],
    header: dict[str, Any],
) -> bytes:
    """Pack the points ``indices`` of ``values`` (on the axis ``time``) with ``header``."""
    n = int(indices.shape[0])
    meta = json.dumps({**header, "n": n}, separators=(",", ":"), allow_nan=False).encode()
    meta += b" " * (-len(meta) % 8)
    parts = [
        np.array([len(meta), 0], dtype="<u4").tobytes(),
        meta,
        np.ascontiguousarray(time[indices], dtype="<f8").tobytes(),
    ]
    for v in values:
        parts.append(np.ascontiguousarray(np.asarray(v)[indices], dtype="<f4").tobytes())
    parts.append(np.ascontiguousarray(indices, dtype="<u4").tobytes())
    return b"".join(parts)


def decode_series(body: bytes) -> tuple[dict[str, Any], NDArray[np.float64], list[NDArray[Any]]]:
    """Unpack :func:`encode_series` output: header, times and values (for tests and tools)."""
    length = int(np.frombuffer(body, dtype="<u4", count=1)[0])
    header = json.loads(body[8 : 8 + length].decode())
    n = int(header["n"])
    offset = 8 + length
    time = np.frombuffer(body, dtype="<f8", count=n, offset=offset)
    offset += 8 * n
    values = []
    for _ in header["signals"]:
        values.append(np.frombuffer(body, dtype="<f4", count=n, offset=offset))
        offset += 4 * n
    index = np.frombuffer(body, dtype="<u4", count=n, offset=offset)
    header["index"] = index
    return header, time, values

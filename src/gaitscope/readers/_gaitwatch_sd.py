"""Raw GaitWatch microSD card images: 512-byte blocks, one header block per recording.

Data blocks ``firstBlock+1 … lastBlock`` hold 256 little-endian int16 values each;
concatenated, the first ``NSamples`` values are the recording, sample-major (value
``s·NChannels + c`` is channel ``c`` of sample ``s``). A card may hold several recordings;
each header block stores its own block number in ``firstBlock``, which is how headers are
found.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from gaitscope.exceptions import ReadError
from gaitscope.readers._gaitwatch_header import (
    BLOCK_SIZE,
    SAMPLING_RATES_HZ,
    VALUES_PER_BLOCK,
    GaitWatchHeader,
)
from gaitscope.recording import QualityFlag

#: Leading bytes of a block that the header test reads (NChannels at 3 … SampFreq at 46-47).
_TESTED_BYTES = 48


def _field(head: NDArray[np.uint8], at: int, dtype: str) -> NDArray[np.unsignedinteger]:
    """The little-endian unsigned field at byte ``at`` of every row of ``head``."""
    size = np.dtype(dtype).itemsize
    return np.ascontiguousarray(head[:, at : at + size]).view(dtype)[:, 0]


def find_header_blocks(blocks: NDArray[np.uint8]) -> list[int]:
    """Indices of blocks that are self-consistent GaitWatch headers, not inside other data.

    The fields are read from one contiguous copy of every block's first 48 bytes (3 MB for a
    1-hour card): one pass over the card image, not one strided pass per byte read (twice per
    read: the device's detection and the reader)."""
    n = blocks.shape[0]
    if n == 0:
        return []
    head = np.ascontiguousarray(blocks[:, :_TESTED_BYTES])
    first = _field(head, 22, "<u4")
    last = _field(head, 26, "<u4")
    n_ch = head[:, 3]
    ok = (
        (first == np.arange(n))
        & (last > first)
        & (n_ch >= 1)
        & (n_ch <= 64)
        & np.isin(_field(head, 46, "<u2"), SAMPLING_RATES_HZ)
        & (_field(head, 18, "<u4") > 0)
    )
    found: list[int] = []
    covered_until = -1
    for b in np.flatnonzero(ok):
        if b <= covered_until:
            continue
        found.append(int(b))
        covered_until = int(last[b])
    return found


def _map_blocks(path: Path) -> tuple[NDArray[np.uint8], int]:
    size = path.stat().st_size
    if size == 0:
        raise ReadError(path, "the file is empty")
    n_full = size // BLOCK_SIZE
    data = np.memmap(path, dtype=np.uint8, mode="r")
    return np.asarray(data[: n_full * BLOCK_SIZE]).reshape(n_full, BLOCK_SIZE), size


def list_sd_recordings(path: str | Path) -> list[GaitWatchHeader]:
    """Headers of every recording on a card image, in card order."""
    path = Path(path)
    blocks, _ = _map_blocks(path)
    return [GaitWatchHeader.unpack(bytes(blocks[b])) for b in find_header_blocks(blocks)]


def read_sd_values(
    path: Path, index: int = 0
) -> tuple[GaitWatchHeader, NDArray[np.int16], list[QualityFlag], int]:
    """Header, (N, NChannels) int16 samples, warnings and the number of recordings on the card."""
    blocks, size = _map_blocks(path)
    headers = find_header_blocks(blocks)
    if not headers:
        raise ReadError(
            path,
            "no GaitWatch header block found: expected 512-byte blocks with a header whose "
            "firstBlock field equals its own block number (is this a GaitWatch card image?)",
        )
    if not 0 <= index < len(headers):
        raise ReadError(
            path,
            f"recording {index} requested but the card holds {len(headers)}, numbered from 0 "
            + (f"(0 to {len(headers) - 1})" if len(headers) > 1 else "(its one is 0)"),
        )
    hb = headers[index]
    where = f"header block {hb}, byte offset {hb * BLOCK_SIZE}"
    header = GaitWatchHeader.unpack(bytes(blocks[hb]))
    header.validate(path, where)
    n_data_blocks = header.last_block - header.first_block
    if header.n_values > n_data_blocks * VALUES_PER_BLOCK:
        raise ReadError(
            path,
            f"header inconsistent with the data: NSamples {header.n_values} values do not fit in "
            f"blocks {header.first_block + 1}-{header.last_block} "
            f"({n_data_blocks * VALUES_PER_BLOCK} values)",
            where,
        )
    warnings: list[QualityFlag] = []
    start = (header.first_block + 1) * BLOCK_SIZE
    wanted_end = start + 2 * header.n_values
    n_blocks_image = size // BLOCK_SIZE
    if header.last_block >= n_blocks_image and size % BLOCK_SIZE == 0:
        raise ReadError(
            path,
            f"header inconsistent with the data: lastBlock {header.last_block} is beyond the end "
            f"of the image ({n_blocks_image} blocks of {BLOCK_SIZE} bytes)",
            where,
        )
    raw = np.memmap(path, dtype=np.uint8, mode="r")
    available_end = min(wanted_end, size)
    n_values = (available_end - start) // 2
    n_samples = n_values // header.n_channels
    if available_end < wanted_end:
        warnings.append(
            QualityFlag(
                kind="truncated",
                message=(
                    f"the image ends at byte {size}, inside block {size // BLOCK_SIZE} of this "
                    f"recording (last block incomplete): read the {n_samples} complete samples of "
                    f"{header.n_samples}"
                ),
                count=header.n_samples - n_samples,
            )
        )
    values = np.frombuffer(
        raw[start : start + 2 * n_samples * header.n_channels], dtype="<i2"
    ).reshape(n_samples, header.n_channels)
    return header, values, warnings, len(headers)

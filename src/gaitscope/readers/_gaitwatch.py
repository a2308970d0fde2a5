"""Reading GaitWatch recordings (``.mat`` from the download tool, or raw microSD images)."""

from __future__ import annotations

from concurrent.futures import Future
from pathlib import Path

import numpy as np

from gaitscope.devices import DeviceSpec, GaitWatchFormat
from gaitscope.exceptions import ReadError
from gaitscope.readers._assemble import ChannelTable, assemble
from gaitscope.readers._gaitwatch_header import GaitWatchHeader
from gaitscope.readers._gaitwatch_mat import read_mat_values
from gaitscope.readers._gaitwatch_sd import read_sd_values
from gaitscope.readers._hashing import start_sha256
from gaitscope.readers._recording_index import refuse_recording_index
from gaitscope.recording import Metadata, QualityFlag, Recording


def is_mat_file(head: bytes) -> bool:
    """Whether the first bytes of a file are a MATLAB v5 or v7.3 header."""
    return head.startswith((b"MATLAB 5.0", b"MATLAB 7.3"))


def read_gaitwatch(
    path: Path, device: DeviceSpec, recording_index: int = 0, *, sha256: Future[str] | None = None
) -> Recording:
    """Read a GaitWatch ``.mat`` file or card image following ``device``'s channel map
    (``sha256``: the file's hash, already started; else started here)."""
    fmt = device.format
    assert isinstance(fmt, GaitWatchFormat)
    with open(path, "rb") as f:
        head = f.read(128)
    if not head:
        raise ReadError(path, "the file is empty")
    digest = sha256 if sha256 is not None else start_sha256(path)
    n_on_card = 1
    if is_mat_file(head):
        refuse_recording_index(path, recording_index, "a GaitWatch .mat file")
        header, values, warnings = read_mat_values(path)
        kind = "gaitwatch-mat"
    else:
        header, values, warnings, n_on_card = read_sd_values(path, recording_index)
        kind = "gaitwatch-sd"
    if header.n_channels != fmt.n_channels:
        raise ReadError(
            path,
            f"the file has {header.n_channels} channels but device {device.id!r} expects "
            f"{fmt.n_channels}; choose the matching device description",
        )
    if values.shape[0] == 0:
        raise ReadError(path, "the recording holds no complete sample")
    fs = float(header.samp_freq)
    time = np.arange(values.shape[0], dtype=np.float64) / fs
    header_dict = header.to_dict()
    header_dict["recordings_on_card"] = n_on_card
    header_dict["recording_index"] = recording_index

    def metadata() -> Metadata:  # once the sensors are read: the hash runs beside them
        return Metadata(
            source=path,
            sha256=digest.result(),
            format=kind,
            file_id=header.file_number,
            prefix=header.prefix or None,
            header=header_dict,
        )

    table = ChannelTable(columns=[values[:, c] for c in range(values.shape[1])], matrix=values)
    return assemble(
        path,
        device,
        table,
        time,
        fs,
        metadata,
        start_time=header.start_time,
        warnings=list[QualityFlag](warnings),
    )


__all__ = ["GaitWatchHeader", "is_mat_file", "read_gaitwatch"]

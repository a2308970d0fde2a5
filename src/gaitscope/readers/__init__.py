"""Readers: turn files into :class:`~gaitscope.recording.Recording` objects.

``read(path)`` recognises the device from the content; pass ``device`` (a built-in id, a YAML
path or a :class:`~gaitscope.devices.DeviceSpec`) to skip detection.
"""

from __future__ import annotations

from pathlib import Path

from gaitscope.devices import DeviceSpec, load_device
from gaitscope.exceptions import ReadError
from gaitscope.readers._binary import read_binary
from gaitscope.readers._csv import read_csv
from gaitscope.readers._detect import detect_device, looks_like_recording
from gaitscope.readers._gaitwatch import read_gaitwatch
from gaitscope.readers._gaitwatch_header import GaitWatchHeader
from gaitscope.readers._gaitwatch_sd import list_sd_recordings
from gaitscope.readers._hashing import file_stamp, known_sha256, sha256_file, start_sha256
from gaitscope.readers._mat import read_mat
from gaitscope.readers._recording_index import refuse_recording_index
from gaitscope.recording import Recording


def read(
    path: str | Path, device: str | Path | DeviceSpec | None = None, *, recording: int = 0
) -> Recording:
    """Read a recording.

    Parameters
    ----------
    path
        The file (GaitWatch ``.mat`` or card image, ECnsole / Wagyromag / any delimited text,
        MATLAB arrays or binary frames of any layout a device description gives).
    device
        Device id, YAML description path or spec; detected from the content when None.
    recording
        Which recording of a card image holding several (0-based). Other files hold one
        recording: any other value than 0 is refused for them.

    Raises
    ------
    ReadError
        With a message naming the file, the location and what was expected.
    """
    path = Path(path)
    if not path.exists():
        raise ReadError(path, "no such file")
    if path.is_dir():
        raise ReadError(path, "is a directory, not a recording")
    # The file's hash (its provenance) is read on a thread of its own from the start: it
    # overlaps the device's detection too, not only the reader's parsing.
    sha256 = start_sha256(path)
    spec = detect_device(path) if device is None else load_device(device)
    if spec.format.kind == "gaitwatch":
        return read_gaitwatch(path, spec, recording, sha256=sha256)
    refuse_recording_index(path, recording, f"a {spec.name} file")
    if spec.format.kind == "mat":
        return read_mat(path, spec, sha256=sha256)
    if spec.format.kind == "binary":
        return read_binary(path, spec, sha256=sha256)
    return read_csv(path, spec, sha256=sha256)


__all__ = [
    "GaitWatchHeader",
    "ReadError",
    "detect_device",
    "file_stamp",
    "known_sha256",
    "list_sd_recordings",
    "looks_like_recording",
    "read",
    "sha256_file",
]

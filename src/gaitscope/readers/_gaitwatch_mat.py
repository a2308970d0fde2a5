"""GaitWatch ``.mat`` files written by the lab's download tool (MATLAB v5 and v7.3).

Variables: ``data`` (int16, N x NChannels) and the struct ``FileHeader`` with the card
header's fields (see :mod:`gaitscope.readers._gaitwatch_header`).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from gaitscope.exceptions import ReadError
from gaitscope.readers._gaitwatch_header import GaitWatchHeader
from gaitscope.recording import QualityFlag

HEADER_FIELDS = (
    "length",
    "version",
    "NChannels",
    "time_begin",
    "time_end",
    "NSamples",
    "firstBlock",
    "lastBlock",
    "FileNumber",
    "Fileprefix",
    "TrigInt",
    "TrigDur",
    "SampFreq",
    "RecMode",
    "Mag_set",
    "ACC_set",
    "IMU_set",
    "ChannelNames",
)
_REQUIRED = ("NChannels", "NSamples", "SampFreq")


def _text(value: Any) -> str:
    arr = np.asarray(value)
    if arr.dtype.kind in "US":
        return "".join(str(x) for x in arr.ravel()).strip("\0 ")
    if arr.dtype.kind in "iuf" and arr.size:
        return "".join(chr(int(c)) for c in arr.ravel() if int(c) > 0).strip()
    return ""


def _names(value: Any, n_channels: int) -> tuple[str, ...]:
    arr = np.asarray(value)
    if arr.dtype.kind in "iuf" and arr.ndim == 2:  # v7.3 char matrix: one row per channel
        rows = arr if arr.shape[0] == n_channels or arr.shape[1] != n_channels else arr.T
        arr = np.array(["".join(chr(int(c)) for c in row if c) for row in rows])
    if arr.dtype.kind == "O":
        return tuple(_text(v) for v in arr.ravel())
    if arr.dtype.kind in "US":
        if arr.ndim == 0:
            flat = str(arr)
            return tuple(flat[i * 10 : (i + 1) * 10].strip("\0 ") for i in range(n_channels))
        return tuple(str(v).strip("\0 ") for v in arr.ravel())
    return ()


def _ints(value: Any, n: int) -> tuple[int, ...]:
    arr = np.asarray(value).ravel()
    vals = tuple(int(v) for v in arr[:n])
    return vals + (0,) * (n - len(vals))


def header_from_fields(path: Path, fields: dict[str, Any]) -> GaitWatchHeader:
    """Build a header from the ``FileHeader`` struct's fields (names as the tool wrote them)."""
    missing = [f for f in _REQUIRED if f not in fields]
    if missing:
        raise ReadError(path, f"FileHeader lacks field(s) {', '.join(missing)}")

    def num(name: str) -> int:
        return int(np.asarray(fields.get(name, 0)).ravel()[0]) if name in fields else 0

    n_channels = num("NChannels")
    return GaitWatchHeader(
        length=num("length"),
        version=num("version"),
        n_channels=n_channels,
        time_begin=_ints(fields.get("time_begin", ()), 7),
        time_end=_ints(fields.get("time_end", ()), 7),
        n_values=num("NSamples"),
        first_block=num("firstBlock"),
        last_block=num("lastBlock"),
        file_number=num("FileNumber"),
        prefix=_text(fields.get("Fileprefix", "")),
        trig_int=num("TrigInt"),
        trig_dur=num("TrigDur"),
        samp_freq=num("SampFreq"),
        rec_mode=num("RecMode"),
        mag_set=_ints(fields.get("Mag_set", ()), 4),
        acc_set=_ints(fields.get("ACC_set", ()), 4),
        imu_set=_ints(fields.get("IMU_set", ()), 4),
        channel_names=_names(fields.get("ChannelNames", ()), n_channels),
    )


def _load_v5(path: Path) -> tuple[dict[str, Any], NDArray[Any]]:
    from scipy.io import loadmat

    try:
        mat = loadmat(path, squeeze_me=False, struct_as_record=True)
    except Exception as exc:
        raise ReadError(path, f"not a readable MATLAB file ({exc})") from None
    if "data" not in mat or "FileHeader" not in mat:
        raise ReadError(
            path, "a GaitWatch .mat file must hold the variables 'data' and 'FileHeader'"
        )
    fh = mat["FileHeader"]
    if fh.dtype.names is None:
        raise ReadError(path, "'FileHeader' is not a struct")
    fields = {name: fh[name].ravel()[0] for name in fh.dtype.names}
    return fields, np.asarray(mat["data"])


def _load_v73(path: Path) -> tuple[dict[str, Any], NDArray[Any]]:
    import h5py

    with h5py.File(path, "r") as f:
        if "data" not in f or "FileHeader" not in f:
            raise ReadError(
                path, "a GaitWatch .mat file must hold the variables 'data' and 'FileHeader'"
            )
        data = np.asarray(f["data"][()]).T
        group = f["FileHeader"]
        fields = {name: np.asarray(group[name][()]).T for name in group}
    return fields, data


def read_mat_values(path: Path) -> tuple[GaitWatchHeader, NDArray[np.int16], list[QualityFlag]]:
    """Header, (N, NChannels) int16 samples and warnings of a GaitWatch ``.mat`` file."""
    with open(path, "rb") as f:
        head = f.read(128)
    if not head:
        raise ReadError(path, "the file is empty")
    if head.startswith(b"MATLAB 7.3") or head[:8] == b"\x89HDF\r\n\x1a\n":
        fields, data = _load_v73(path)
    elif head.startswith(b"MATLAB 5.0"):
        fields, data = _load_v5(path)
    else:
        raise ReadError(path, "not a MATLAB v5 or v7.3 file (the first bytes say neither)")
    header = header_from_fields(path, fields)
    header.validate(path, "FileHeader")
    if data.ndim != 2 or header.n_channels not in data.shape:
        raise ReadError(
            path,
            f"'data' has shape {data.shape}; expected N x {header.n_channels} (NChannels)",
        )
    if data.shape[1] != header.n_channels:
        data = data.T
    if data.dtype.kind not in "iuf" or (data.dtype.kind == "f" and not np.all(np.isfinite(data))):
        raise ReadError(path, f"'data' holds {data.dtype} values; expected int16 samples")
    warnings: list[QualityFlag] = []
    if data.shape[0] != header.n_samples:
        warnings.append(
            QualityFlag(
                kind="truncated",
                message=(
                    f"FileHeader.NSamples announces {header.n_samples} samples per channel but "
                    f"'data' holds {data.shape[0]}; the samples present were read"
                ),
                count=abs(header.n_samples - data.shape[0]),
            )
        )
    return header, np.ascontiguousarray(data, dtype=np.int16), warnings

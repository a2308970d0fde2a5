"""GaitWatch ``.mat`` files written by the lab's download tool (MATLAB v5 and v7.3).

Variables: ``data`` (int16, N x NChannels) and the struct ``FileHeader`` with the card
header's fields (see :mod:`gaitscope.readers._gaitwatch_header`). Every field is checked
before use: the three the reader needs (``NChannels``, ``NSamples``, ``SampFreq``) must be
integers in their range or the file is refused naming the field; the informative ones are
replaced by 0 / empty with a warning naming the field when they are not what the format
allows. Samples that int16 cannot hold are set to NaN with a warning (never cast).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from gaitscope.exceptions import ReadError
from gaitscope.readers._gaitwatch_header import GaitWatchHeader
from gaitscope.readers._mat_arrays import load_mat
from gaitscope.readers._values import int16_samples
from gaitscope.recording import QualityFlag

#: Field name -> (lowest, highest) integer value, the card header's widths (u8, u16, u32).
_U8, _U16, _U32 = (0, 0xFF), (0, 0xFFFF), (0, 0xFFFFFFFF)
NUMBER_FIELDS: dict[str, tuple[int, int]] = {
    "length": _U16,
    "version": _U8,
    "NChannels": (1, 64),
    "NSamples": (0, 2**63 - 1),
    "firstBlock": _U32,
    "lastBlock": _U32,
    "FileNumber": _U16,
    "TrigInt": _U16,
    "TrigDur": _U16,
    "SampFreq": _U16,
    "RecMode": _U8,
}
#: Field name -> number of u8 values.
VECTOR_FIELDS = {"time_begin": 7, "time_end": 7, "Mag_set": 4, "ACC_set": 4, "IMU_set": 4}
TEXT_FIELDS = ("Fileprefix", "ChannelNames")
HEADER_FIELDS = (*NUMBER_FIELDS, *VECTOR_FIELDS, *TEXT_FIELDS)
_REQUIRED = ("NChannels", "NSamples", "SampFreq")
_WHERE = "FileHeader"


def _describe(value: Any) -> str:
    if isinstance(value, str):
        return repr(value[:20])
    arr = np.asarray(value)
    if arr.size == 0:
        return "empty"
    if arr.size > 1:
        return f"an array of shape {arr.shape}"
    item = arr.ravel()[0]
    return repr(item.item() if hasattr(item, "item") else item)


def _char_codes(value: Any) -> list[str] | None:
    """Rows of a char matrix stored as numeric character codes (no MATLAB_class), else None."""
    if isinstance(value, str | dict | list):
        return None
    arr = np.asarray(value)
    if arr.dtype.kind not in "iu" or arr.ndim > 2 or arr.size == 0:
        return None
    if arr.min() < 0 or arr.max() >= 0x110000:
        return None
    rows = np.atleast_2d(arr)
    return ["".join(chr(int(c)) for c in row if c).strip("\0 ") for row in rows]


class _Fields:
    """The ``FileHeader`` struct's fields, read one by one with their checks."""

    def __init__(self, path: Path, fields: dict[str, Any]) -> None:
        self.path = path
        self.fields = fields
        self.warnings: list[str] = []

    def _bad(self, name: str, expected: str, required: bool) -> None:
        problem = f"FileHeader.{name} is {_describe(self.fields[name])}; expected {expected}"
        if required:
            raise ReadError(self.path, problem, _WHERE)
        self.warnings.append(problem)

    def number(self, name: str) -> int:
        lo, hi = NUMBER_FIELDS[name]
        required = name in _REQUIRED
        if name not in self.fields:
            if required:
                raise ReadError(self.path, f"FileHeader lacks the field {name}", _WHERE)
            return 0
        arr = np.asarray(self.fields[name]) if not isinstance(self.fields[name], str) else None
        ok = (
            arr is not None
            and arr.size == 1
            and arr.dtype.kind in "iuf"
            and bool(np.isfinite(arr).all())
            and float(arr.ravel()[0]) == round(float(arr.ravel()[0]))
            and lo <= float(arr.ravel()[0]) <= hi
        )
        if not ok:
            self._bad(name, f"one integer from {lo} to {hi}", required)
            return 0
        assert arr is not None
        return int(arr.ravel()[0])

    def vector(self, name: str) -> tuple[int, ...]:
        n = VECTOR_FIELDS[name]
        if name not in self.fields:
            return (0,) * n
        value = self.fields[name]
        arr = None if isinstance(value, str | dict | list) else np.asarray(value).ravel()
        ok = (
            arr is not None
            and arr.size == n
            and arr.dtype.kind in "iuf"
            and bool(np.isfinite(arr).all())
            and bool(np.all(arr == np.round(arr)))
            and bool(np.all((arr >= 0) & (arr <= 255)))
        )
        if not ok:
            self._bad(name, f"{n} integers from 0 to 255", False)
            return (0,) * n
        assert arr is not None
        return tuple(int(v) for v in arr)

    def text(self, name: str) -> str:
        value = self.fields.get(name, "")
        if isinstance(value, str):
            return value.strip("\0 ")
        arr = np.asarray(value) if not isinstance(value, dict | list) else None
        if arr is not None and arr.size == 0:
            return ""
        if arr is not None and arr.dtype.kind == "U" and arr.size == 1:
            return str(arr.ravel()[0]).strip("\0 ")
        codes = _char_codes(value)
        if codes is not None and len(codes) == 1:
            return codes[0]
        self._bad(name, "text", False)
        return ""

    def names(self, n_channels: int) -> tuple[str, ...]:
        value = self.fields.get("ChannelNames", ())
        if isinstance(value, str):  # one row: a single name, or all names run together
            if n_channels == 1:
                return (value.strip("\0 "),)
            return tuple(value[i * 10 : (i + 1) * 10].strip("\0 ") for i in range(n_channels))
        arr = np.asarray(value) if not isinstance(value, dict) else None
        if isinstance(value, list) and all(isinstance(v, str) for v in value):
            return tuple(v.strip("\0 ") for v in value)
        if arr is not None and arr.size == 0:
            return ()
        if arr is not None and arr.dtype.kind == "U":
            return tuple(str(v).strip("\0 ") for v in arr.ravel())
        codes = _char_codes(value if arr is None or arr.ndim != 1 else arr.reshape(1, -1))
        if codes is not None:
            return tuple(codes)
        self._bad("ChannelNames", "one name of up to 10 characters per channel", False)
        return ()


def header_from_fields(
    path: Path, fields: dict[str, Any]
) -> tuple[GaitWatchHeader, list[QualityFlag]]:
    """The header from the ``FileHeader`` struct's fields (names as the tool wrote them), and
    a warning for every informative field that had to be ignored."""
    f = _Fields(path, fields)
    n_channels = f.number("NChannels")
    header = GaitWatchHeader(
        length=f.number("length"),
        version=f.number("version"),
        n_channels=n_channels,
        time_begin=f.vector("time_begin"),
        time_end=f.vector("time_end"),
        n_values=f.number("NSamples"),
        first_block=f.number("firstBlock"),
        last_block=f.number("lastBlock"),
        file_number=f.number("FileNumber"),
        prefix=f.text("Fileprefix"),
        trig_int=f.number("TrigInt"),
        trig_dur=f.number("TrigDur"),
        samp_freq=f.number("SampFreq"),
        rec_mode=f.number("RecMode"),
        mag_set=f.vector("Mag_set"),
        acc_set=f.vector("ACC_set"),
        imu_set=f.vector("IMU_set"),
        channel_names=f.names(n_channels),
    )
    flags = [
        QualityFlag(kind="header_field", message=f"{problem}; the field was ignored")
        for problem in f.warnings
    ]
    return header, flags


def _variables(path: Path) -> tuple[dict[str, Any], NDArray[Any]]:
    tree = load_mat(path)
    if "data" not in tree or "FileHeader" not in tree:
        held = ", ".join(repr(k) for k in sorted(tree)[:6]) + (", …" if len(tree) > 6 else "")
        raise ReadError(
            path,
            "a GaitWatch .mat file must hold the variables 'data' and 'FileHeader' (this one "
            f"holds {held or 'none'}); if it is another device's .mat file, pass --device with "
            "its description (a YAML file, or a built-in id: gaitscope devices lists them)",
        )
    fields = tree["FileHeader"]
    if not isinstance(fields, dict):
        raise ReadError(path, f"'FileHeader' is {_describe(fields)}, not a struct")
    data = tree["data"]
    if isinstance(data, str | dict | list):
        raise ReadError(path, "'data' is not a numeric matrix; expected N x NChannels int16")
    return fields, np.asarray(data)


def read_mat_values(
    path: Path,
) -> tuple[GaitWatchHeader, NDArray[np.number], list[QualityFlag]]:
    """Header, (N, NChannels) samples and warnings of a GaitWatch ``.mat`` file.

    The samples are int16, or float64 with NaN where the file held a value int16 cannot hold.
    """
    fields, data = _variables(path)
    header, warnings = header_from_fields(path, fields)
    header.validate(path, _WHERE)
    n_ch = header.n_channels
    if data.ndim == 1 and data.size == n_ch:
        data = data.reshape(1, n_ch)  # one sample, squeezed by the loader
    if data.ndim != 2 or n_ch not in data.shape:
        raise ReadError(path, f"'data' has shape {data.shape}; expected N x {n_ch} (NChannels)")
    if data.shape[1] != n_ch:
        data = data.T
    if data.dtype.kind not in "iuf":
        raise ReadError(path, f"'data' holds {data.dtype} values; expected int16 samples")
    values, flag = int16_samples(path, data, "'data'")
    if flag is not None:
        warnings.append(flag)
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
    return header, values, warnings

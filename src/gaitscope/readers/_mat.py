"""MATLAB recordings read through a device description (``format: {kind: mat}``).

The description names each channel as a variable and a column, ``"accelBuffer[2]"`` or, in
structs, ``"MIMU.RightShank.acc[1]"``; the file's arrays become the columns of a table that the
usual time resolution and device map (:mod:`gaitscope.readers._assemble`) take from there, so a
new MATLAB layout needs a YAML file and no code.
"""

from __future__ import annotations

import re
from concurrent.futures import Future
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from gaitscope.devices import DeviceSpec, MatFormat
from gaitscope.exceptions import ReadError
from gaitscope.readers._assemble import ChannelTable, assemble
from gaitscope.readers._hashing import start_sha256
from gaitscope.readers._mat_arrays import find_variable, load_mat
from gaitscope.readers._refs import used_channels
from gaitscope.readers._timeline import timeline
from gaitscope.recording import Metadata, QualityFlag, Recording

_REF = re.compile(r"^(?P<var>[^\[\]]+?)(?:\[(?P<col>\d+)\])?$")
#: Highest sampling rate a file may state (Hz).
MAX_RATE_HZ = 1e6


def _numeric(path: Path, name: str, value: Any) -> NDArray[Any]:
    if not isinstance(value, np.ndarray) or value.dtype.kind not in "iufb":
        raise ReadError(path, f"variable {name!r} is not a numeric array")
    return value


def _column(path: Path, tree: dict[str, Any], ref: int | str, layout: str) -> NDArray[Any] | None:
    """The samples of channel ``ref`` (None when its variable is not in the file)."""
    match = _REF.match(str(ref))
    if isinstance(ref, int) or match is None:
        raise ReadError(path, f"channel {ref!r}: a MATLAB channel is 'variable' or 'variable[k]'")
    name, col = match["var"], match["col"]
    value = find_variable(tree, name)
    if value is None:
        return None
    arr = _numeric(path, name, value)
    if arr.ndim == 2 and layout == "columns":
        arr = arr.T
    if col is None:
        if arr.ndim == 2 and arr.shape[1] == 1:
            return arr[:, 0]
        if arr.ndim != 1:
            raise ReadError(path, f"variable {name!r} has shape {arr.shape}; name a column [k]")
        return arr
    k = int(col)
    if arr.ndim == 1 and k == 1:
        return arr
    if arr.ndim != 2 or not 1 <= k <= arr.shape[1]:
        raise ReadError(
            path,
            f"channel {ref!r}: variable {name!r} has shape {arr.shape}; expected samples x "
            f"at least {k} columns (layout: {layout})",
        )
    return arr[:, k - 1]


def _rate(path: Path, tree: dict[str, Any], name: str | None) -> float | None:
    if name is None:
        return None
    value = find_variable(tree, name)
    if value is None:
        raise ReadError(path, f"the sampling-rate variable {name!r} is not in the file")
    arr = np.asarray(_numeric(path, name, value), dtype=np.float64).ravel()
    if arr.size != 1 or not np.isfinite(arr[0]) or not 0 < arr[0] <= MAX_RATE_HZ:
        raise ReadError(path, f"variable {name!r} should hold one sampling rate in Hz")
    return float(arr[0])


def _non_finite_flag(names: list[str], columns: list[NDArray[Any]]) -> QualityFlag | None:
    bad = [(n, int(np.count_nonzero(~np.isfinite(c)))) for n, c in zip(names, columns, strict=True)]
    bad = [(n, k) for n, k in bad if k]
    if not bad:
        return None
    listed = ", ".join(f"{n} ({k})" for n, k in bad[:6])
    return QualityFlag(
        kind="out_of_range",
        message=f"non-finite values (NaN or inf) in {listed}; kept as NaN, interpolated in "
        "calibrated signals",
        count=sum(k for _, k in bad),
    )


def read_mat(path: Path, device: DeviceSpec, *, sha256: Future[str] | None = None) -> Recording:
    """Read a MATLAB recording following ``device``."""
    fmt = device.format
    assert isinstance(fmt, MatFormat)
    digest = sha256 if sha256 is not None else start_sha256(path)
    refs = used_channels(device, path)
    tree = load_mat(path)
    names: list[str] = []
    columns: list[NDArray[Any]] = []
    for ref in refs:
        col = _column(path, tree, ref, fmt.layout)
        if col is not None:
            names.append(str(ref))
            columns.append(col)
    if not columns:
        have = ", ".join(sorted(tree)) or "none"
        raise ReadError(path, f"none of the variables {device.id!r} uses is in the file ({have})")
    lengths = {n: c.shape[0] for n, c in zip(names, columns, strict=True)}
    if len(set(lengths.values())) > 1:
        shown = ", ".join(f"{n}: {k}" for n, k in lengths.items())
        raise ReadError(path, f"the channels have different numbers of samples ({shown})")
    if fmt.drop_empty_samples:
        used = ~np.all(np.column_stack(columns) == 0, axis=1)
        columns = [c[used] for c in columns]
    if columns[0].shape[0] == 0:
        raise ReadError(path, "the recording holds no sample")
    table = ChannelTable(columns=columns, names=names)
    line = timeline(
        path, device, fmt.time, fmt.max_gap_s, table, 1, _rate(path, tree, fmt.sampling_rate)
    )
    kept = [c[line.keep] for c in columns]
    flags = list(line.flags)
    flag = _non_finite_flag(names, kept)
    if flag is not None:
        flags.append(flag)
    metadata = Metadata(
        source=path, sha256=digest.result(), format="mat", header={"channels": names}
    )
    table = ChannelTable(columns=kept, names=names)
    return assemble(path, device, table, line.time, line.fs, metadata, warnings=flags)

"""Writers of :class:`SignalTable` to CSV, Parquet, HDF5 and MAT, atomically.

Every format carries the units and the metadata:

* CSV: ``#`` comment lines (``# gaitscope-metadata: {json}``), then a header whose cells are
  ``id [unit]`` — ``pandas.read_csv(path, comment="#")`` reads it;
* Parquet: one column per signal, each field's metadata holds ``unit`` and ``label``, the
  schema metadata ``gaitscope`` the JSON metadata;
* HDF5: ``/time`` and one dataset per signal at its id path (``right_shank/acc/x/raw``), with
  ``unit`` and ``label`` attributes, the metadata JSON in the root attribute ``gaitscope``;
* MAT (v5): one variable per signal (a MATLAB identifier derived from the id, or a name
  given by ``mat_names``), ``time``, a ``units`` struct and the ``metadata`` JSON string.
"""

from __future__ import annotations

import json
import re
from collections.abc import Callable, Mapping
from pathlib import Path
from typing import Any

import numpy as np

from gaitscope._io import atomic_path
from gaitscope._version import __version__
from gaitscope.exceptions import GaitScopeError
from gaitscope.exports._table import SignalTable

DATA_FORMATS = ("csv", "parquet", "h5", "mat")
_SUFFIXES = {
    ".csv": "csv",
    ".parquet": "parquet",
    ".pq": "parquet",
    ".h5": "h5",
    ".hdf5": "h5",
    ".mat": "mat",
}


def _metadata_json(table: SignalTable) -> str:
    return json.dumps({"software": f"gaitscope {__version__}", **table.metadata}, default=str)


def _write_csv(path: Path, table: SignalTable, _: Mapping[str, str] | None) -> None:
    header = ["time [s]"] + [f"{c.id} [{c.unit}]" for c in table.columns]
    data = np.column_stack([table.time] + [c.values.astype(np.float64) for c in table.columns])
    with open(path, "w", encoding="utf-8", newline="") as f:
        f.write(f"# gaitscope-metadata: {_metadata_json(table)}\n")
        f.write(",".join(header) + "\n")
        np.savetxt(f, data, delimiter=",", fmt="%.10g")


def _write_parquet(path: Path, table: SignalTable, _: Mapping[str, str] | None) -> None:
    import pyarrow as pa
    import pyarrow.parquet as pq

    fields = [pa.field("time", pa.float64(), metadata={"unit": "s", "label": "Time"})]
    arrays = [pa.array(table.time)]
    for c in table.columns:
        arr = pa.array(c.values)
        fields.append(pa.field(c.id, arr.type, metadata={"unit": c.unit, "label": c.label}))
        arrays.append(arr)
    schema = pa.schema(fields, metadata={"gaitscope": _metadata_json(table)})
    # Dictionary encoding only pays for integer channels; trying it on float signals costs
    # a third of the write time for nothing.
    integer = [f.name for f in fields if pa.types.is_integer(f.type)]
    pq.write_table(
        pa.Table.from_arrays(arrays, schema=schema),
        path,
        compression="lz4",  # 30 % faster than zstd here for 15 % more bytes
        use_dictionary=integer or False,
        # Statistics only for the time axis (readers filter time ranges with them); computing
        # them for 90 signal columns cost a tenth of the write. Large pages: fewer headers.
        write_statistics=["time"],
        data_page_size=8 << 20,
    )


def _write_h5(path: Path, table: SignalTable, _: Mapping[str, str] | None) -> None:
    import h5py

    with h5py.File(path, "w") as f:
        f.attrs["gaitscope"] = _metadata_json(table)
        t = f.create_dataset("time", data=table.time)
        t.attrs["unit"] = "s"
        for c in table.columns:
            ds = f.create_dataset(c.id, data=c.values, compression="gzip", compression_opts=4)
            ds.attrs["unit"] = c.unit
            ds.attrs["label"] = c.label


def matlab_name(signal_id: str) -> str:
    """A valid MATLAB identifier (≤ 63 characters) for a signal id."""
    name = re.sub(r"[^A-Za-z0-9_]", "_", signal_id)
    if not name or not name[0].isalpha():
        name = "s_" + name
    return name[:63]


def _write_mat(path: Path, table: SignalTable, names: Mapping[str, str] | None) -> None:
    from scipy.io import savemat

    variables: dict[str, Any] = {"time": table.time.reshape(-1, 1)}
    units: dict[str, str] = {"time": "s"}
    for c in table.columns:
        name = (names or {}).get(c.id) or matlab_name(c.id)
        if name in variables:
            raise GaitScopeError(f"two signals map to the MATLAB variable name {name!r}")
        variables[name] = c.values.reshape(-1, 1)
        units[name] = c.unit
    variables["units"] = units
    variables["metadata"] = _metadata_json(table)
    savemat(path, variables, appendmat=False, do_compression=True, long_field_names=True)


_WRITERS: dict[str, Callable[[Path, SignalTable, Mapping[str, str] | None], None]] = {
    "csv": _write_csv,
    "parquet": _write_parquet,
    "h5": _write_h5,
    "mat": _write_mat,
}


def data_format(path: str | Path, format: str | None = None) -> str:
    """The export format for ``path`` (from ``format`` or the file extension)."""
    if format is not None:
        fmt = format.lower().lstrip(".")
        fmt = {"hdf5": "h5", "pq": "parquet"}.get(fmt, fmt)
        if fmt not in DATA_FORMATS:
            raise GaitScopeError(
                f"unknown data format {format!r}; expected one of {', '.join(DATA_FORMATS)}"
            )
        return fmt
    suffix = Path(path).suffix.lower()
    if suffix not in _SUFFIXES:
        raise GaitScopeError(
            f"{path}: cannot tell the format from the extension {suffix or '(none)'!r}; "
            "expected .csv, .parquet, .h5 or .mat"
        )
    return _SUFFIXES[suffix]


def write_table(
    path: str | Path,
    table: SignalTable,
    format: str | None = None,
    *,
    mat_names: Mapping[str, str] | None = None,
    overwrite: bool = True,
) -> Path:
    """Write ``table`` to ``path`` atomically (never half-written) and return the path."""
    fmt = data_format(path, format)
    with atomic_path(path, overwrite=overwrite) as tmp:
        _WRITERS[fmt](tmp, table, mat_names)
    return Path(path)

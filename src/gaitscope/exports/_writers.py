"""Writers of :class:`SignalTable` to CSV, Parquet, HDF5 and MAT, atomically.

Every format carries the units and the metadata:

* CSV: a header whose cells are the signals' display names with their units
  (``Pitch-KF-Right Shank [deg]``; ``csv_headers="ids"``: ``right_shank/pitch/kf [deg]``),
  then one row per sample, so a spreadsheet opens it as a table; the metadata and a
  description of every column (id, display name, unit) go to a sidecar ``NAME.json``
  (:func:`csv_sidecar`), or with ``csv_metadata="embed"`` to a first comment line
  ``# gaitscope-metadata: {json}`` (``pandas.read_csv(path, comment="#")`` skips it);
* Parquet: one column per signal, each field's metadata holds ``unit`` and ``label``, the
  schema metadata ``gaitscope`` the JSON metadata;
* HDF5: ``/time`` and one dataset per signal at its id path (``right_shank/acc/x/raw``), with
  ``unit`` and ``label`` attributes, the metadata JSON in the root attribute ``gaitscope``;
* MAT (v5): one variable per signal (a MATLAB identifier derived from the id, or a name
  given by ``mat_names``), ``time``, a ``units`` struct and the ``metadata`` JSON string.

Floating-point signals are stored as float64 or float32 (``precision``). The default is float32
for Parquet and HDF5 — its rounding is far below one count of a 16-bit converter, and the
one-hour GaitWatch export is 213 MB instead of 406 MB and 0.6 s faster to write — and float64
for CSV (printed with 10 significant digits; 7 for float32) and MAT (MATLAB's ``double``, what
the lab's scripts expect). The time axis is always float64; the metadata records the precision
(``float_precision``).
"""

from __future__ import annotations

import csv
import json
import re
from collections.abc import Callable, Mapping
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from gaitscope._io import atomic_path, raise_if_interrupted, write_text_atomic
from gaitscope._version import __version__
from gaitscope.exceptions import GaitScopeError
from gaitscope.exports._early_flush import EarlyFlush
from gaitscope.exports._parquet_writer import parquet_writer
from gaitscope.exports._table import SignalTable

DATA_FORMATS = ("csv", "parquet", "h5", "mat")
#: Storage precisions of floating-point signals.
PRECISIONS = ("float32", "float64")
#: Each format's precision when none is asked for.
DEFAULT_PRECISION = {"csv": "float64", "parquet": "float32", "h5": "float32", "mat": "float64"}
_SUFFIXES = {
    ".csv": "csv",
    ".parquet": "parquet",
    ".pq": "parquet",
    ".h5": "h5",
    ".hdf5": "h5",
    ".mat": "mat",
}


def _metadata(table: SignalTable) -> dict[str, Any]:
    return {"software": f"gaitscope {__version__}", **table.metadata}


def _metadata_json(table: SignalTable) -> str:
    return json.dumps(_metadata(table), default=str)


#: Where a CSV export puts its metadata: a sidecar ``NAME.json`` or a first comment line.
CSV_METADATA = ("sidecar", "embed")
#: What a CSV export's header names: the signals' display names or their ids.
CSV_HEADERS = ("names", "ids")


@dataclass(frozen=True)
class WriteOptions:
    """Format-specific choices: MAT variable names, CSV metadata placement and headers."""

    mat_names: Mapping[str, str] | None = None
    csv_metadata: str = "sidecar"
    csv_headers: str = "names"

    def __post_init__(self) -> None:
        for value, allowed, what in (
            (self.csv_metadata, CSV_METADATA, "CSV metadata placement"),
            (self.csv_headers, CSV_HEADERS, "CSV headers"),
        ):
            if value not in allowed:
                raise GaitScopeError(
                    f"unknown {what} {value!r}; expected one of {', '.join(allowed)}"
                )


def csv_sidecar(path: str | Path) -> Path:
    """The sidecar JSON of a CSV export: ``walk.csv`` → ``walk.json``."""
    return Path(path).with_suffix(".json")


def refuse_existing(
    path: str | Path, fmt: str, csv_metadata: str = "sidecar", overwrite: bool = False
) -> Path | None:
    """The sidecar a CSV export of ``path`` writes (None for other formats or an embedded
    header), refusing before any work an output that exists (unless ``overwrite``): a
    sidecar the user never named says what it is and how to avoid it."""
    path = Path(path)
    sidecar = csv_sidecar(path) if fmt == "csv" and csv_metadata == "sidecar" else None
    if sidecar == path:
        raise GaitScopeError(f"{path}: a CSV export with a sidecar needs a name not ending .json")
    if overwrite:
        return sidecar
    if path.exists():
        raise GaitScopeError(f"{path}: already exists; pass --force to overwrite it")
    if sidecar is not None and sidecar.exists():
        raise GaitScopeError(
            f"{sidecar}: already exists, and it is where the CSV export writes its metadata "
            f"sidecar (beside {path.name}); pass --csv-metadata embed to keep the metadata in "
            f"the CSV's first line, give the CSV another name, or --force to overwrite "
            f"{sidecar.name}"
        )
    return sidecar


def csv_columns(table: SignalTable, headers: str = "names") -> list[dict[str, str]]:
    """Each CSV column's header cell, id, display name and unit (time first)."""
    cols = [{"header": "Time [s]" if headers == "names" else "time [s]",
             "id": "time", "name": "Time", "unit": "s"}]  # fmt: skip
    for c in table.columns:
        shown = (c.label or c.id) if headers == "names" else c.id
        cell = f"{shown} [{c.unit}]" if c.unit else shown
        cols.append({"header": cell, "id": c.id, "name": c.label or c.id, "unit": c.unit})
    headers_used = [c["header"] for c in cols]
    if len(set(headers_used)) != len(headers_used):
        twice = sorted({h for h in headers_used if headers_used.count(h) > 1})
        raise GaitScopeError(
            f"two CSV columns would have the header {twice[0]!r}; export with ids as headers"
        )
    return cols


def _csv_metadata(path: Path, table: SignalTable, columns: list[dict[str, str]]) -> str:
    return json.dumps(
        {**_metadata(table), "data_file": path.name, "columns": columns}, default=str, indent=1
    )


def _write_csv(path: Path, table: SignalTable, options: WriteOptions) -> None:
    columns = csv_columns(table, options.csv_headers)
    data = np.column_stack([table.time] + [c.values.astype(np.float64) for c in table.columns])
    digits = 7 if table.float32 else 10
    fmt = ["%.10g"] + [f"%.{digits}g"] * len(table.columns)  # time keeps 10 digits
    with open(path, "w", encoding="utf-8", newline="") as f:
        if options.csv_metadata == "embed":
            meta = json.dumps(
                {**_metadata(table), "columns": columns}, default=str, separators=(",", ":")
            )
            f.write(f"# gaitscope-metadata: {meta}\n")
        csv.writer(f, lineterminator="\n").writerow([c["header"] for c in columns])
        np.savetxt(f, data, delimiter=",", fmt=fmt)


#: Rows per Parquet row group (11 minutes at 200 Hz): each group is converted and encoded
#: on its own, so writing never holds a second copy of the whole table.
PARQUET_ROW_GROUP = 1 << 17
#: Convert the next row group on a worker thread while pyarrow writes the current one
#: (False: one after the other on the calling thread; the bytes are the same).
CONVERT_AHEAD = True


def _arrow_array(values: NDArray[Any]) -> Any:
    """A pyarrow array viewing ``values`` (1-D numeric or boolean) without a copy.

    ``pa.array`` would do, but on its first call it imports pandas (a third of a second) to
    ask whether the input is a pandas object.
    """
    import pyarrow as pa

    arr = np.ascontiguousarray(values)
    if arr.dtype == np.bool_:
        bits = np.packbits(arr, bitorder="little")
        return pa.Array.from_buffers(pa.bool_(), arr.shape[0], [None, pa.py_buffer(bits)])
    kind = pa.from_numpy_dtype(arr.dtype)
    return pa.Array.from_buffers(kind, arr.shape[0], [None, pa.py_buffer(arr)])


def _write_parquet(path: Path, table: SignalTable, _: WriteOptions) -> None:
    import pyarrow as pa

    # Non-nullable: missing samples are NaN, never Parquet nulls, and a column without
    # definition levels encodes a tenth faster.
    fields = [
        pa.field("time", pa.float64(), nullable=False, metadata={"unit": "s", "label": "Time"})
    ]
    for c in table.columns:
        kind = pa.from_numpy_dtype(table.stored(c, 0, 0).dtype)
        meta = {"unit": c.unit, "label": c.label}
        fields.append(pa.field(c.id, kind, nullable=False, metadata=meta))
    schema = pa.schema(fields, metadata={"gaitscope": _metadata_json(table)})
    # Integer channels (raw counts, flags) are delta-encoded: a third of dictionary + LZ4's
    # size in half its time. Float signals barely compress (LZ4 saved 11 % of their bytes for
    # 35 % more write time), so they are stored plain. Both encodings are in every reader.
    integer = [f.name for f in fields if pa.types.is_integer(f.type)]
    n = table.time.shape[0]
    with (
        parquet_writer(
            path,
            schema,
            compression="none",
            use_dictionary=False,
            column_encoding=dict.fromkeys(integer, "DELTA_BINARY_PACKED") or None,
            # Statistics only for the time axis (readers filter time ranges with them); computing
            # them for 90 signal columns cost a tenth of the write. Large pages: fewer headers.
            write_statistics=["time"],
            data_page_size=8 << 20,
        ) as writer,
        EarlyFlush(path) as flush,
    ):

        def row_group(start: int) -> Any:
            stop = min(start + PARQUET_ROW_GROUP, n)
            arrays = [_arrow_array(table.time[start:stop])]
            arrays += [_arrow_array(table.stored(c, start, stop)) for c in table.columns]
            return pa.Table.from_arrays(arrays, schema=schema)

        starts = range(0, max(n, 1), PARQUET_ROW_GROUP)
        if not CONVERT_AHEAD:
            for start in starts:
                writer.write_table(row_group(start))
                flush.written()
            return
        # The next row group is converted (NumPy casts, without the GIL) while pyarrow
        # encodes this one (also without the GIL): the two overlap, in the same order.
        with ThreadPoolExecutor(max_workers=1, thread_name_prefix="gaitscope-convert") as pool:
            ahead = pool.submit(row_group, starts[0])
            for following in [*starts[1:], None]:
                group = ahead.result()
                if following is not None:
                    ahead = pool.submit(row_group, following)
                writer.write_table(group)
                del group
                flush.written()  # to the disk while the next row group is encoded


def _write_h5(path: Path, table: SignalTable, _: WriteOptions) -> None:
    import h5py

    with h5py.File(path, "w") as f:
        f.attrs["gaitscope"] = _metadata_json(table)
        t = f.create_dataset("time", data=table.time)
        t.attrs["unit"] = "s"
        for c in table.columns:
            raise_if_interrupted()  # h5py drops a Ctrl-C that lands in its C callbacks
            ds = f.create_dataset(
                c.id, data=table.stored(c), compression="gzip", compression_opts=4
            )
            ds.attrs["unit"] = c.unit
            ds.attrs["label"] = c.label


def matlab_name(signal_id: str) -> str:
    """A valid MATLAB identifier (≤ 63 characters) for a signal id."""
    name = re.sub(r"[^A-Za-z0-9_]", "_", signal_id)
    if not name or not name[0].isalpha():
        name = "s_" + name
    return name[:63]


#: Names a MAT export reserves for itself.
MAT_RESERVED = ("time", "units", "metadata")


def mat_variables(table: SignalTable, names: Mapping[str, str] | None = None) -> dict[str, str]:
    """Signal id → the MATLAB variable it is written as: ``names[id]`` (the lab's names) or
    :func:`matlab_name`; raises naming both signals if two would share a variable."""
    taken = {n: f"the export's own {n!r}" for n in MAT_RESERVED}
    out: dict[str, str] = {}
    for c in table.columns:
        name = (names or {}).get(c.id) or matlab_name(c.id)
        if name in taken:
            raise GaitScopeError(
                f"two signals map to the MATLAB variable name {name!r}: {taken[name]} and {c.id!r}"
            )
        taken[name] = repr(c.id)
        out[c.id] = name
    return out


def _write_mat(path: Path, table: SignalTable, options: WriteOptions) -> None:
    from scipy.io import savemat

    variables: dict[str, Any] = {"time": table.time.reshape(-1, 1)}
    units: dict[str, str] = {"time": "s"}
    chosen = mat_variables(table, options.mat_names)
    for c in table.columns:
        name = chosen[c.id]
        variables[name] = table.stored(c).reshape(-1, 1)
        units[name] = c.unit
    variables["units"] = units
    variables["metadata"] = _metadata_json(table)
    savemat(path, variables, appendmat=False, do_compression=True, long_field_names=True)


_WRITERS: dict[str, Callable[[Path, SignalTable, WriteOptions], None]] = {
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


def storage_precision(format: str, precision: str | None = None) -> str:
    """The precision floating-point signals get in ``format``: ``precision`` or the default."""
    if precision is None:
        return DEFAULT_PRECISION[format]
    if precision not in PRECISIONS:
        raise GaitScopeError(
            f"unknown precision {precision!r}; expected one of {', '.join(PRECISIONS)}"
        )
    return precision


def write_table(
    path: str | Path,
    table: SignalTable,
    format: str | None = None,
    *,
    mat_names: Mapping[str, str] | None = None,
    overwrite: bool = True,
    precision: str | None = None,
    csv_metadata: str = "sidecar",
    csv_headers: str = "names",
) -> Path:
    """Write ``table`` to ``path`` atomically (never half-written) and return the path.

    ``precision`` ("float32" or "float64") is how floating-point signals are stored; ``None``
    takes the format's default (:data:`DEFAULT_PRECISION`). CSV only: ``csv_metadata``
    ("sidecar": the metadata in :func:`csv_sidecar`, renamed into place just before the CSV;
    "embed": a first comment line) and ``csv_headers`` ("names": display names; "ids":
    signal ids), each with the unit.
    """
    fmt = data_format(path, format)
    options = WriteOptions(mat_names, csv_metadata, csv_headers)
    if storage_precision(fmt, precision) == "float32":
        table = table.with_float32()
    path = Path(path)
    metadata = ""
    sidecar = refuse_existing(path, fmt, options.csv_metadata, overwrite)  # before either
    if sidecar is not None:
        metadata = _csv_metadata(path, table, csv_columns(table, options.csv_headers))
    with atomic_path(path, overwrite=overwrite) as tmp:
        _WRITERS[fmt](tmp, table, options)
        if sidecar is not None:  # once the data are complete, renamed just before them: a
            # write killed or interrupted leaves no new sidecar beside an old or missing CSV
            write_text_atomic(sidecar, metadata, overwrite=overwrite)
    return path

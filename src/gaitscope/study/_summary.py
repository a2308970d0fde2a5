"""A recording's summary rows, kept in its outcome (``recordings/<id>.json``) and gathered
into the study's summary table.

The worker stores its rows in the outcome it writes anyway (no Parquet part of their own):
planning reads every outcome to know the statuses, so gathering the summary table reads
nothing more. In the outcome they are ``{"columns": [...], "units": [...], "rows": [[...]]}``
(JSON keeps the column order, and every float exactly; a missing value is ``null``, an
infinite one the string ``"inf"`` or ``"-inf"``).

The table (:func:`summary_table`): the recording's id and manifest columns in front (text),
then the summary columns in order of first appearance — ``side``, ``status`` and ``error``
as text, every other one float64 with its unit in the field metadata (``unit``). A value a
recording has no column for is null; a missing value of a column it has is NaN.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping
from typing import Any

import numpy as np

#: Recording-level columns in front of every results row (then the manifest's columns).
ID_COLUMNS = ("recording", "path", "device", "sha256")
#: Summary statistics per parameter and side, as ``<parameter>_<statistic>`` columns.
SUMMARY_STATS = ("n", "mean", "sd", "cv_pct", "median")

#: How a summary statistic's column is labelled, from its parameter's label.
_STAT_LABELS = {"n": "{}: strides", "mean": "{}", "sd": "{} SD", "cv_pct": "{} CV",
                "median": "{} median", "si_pct": "{} symmetry index"}  # fmt: skip


def stat_unit(stat: str, unit: str) -> str:
    """The unit of a parameter's summary statistic: none for the count, % for the CV and the
    symmetry index, the parameter's ``unit`` for the others."""
    return "" if stat == "n" else "%" if stat in ("cv_pct", "si_pct") else unit


def summary_value_catalogue() -> dict[str, tuple[str, str]]:
    """Every value column a study's summary can have, as ``name -> (label, unit)``, from
    the gait value catalogue: the recording-level values, then each stride parameter's
    statistics (``<parameter>_mean``…; the count has no unit, CV and symmetry index are in
    %) — known before any recording is done."""
    from gaitscope.gait import RECORDING_VALUES, STRIDE_PARAMETERS

    catalogue = {name: (info.label, info.unit) for name, info in RECORDING_VALUES.items()}
    for parameter, info in STRIDE_PARAMETERS.items():
        for stat in (*SUMMARY_STATS, "si_pct"):
            label = _STAT_LABELS[stat].format(info.label)
            catalogue.setdefault(f"{parameter}_{stat}", (label, stat_unit(stat, info.unit)))
    return catalogue


#: Summary columns that are text; every other summary column is a float64 value.
TEXT_COLUMNS = ("side", "status", "error")


def front_values(
    rid: str, path: str, device: str | None, sha256: str, columns: Mapping[str, str]
) -> dict[str, str]:
    """The recording's id and manifest columns, as they lead each of its results rows."""
    return {"recording": rid, "path": path, "device": device or "", "sha256": sha256, **columns}


def _json_float(value: Any) -> float | str | None:
    if value is None:
        return None
    x = float(value)
    if math.isnan(x):
        return None
    return x if math.isfinite(x) else ("inf" if x > 0 else "-inf")


def json_floats(values: Any) -> list[float | None]:
    """A numeric column as JSON numbers, all at once: floats, ``None`` where not finite (as
    :meth:`gaitscope.gait.Table.rows` gives them)."""
    x = np.asarray(values, dtype=float)
    out: list[float | None] = x.tolist()
    for i in np.flatnonzero(~np.isfinite(x)).tolist():
        out[i] = None
    return out


def summary_record(gait: Any, status: str, error: str, duration_s: float) -> dict[str, Any]:
    """One row per side (left, right, both; one row with an empty side without ``gait``):
    every parameter's statistics, and on the ``both`` row the symmetry index and the
    recording-level values — as the JSON stored in the outcome.

    The gait tables are read column by column (their values converted at once, not one
    :meth:`~gaitscope.gait.Table.rows` dict per row); the record is the same."""
    sides = ("left", "right", "both") if gait is not None else ("",)
    duration = _json_float(duration_s)
    rows: dict[str, dict[str, Any]] = {
        s: {"side": s, "status": status, "error": error, "duration_s": duration} for s in sides
    }
    units: dict[str, str] = {"duration_s": "s"}
    if gait is not None:
        table = gait.summary
        stats = {stat: json_floats(table[stat]) for stat in SUMMARY_STATS}
        si = json_floats(table["symmetry_index_pct"]) if "symmetry_index_pct" in table else None
        for i, (side, p, unit) in enumerate(
            zip(table["side"].tolist(), table["parameter"].tolist(), table["unit"].tolist(),
                strict=True)
        ):  # fmt: skip
            row = rows.get(side)
            if row is None:
                continue
            for stat in SUMMARY_STATS:
                row[f"{p}_{stat}"] = stats[stat][i]
                units[f"{p}_{stat}"] = stat_unit(stat, unit)
            if side == "both":
                row[f"{p}_si_pct"] = si[i] if si is not None else None
                units[f"{p}_si_pct"] = stat_unit("si_pct", unit)
        overall = gait.overall
        both = rows["both"]
        for name, value, unit in zip(
            overall["name"].tolist(),
            json_floats(overall["value"]),
            overall["unit"].tolist(),
            strict=True,
        ):
            both[name] = value
            units[name] = unit
    names = list(dict.fromkeys(k for row in rows.values() for k in row))
    values = [[row.get(n) for n in names] for row in rows.values()]
    return {"columns": names, "units": [units.get(n, "") for n in names], "rows": values}


def summary_table(recordings: Iterable[tuple[Mapping[str, str], Mapping[str, Any]]]) -> Any:
    """The summary table of ``recordings`` — (front values, summary record) pairs, in the
    table's order — or None when there are none.

    Each record's float values are converted as one NumPy block (JSON's ``null`` → NaN, the
    strings ``"inf"`` / ``"-inf"`` → ±inf), not value by value; a column a recording lacks
    is masked (null)."""
    import pyarrow as pa

    fronts: dict[str, list[Any]] = {}  # front columns, in order of first appearance
    names: dict[str, int] = {}  # summary columns → their index, in order of first appearance
    units: dict[str, str] = {}
    blocks: list[tuple[int, list[str], Any]] = []  # (first row, columns, values (k, m))
    n = 0
    for front, record in recordings:
        rows = record["rows"]
        k = len(rows)
        for name, value in front.items():
            column = fronts.get(name)
            if column is None:
                column = fronts[name] = [None] * n
            column.extend([value] * k)
        columns = record["columns"]
        for i, name in enumerate(columns):
            if name not in names:
                names[name] = len(names)
                units[name] = record["units"][i]
        block = np.empty((k, len(columns)), dtype=object)
        if k:
            block[:] = rows  # k rows of len(columns) values: no per-value Python work
        blocks.append((n, columns, block))
        n += k
        for column in fronts.values():  # front columns this recording does not have: null
            column.extend([None] * (n - len(column)))
    if n == 0:
        return None
    values = np.full((n, len(names)), np.nan, order="F")  # every column contiguous
    valid = np.zeros((n, len(names)), dtype=bool, order="F")
    text: dict[str, list[Any]] = {name: [None] * n for name in names if name in TEXT_COLUMNS}
    for first, columns, block in blocks:
        k = block.shape[0]
        numeric = [i for i, name in enumerate(columns) if name not in TEXT_COLUMNS]
        for i, name in enumerate(columns):
            if name in TEXT_COLUMNS:
                text[name][first : first + k] = block[:, i].tolist()
        where = [names[columns[i]] for i in numeric]
        floats = block[:, numeric]
        floats[np.equal(floats, None)] = np.nan  # type: ignore[call-overload]  # JSON null: NaN
        values[first : first + k, where] = floats.astype(np.float64)  # "inf" → inf
        valid[first : first + k, where] = True
    arrays = [pa.array(fronts[name], pa.string()) for name in fronts]
    fields = [pa.field(name, pa.string()) for name in fronts]
    for name, j in names.items():
        if name in TEXT_COLUMNS:
            arrays.append(pa.array(text[name], pa.string()))
            kind = pa.string()
        else:
            arrays.append(pa.array(values[:, j], pa.float64(), mask=~valid[:, j]))
            kind = pa.float64()
        fields.append(pa.field(name, kind, metadata={"unit": units[name]}))
    return pa.Table.from_arrays(arrays, schema=pa.schema(fields))

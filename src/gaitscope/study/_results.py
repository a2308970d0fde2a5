"""The study's results tables, gathered from the recordings' parts after a run.

* ``strides.parquet`` — one row per stride of every analysed recording, in manifest order,
  with the recording's id and manifest columns in front (the same rows as the partitioned
  dataset ``strides/recording=<id>/``);
* ``summary.parquet`` and ``summary.csv`` — one row per recording × side (``left``,
  ``right``, ``both``; one row with an empty side for a failed recording), with ``status``
  and ``error`` columns;
* ``failures.csv`` — the recordings that failed, with their errors;
* ``provenance.json`` — per recording its hash, fingerprint, versions, timing and worker,
  and the effective configurations the fingerprints were made of.
"""

from __future__ import annotations

import contextlib
import csv
import io
import time
from dataclasses import dataclass
from typing import Any

from gaitscope._version import __version__
from gaitscope.study._plan import StudyPlan, stride_part
from gaitscope.study._store import Store
from gaitscope.study._summary import front_values, summary_table


@dataclass(frozen=True)
class Lost:
    """A recording whose task never produced an outcome (its worker kept dying, the run was
    cancelled): reported as failed for this run, pending for the next."""

    recording: str
    path: str
    error: str


def read_parts(store: Store, names: list[str]) -> Any:
    """The Parquet parts ``names`` (missing ones skipped) as one table, in that order, their
    columns promoted (a column a part lacks is null); None when there are none."""
    import pyarrow as pa
    import pyarrow.parquet as pq

    tables, footers = [], []
    # one part after another: a pool of threads (one per core) cost more CPU per part and
    # took longer (1.02 against 0.84 ms of CPU, 1.08 against 0.93 ms of wall a part, 24
    # parts alternating, load 1.6 on 2 cores: the decoding of small files does not scale)
    for name in names:
        # the part read whole, then decoded from memory (0.71 against 0.88 ms of CPU a part
        # read through its file object: no seek and read per column chunk); a file reader,
        # not read_table's dataset machinery (twice the cost per part), no threads inside a
        # part (one small file: they cost more than they save)
        data = store.read_bytes(name)
        if data is None:
            continue
        part = pq.ParquetFile(pa.BufferReader(data))
        footers.append(part.metadata.metadata)  # its Arrow schema, serialised, and ours
        tables.append(part.read(use_threads=False))
    if not tables:
        return None
    if all(footer == footers[0] for footer in footers[1:]):
        # the usual case (one configuration): parts of one schema, fields, units and
        # descriptions (their footers' key-value metadata equal: a bytes comparison, not
        # the schemas' field by field, 0.075 ms a part) put side by side, no promotion
        # (which costs 6× as much: 0.4 ms against 0.06 ms for 24 parts); the same table
        with contextlib.suppress(pa.ArrowInvalid):  # (the same Arrow schema read back
            return pa.concat_tables(tables)  # from another writer's Parquet types)
    return pa.concat_tables(tables, promote_options="permissive")


def write_parquet(store: Store, name: str, table: Any) -> None:
    """Write ``table`` to ``name`` with the cheapest encoding that keeps its schema (units and
    descriptions in the field metadata): dictionaries for the text columns only (a float
    column's dictionary costs twice its writing and saves nothing), Snappy, statistics."""
    import pyarrow as pa
    import pyarrow.parquet as pq

    text = [f.name for f in table.schema if pa.types.is_string(f.type)]

    buffer = pa.BufferOutputStream()  # one write to the file, not one per page
    pq.write_table(table, buffer, use_dictionary=text)
    # the encoded file written from Arrow's buffer itself (no second copy as bytes)
    store.write_bytes(name, buffer.getvalue())


def _write_table(store: Store, name: str, table: Any) -> None:
    import pyarrow.csv as pacsv

    if name.endswith(".csv"):
        store.write(name, lambda f: pacsv.write_csv(table, f))
    else:
        write_parquet(store, name, table)


def _failures_csv(rows: list[dict[str, str]]) -> bytes:
    buf = io.StringIO()
    names = list(dict.fromkeys(k for r in rows for k in r)) or ["recording", "path", "error"]
    writer = csv.DictWriter(buf, fieldnames=names, lineterminator="\n")
    writer.writeheader()
    writer.writerows(rows)
    return buf.getvalue().encode("utf-8")


def _current_error(meta: dict[str, Any] | None, path: str) -> str:
    """A failure's message naming the recording where it is now: an outcome reused after the
    study's folder was copied or moved named the path of its first run."""
    meta = meta or {}
    error = str(meta.get("error", "") or "")
    then = meta.get("path")
    if then and str(then) != str(path):
        error = error.replace(str(then), str(path))
    return error


def _summary_of(meta: dict[str, Any] | None, path: str) -> dict[str, Any]:
    """The outcome's stored summary rows, their error cells naming the current path."""
    summary = (meta or {})["summary"]
    if "error" not in summary["columns"] or not (meta or {}).get("error"):
        return summary
    j = summary["columns"].index("error")
    error = _current_error(meta, path)
    rows = [[error if k == j and cell else cell for k, cell in enumerate(row)]
            for row in summary["rows"]]  # fmt: skip
    return {**summary, "rows": rows}


def read_summary(plan: StudyPlan) -> Any:
    """The summary rows (``summary.parquet``'s) of the recordings done or failed with their
    current inputs, from their outcomes (read by planning): a pyarrow table, or None when
    there are none."""
    return summary_table(
        (
            front_values(t.rid, t.path, t.device, t.sha256, t.columns),
            _summary_of(r.meta, t.path),
        )
        for r in plan.recordings
        if r.status in ("done", "failed")
        for t in (r.task,)
    )


def write_results(plan: StudyPlan, lost: list[Lost] = ()) -> dict[str, Any]:  # type: ignore[assignment]
    """Write the study's tables from the parts of the recordings done or failed now.

    Returns the names written and the failure count (failed recordings plus ``lost``).
    """
    store = Store(plan.out)
    outputs = plan.study.outputs
    finished = [r for r in plan.recordings if r.status in ("done", "failed")]
    done = [r for r in finished if r.status == "done"]
    written = []
    if outputs.strides:
        table = read_parts(store, [stride_part(r.task.rid, r.task.key) for r in done])
        if table is not None:
            _write_table(store, "strides.parquet", table)
            written.append("strides.parquet")
        else:
            store.remove("strides.parquet")
    if outputs.summary:
        table = read_summary(plan)
        if table is not None:
            _write_table(store, "summary.parquet", table)
            _write_table(store, "summary.csv", table)
            written += ["summary.parquet", "summary.csv"]
    lost_ids = {x.recording for x in lost}
    failures = [
        {"recording": r.task.rid, "path": r.task.path, "source": r.task.source,
         **r.task.columns, "error": _current_error(r.meta, r.task.path)}
        for r in plan.recordings if r.status == "failed" and r.task.rid not in lost_ids
    ]  # fmt: skip
    failures += [{"recording": x.recording, "path": x.path, "error": x.error} for x in lost]
    store.write_bytes("failures.csv", _failures_csv(failures))
    written.append("failures.csv")
    store.write_json("provenance.json", provenance(plan))
    written.append("provenance.json")
    return {
        "written": written,
        "failures": len(failures),
        "failures_file": store.path("failures.csv"),
    }


def provenance(plan: StudyPlan) -> dict[str, Any]:
    """What every recording's results were computed from, by whom and when."""
    keep = ("sha256", "fingerprint", "status", "error", "device", "calibration_set",
            "versions", "seconds", "started", "worker", "duration_s", "n_strides")  # fmt: skip
    return {
        "study": str(plan.study.path),
        "name": plan.study.name,
        "gaitscope": __version__,
        "written": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()),
        "configurations": [
            {
                "device": e.device,
                "calibration_set": e.calibration,
                "fingerprint": e.fingerprint,
                "processing": e.processing,
                "gait": e.gait,
                "calibration_files_sha256": e.calibration_files,
            }
            for e in plan.effective.values()
        ],
        "recordings": [
            {
                "recording": r.task.rid,
                "path": r.task.path,
                **({k: r.meta.get(k) for k in keep} if r.meta else {"status": r.status}),
                "current": r.status,
            }
            for r in plan.recordings
        ],
    }

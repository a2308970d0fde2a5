"""The cheaper writing and gathering give the same tables: the summary table converts each
recording's floats as one block (nulls for the columns a recording lacks, NaN for its missing
values, ±inf from JSON's strings), a stride table's schema is built once per column set and
reused only for that set, and the parts gathered into ``strides.parquet`` are the parts'
rows in manifest order whether their schemas agree or not."""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import numpy as np
import pyarrow as pa
import pyarrow.dataset as ds
import pyarrow.parquet as pq

from gaitscope.gait import Table
from gaitscope.study import load_study, plan_study, run_recording, write_results
from gaitscope.study._results import read_parts
from gaitscope.study._store import Store
from gaitscope.study._summary import summary_table


def _front(rid: str, **extra: str) -> dict[str, str]:
    return {"recording": rid, "path": f"{rid}.csv", "device": "", "sha256": "ab", **extra}


def _values(table: pa.Table, name: str) -> list[Any]:
    """A column's values, NaN as the string "nan" (NaN is not equal to itself)."""
    out = table.column(name).to_pylist()
    return ["nan" if isinstance(v, float) and math.isnan(v) else v for v in out]


def test_the_summary_table_converts_each_recordings_floats_as_json_gave_them() -> None:
    walk = {
        "columns": ["side", "status", "error", "duration_s", "speed_mean"],
        "units": ["", "", "", "s", "m/s"],
        "rows": [["left", "done", "", 600.5, 1.25], ["both", "done", "", 600.5, None]],
    }
    odd = {  # another column order, a column of its own, JSON's infinities
        "columns": ["side", "status", "error", "cadence_n", "speed_mean", "duration_s"],
        "units": ["", "", "", "", "m/s", "s"],
        "rows": [["both", "done", "", 12.0, "inf", "-inf"]],
    }
    failed = {
        "columns": ["side", "status", "error", "duration_s"],
        "units": ["", "", "", "s"],
        "rows": [["", "failed", "unreadable", None]],
    }
    table = summary_table(
        [(_front("a"), walk), (_front("b", site="x"), odd), (_front("c"), failed)]
    )
    assert table.column_names == [
        "recording", "path", "device", "sha256", "site",
        "side", "status", "error", "duration_s", "speed_mean", "cadence_n",
    ]  # fmt: skip
    assert _values(table, "recording") == ["a", "a", "b", "c"]
    assert _values(table, "site") == [None, None, "x", None]  # a front column it lacks: null
    assert _values(table, "side") == ["left", "both", "both", ""]
    assert _values(table, "error") == ["", "", "", "unreadable"]
    assert _values(table, "duration_s") == [600.5, 600.5, -math.inf, "nan"]
    assert _values(table, "speed_mean") == [1.25, "nan", math.inf, None]  # its null: NaN
    assert _values(table, "cadence_n") == [None, None, 12.0, None]  # a column it lacks: null
    assert table.schema.field("speed_mean").type == pa.float64()
    assert table.schema.field("speed_mean").metadata == {b"unit": b"m/s"}
    assert table.schema.field("side").type == pa.string()
    assert summary_table([]) is None


def test_consecutive_recordings_of_one_column_set_are_converted_together_in_place() -> None:
    """Records with the columns of the one before are converted as one block: each value
    stays on its own recording's rows, and a record of other columns between two runs of
    one set splits them."""
    columns = ["side", "status", "error", "duration_s", "speed_mean"]
    units = ["", "", "", "s", "m/s"]

    def walk(speed: Any) -> dict[str, Any]:
        rows = [["left", "done", "", 60.0, speed], ["both", "done", "", 60.0, 1.0]]
        return {"columns": list(columns), "units": units, "rows": rows}

    other = {
        "columns": ["side", "status", "error", "cadence_n"],
        "units": ["", "", "", ""],
        "rows": [["both", "done", "", 7.0]],
    }
    table = summary_table(
        [
            (_front("a"), walk(1.5)),
            (_front("b"), walk(None)),
            (_front("c"), other),
            (_front("d"), walk("inf")),
        ]
    )
    assert _values(table, "recording") == ["a", "a", "b", "b", "c", "d", "d"]
    assert _values(table, "speed_mean") == [1.5, 1.0, "nan", 1.0, None, math.inf, 1.0]
    assert _values(table, "cadence_n") == [None, None, None, None, 7.0, None, None]
    assert _values(table, "duration_s") == [60.0, 60.0, 60.0, 60.0, None, 60.0, 60.0]
    assert _values(table, "side") == ["left", "both", "left", "both", "both", "left", "both"]


def _table(unit: str, description: str = "stride time") -> Table:
    return Table(
        {"t": np.array([1.0, 2.0]), "label": np.array(["a", None], dtype=object)},
        units={"t": unit},
        descriptions={"t": description},
        metadata={"source": "test"},
    )


def test_a_stride_tables_schema_is_reused_only_for_its_own_column_set() -> None:
    seconds = _table("s").to_arrow(leading={"recording": "r1", "site": "x"})
    assert seconds.column_names == ["recording", "site", "t", "label"]
    assert seconds.column("recording").to_pylist() == ["r1", "r1"]
    assert seconds.column("label").to_pylist() == ["a", None]
    assert seconds.schema.field("recording").metadata is None
    assert seconds.schema.field("t").metadata == {b"unit": b"s", b"description": b"stride time"}
    assert seconds.schema.metadata == {b"gaitscope": b'{"source": "test"}'}
    again = _table("s").to_arrow(leading={"recording": "r2", "site": "y"})
    assert again.column("site").to_pylist() == ["y", "y"]  # the values are not reused
    # another unit, description or set of leading columns: a schema of its own
    assert _table("ms").to_arrow().schema.field("t").metadata[b"unit"] == b"ms"
    other = _table("s", "cycle").to_arrow().schema.field("t").metadata[b"description"]
    assert other == b"cycle"
    assert _table("s").to_arrow().column_names == ["t", "label"]


def test_strides_parquet_holds_the_parts_rows_in_manifest_order(demo_study: Path) -> None:
    plan = plan_study(load_study(demo_study))
    walks = plan.recordings[:3]
    for r in walks:
        run_recording(r.task)
    write_results(plan_study(load_study(demo_study)))
    out = Path(plan.out)
    gathered = pq.read_table(out / "strides.parquet")
    # the partitioned dataset read by pyarrow's own dataset reader, recording by recording
    for r in walks:
        part = ds.dataset(out / f"strides/recording={r.task.rid}", format="parquet").to_table()
        mine = gathered.filter(pa.compute.equal(gathered.column("recording"), r.task.rid))
        assert part.num_rows == mine.num_rows > 0
        assert part.to_pandas().equals(mine.to_pandas())  # NaN equal to NaN
    rids = list(dict.fromkeys(gathered.column("recording").to_pylist()))
    assert rids == [r.task.rid for r in walks]
    assert gathered.schema.field("ic_s").metadata[b"unit"] == b"s"


def test_parts_of_other_schemas_are_gathered_promoted(tmp_path: Path) -> None:
    store = Store(str(tmp_path))
    one = pa.table({"recording": ["a", "a"], "x": [1.0, 2.0]})
    two = pa.table({"recording": ["b"], "y": [3.0]})
    for name, table in (("one.parquet", one), ("two.parquet", two), ("three.parquet", one)):
        pq.write_table(table, tmp_path / name)
    same = read_parts(store, ["one.parquet", "missing.parquet", "three.parquet"])
    assert same.to_pydict() == {"recording": ["a", "a", "a", "a"], "x": [1.0, 2.0, 1.0, 2.0]}
    mixed = read_parts(store, ["one.parquet", "two.parquet"])
    assert mixed.to_pydict() == {
        "recording": ["a", "a", "b"], "x": [1.0, 2.0, None], "y": [None, None, 3.0]
    }  # fmt: skip
    assert read_parts(store, ["missing.parquet"]) is None

"""The Parquet export writes through pyarrow's engine without ``pyarrow.fs``: the same bytes
as ``pyarrow.parquet.ParquetWriter``, which it falls back to when the engine refuses."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import numpy as np
import pyarrow as pa
import pyarrow.parquet as pq
import pytest

from gaitscope.exports import Column, SignalTable, write_table
from gaitscope.exports import _parquet_writer as parquet_writer_module
from gaitscope.exports._parquet_writer import ENGINE_MODULE, parquet_writer
from gaitscope.simulate import simulate

N = 300_000  # three row groups


def _table() -> SignalTable:
    time_s = np.arange(N) / 200.0
    flags = np.zeros(N, dtype=bool)
    flags[::7] = True
    return SignalTable(
        time_s,
        [
            Column("a/pitch/kf", "deg", np.sin(time_s) / 3.0, "Pitch-KF"),
            Column("a/acc/x/raw", "counts", (np.arange(N) % 4096 - 2048).astype(np.int16)),
            Column("a/mag/x/spikes", "", flags),
        ],
        metadata={"source": "test"},
    )


@pytest.mark.parametrize("precision", ["float32", "float64"])
def test_the_engine_writes_the_bytes_of_pyarrows_public_writer(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, precision: str
) -> None:
    table = _table()
    files = {}
    for engine in (True, False):
        monkeypatch.setattr(parquet_writer_module, "USE_ENGINE", engine)
        out = tmp_path / f"engine_{engine}.parquet"
        files[engine] = write_table(out, table, precision=precision).read_bytes()
    assert files[True] == files[False]
    read = pq.read_table(tmp_path / "engine_True.parquet")
    assert read.column("a/acc/x/raw").to_numpy().tolist()[:3] == [-2048, -2047, -2046]
    assert read.schema.field("a/pitch/kf").metadata == {b"unit": b"deg", b"label": b"Pitch-KF"}


@pytest.mark.parametrize(
    "options", [{}, {"compression": "zstd"}, {"writer_engine_version": "V1"}], ids=repr
)
def test_the_engine_takes_the_public_writers_defaults_and_fixed_options(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, options: dict[str, str]
) -> None:
    """Options left out are the public class's (Snappy, dictionaries, statistics), not the
    engine's own (no compression); the engine version is fixed as the public class fixes it."""
    table = pa.table({"x": np.arange(1000.0) % 7, "name": ["left", "right"] * 500})
    files = {}
    for engine in (True, False):
        monkeypatch.setattr(parquet_writer_module, "USE_ENGINE", engine)
        out = tmp_path / f"engine_{engine}.parquet"
        with parquet_writer(out, table.schema, **options) as writer:
            writer.write_table(table)
        files[engine] = out.read_bytes()
    assert files[True] == files[False]
    column = pq.ParquetFile(tmp_path / "engine_True.parquet").metadata.row_group(0).column(0)
    assert column.compression == options.get("compression", "snappy").upper()
    assert column.statistics is not None


def test_the_writer_is_pyarrows_engine_on_the_path(tmp_path: Path) -> None:
    from pyarrow import _parquet

    schema = pa.schema([pa.field("x", pa.float64(), nullable=False)])
    data = pa.table({"x": np.arange(5.0)}, schema=schema)
    with parquet_writer(tmp_path / "x.parquet", schema, compression="none") as writer:
        assert type(writer) is _parquet.ParquetWriter
        writer.write_table(data)
    assert pq.read_table(tmp_path / "x.parquet").equals(data)


def test_options_the_engine_does_not_take_go_to_the_public_writer(tmp_path: Path) -> None:
    """``flavor`` is the public class's own (it adapts the schema before the engine sees it):
    the engine refuses it and the file is written by the public writer."""
    schema = pa.schema([pa.field("x y", pa.int32())])
    data = pa.table({"x y": pa.array([1, 2, 3], pa.int32())}, schema=schema)
    with parquet_writer(tmp_path / "s.parquet", schema, flavor="spark") as writer:
        assert isinstance(writer, pq.ParquetWriter)
        writer.write_table(data)
    assert pq.read_table(tmp_path / "s.parquet").column(0).to_pylist() == [1, 2, 3]


def test_process_to_parquet_imports_neither_pyarrow_parquet_nor_its_filesystems(
    tmp_path: Path,
) -> None:
    """Writing one local file needs pyarrow's engine only: ``pyarrow.parquet`` would import
    ``pyarrow.fs`` (S3, GCS, Azure, HDFS and OpenSSL, 0.03-0.04 s of CPU)."""
    from gaitscope.cli._process_command import _WRITER_MODULES

    assert _WRITER_MODULES["parquet"] == ENGINE_MODULE
    path = tmp_path / "walk.mat"
    simulate("gaitwatch", 12.0, seed=2).write(path, truth=False)
    out = tmp_path / "walk.parquet"
    code = (
        "import sys\nfrom gaitscope.cli import run\n"
        f"code = run(['process', {str(path)!r}, '--out', {str(out)!r}])\n"
        "print(code, sorted(m for m in sys.modules if m.startswith(('pyarrow.fs', "
        "'pyarrow._fs', 'pyarrow.parquet', 'ssl'))))"
    )
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.strip().splitlines()[-1] == "0 []"
    assert pq.read_table(out).num_rows == 12 * 200

"""A Parquet writer on one local file, without pyarrow's filesystem layer.

``pyarrow.parquet.ParquetWriter`` resolves its path through ``pyarrow.fs``, and importing
``pyarrow.parquet`` imports ``pyarrow.fs`` with it: the S3, GCS, Azure and HDFS filesystems
and OpenSSL's ``ssl`` module, 0.03-0.04 s of CPU that a ``gaitscope process`` spent holding
the GIL while the recording was read (issue 11 C21), to write one local file. For a local
path that class opens a ``FileOutputStream`` and hands it to the engine,
``pyarrow._parquet.ParquetWriter``, which opens the same stream itself when given the path.
:func:`parquet_writer` calls that engine directly, with the options the public class passes
it (:data:`PUBLIC_DEFAULTS` for those we do not set): the same writer, the same bytes.

The engine is a private name of pyarrow. Should it be missing or refuse these arguments (a
pyarrow whose engine changed), the public writer is used instead, as before;
``tests/exports/test_parquet_writer.py`` checks that both write the same bytes with this
pyarrow.
"""

from __future__ import annotations

from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any

#: The module the writer imports (:mod:`gaitscope.cli._process_command` loads it ahead).
ENGINE_MODULE = "pyarrow._parquet"

#: What ``pyarrow.parquet.ParquetWriter`` gives its engine where the engine's own default
#: differs: format, engine and data page versions, and Snappy, dictionaries and statistics
#: (the engine's ``None`` is no compression); a caller's option replaces them, except the
#: engine version, which the public class fixes (:func:`_engine_writer`).
PUBLIC_DEFAULTS: dict[str, Any] = {
    "version": "2.6",
    "writer_engine_version": "V2",
    "data_page_version": "2.0",
    "compression": "snappy",
    "use_dictionary": True,
    "write_statistics": True,
}
#: Write through the engine (False: through ``pyarrow.parquet.ParquetWriter``; same bytes).
USE_ENGINE = True


def _engine_writer(path: Path, schema: Any, options: dict[str, Any]) -> Any | None:
    """pyarrow's engine writing ``path``, or None when this pyarrow has no such engine."""
    try:
        from pyarrow import _parquet
    except ImportError:
        return None
    engine = getattr(_parquet, "ParquetWriter", None)
    if engine is None:
        return None
    try:
        fixed = {"writer_engine_version": PUBLIC_DEFAULTS["writer_engine_version"]}
        return engine(str(path), schema, **{**PUBLIC_DEFAULTS, **options, **fixed})
    except TypeError:  # an engine with other arguments: the public writer knows them
        return None


def _public_writer(path: Path, schema: Any, options: dict[str, Any]) -> Any:
    import pyarrow.parquet as pq

    return pq.ParquetWriter(path, schema, **options)


@contextmanager
def parquet_writer(path: str | Path, schema: Any, **options: Any) -> Iterator[Any]:
    """A writer of ``schema``'s tables to the local file ``path`` (``write_table(table)``),
    closed (its footer written) when the block ends; ``options`` are
    ``pyarrow.parquet.ParquetWriter``'s."""
    path = Path(path)
    writer = _engine_writer(path, schema, options) if USE_ENGINE else None
    if writer is None:
        writer = _public_writer(path, schema, options)
    try:
        yield writer
    finally:
        writer.close()


__all__ = ["ENGINE_MODULE", "PUBLIC_DEFAULTS", "USE_ENGINE", "parquet_writer"]

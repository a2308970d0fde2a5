"""Rendering exports in the workspace folder's scratch area, then handing back the bytes."""

from __future__ import annotations

import contextlib
import io
import shutil
import tempfile
import zipfile
from collections.abc import Iterator
from pathlib import Path

from gaitscope.server.config import Settings


@contextlib.contextmanager
def scratch_folder(settings: Settings) -> Iterator[Path]:
    """A fresh folder inside the scratch area, removed afterwards."""
    settings.scratch_dir.mkdir(parents=True, exist_ok=True)
    folder = Path(tempfile.mkdtemp(prefix="export-", dir=settings.scratch_dir))
    try:
        yield folder
    finally:
        shutil.rmtree(folder, ignore_errors=True)


def zip_files(files: list[Path]) -> bytes:
    """The files in one ZIP archive (flat, by file name)."""
    buffer = io.BytesIO()
    with zipfile.ZipFile(buffer, "w", compression=zipfile.ZIP_DEFLATED) as archive:
        for f in files:
            archive.write(f, arcname=f.name)
    return buffer.getvalue()

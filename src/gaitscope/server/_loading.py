"""Reading recordings for sessions: from a data root, from an upload, from a workspace."""

from __future__ import annotations

import os
import tempfile
from pathlib import Path
from typing import BinaryIO

from gaitscope.exceptions import GaitScopeError
from gaitscope.readers import detect_device, read
from gaitscope.recording import Recording
from gaitscope.server._paths import safe_file_name
from gaitscope.server._state import AppState

#: Bytes copied at a time while receiving an upload.
CHUNK = 1 << 20


class UploadTooLargeError(GaitScopeError):
    """An upload exceeds the server's limit."""


def read_recording(state: AppState, path: Path, device: str | None) -> Recording:
    """Read ``path`` with the named device, or the detected one among every known device."""
    if device is not None:
        spec = state.device(device)
    else:
        spec = detect_device(path, [s for s, _ in state.devices()])
    return read(path, spec)


def store_upload(state: AppState, name: str, stream: BinaryIO) -> Path:
    """Copy an uploaded file into the upload folder, enforcing the size limit.

    The file keeps its (sanitised) name inside a fresh folder, so uploads never overwrite each
    other and the reader sees the original extension.
    """
    limit = state.settings.upload_limit_bytes
    base = safe_file_name(Path(name or "recording").name, "upload file name")
    folder = state.settings.upload_dir
    folder.mkdir(parents=True, exist_ok=True)
    target = Path(tempfile.mkdtemp(prefix="upload-", dir=folder)) / base
    written = 0
    try:
        with open(target, "wb") as out:
            while chunk := stream.read(CHUNK):
                written += len(chunk)
                if written > limit:
                    raise UploadTooLargeError(
                        f"{base}: the upload exceeds the server's limit of "
                        f"{limit / 1e6:.0f} MB (start the server with a larger --upload-limit)"
                    )
                out.write(chunk)
    except BaseException:
        target.unlink(missing_ok=True)
        os.rmdir(target.parent)
        raise
    return target

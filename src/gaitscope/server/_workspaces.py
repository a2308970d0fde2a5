"""Opening a workspace file into a session (the command line and the File menu share this)."""

from __future__ import annotations

from pathlib import Path

from gaitscope.server._sessions import Session
from gaitscope.server._state import AppState

#: File name ending of workspaces saved by the app.
WORKSPACE_SUFFIX = ".gaitscope.json"


def is_workspace_file(path: Path) -> bool:
    """Whether ``path`` looks like a workspace (by name, or by its JSON ``format`` field)."""
    if path.name.endswith(WORKSPACE_SUFFIX):
        return True
    if path.suffix.lower() != ".json":
        return False
    try:
        head = path.read_text(encoding="utf-8", errors="replace")[:4096]
    except OSError:
        return False
    return '"gaitscope-workspace/' in head


def open_into_session(state: AppState, path: Path) -> Session:
    """Read a workspace and its recording; the session carries its layout and configuration."""
    from gaitscope.workspace import open_workspace

    opened = open_workspace(path)
    ws = opened.workspace
    rec = opened.recording
    session = state.sessions.add(
        rec,
        Path(rec.metadata.source or path).name,
        workspace_layout=ws.layout.to_json(),
        workspace_config=ws.config.model_dump(mode="json"),
        warnings=list(opened.warnings),
    )
    state.device_id = rec.device.id
    return session

"""FastAPI dependencies, as ``Annotated`` aliases used by the route signatures."""

from __future__ import annotations

from typing import Annotated

from fastapi import Depends, Request

from gaitscope.server._sessions import Session
from gaitscope.server._state import AppState
from gaitscope.server.config import Settings


def get_state(request: Request) -> AppState:
    """The server's state."""
    state: AppState = request.app.state.gaitscope
    return state


StateDep = Annotated[AppState, Depends(get_state)]


def get_settings(state: StateDep) -> Settings:
    """The server's settings."""
    return state.settings


SettingsDep = Annotated[Settings, Depends(get_settings)]


def get_session(session_id: str, state: StateDep) -> Session:
    """The session named in the path (404 when unknown)."""
    return state.sessions.get(session_id)


SessionDep = Annotated[Session, Depends(get_session)]

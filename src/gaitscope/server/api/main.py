"""Mounts one router per resource under ``/api``."""

from __future__ import annotations

from fastapi import APIRouter

from gaitscope.server.api.routes import (
    algorithms,
    app_info,
    calibration,
    data,
    devices,
    exports,
    files,
    jobs,
    sessions,
    workspaces,
)

api_router = APIRouter(prefix="/api")
for module in (
    app_info,
    devices,
    algorithms,
    files,
    sessions,
    data,
    jobs,
    exports,
    workspaces,
    calibration,
):
    api_router.include_router(module.router)

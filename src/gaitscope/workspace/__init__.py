"""Workspaces: save and reopen an analysis (source file, processing configuration, layout)."""

from gaitscope.workspace._workspace import OpenedWorkspace, Workspace, open_workspace

__all__ = ["OpenedWorkspace", "Workspace", "open_workspace"]

"""A plugin installed as pip would leave it: a module and a dist-info folder declaring its
entry points (tests of plugin discovery; the caller puts ``folder`` on ``sys.path``)."""

from __future__ import annotations

from pathlib import Path


def install_plugin(folder: Path, module: str, source: str, entry_points: str) -> Path:
    """Write ``module``.py (``source``) and its distribution's metadata and entry points
    (``entry_points``: the text of ``entry_points.txt``) into ``folder``; returns it."""
    (folder / f"{module}.py").write_text(source)
    dist = folder / f"{module}-0.1.dist-info"
    dist.mkdir()
    name = module.replace("_", "-")
    (dist / "METADATA").write_text(f"Metadata-Version: 2.1\nName: {name}\nVersion: 0.1\n")
    (dist / "entry_points.txt").write_text(entry_points)
    return folder

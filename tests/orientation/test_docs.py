"""docs/orientation.md carries every built-in algorithm's parameter table, as generated."""

from __future__ import annotations

from pathlib import Path

from gaitscope.orientation import list_algorithms
from gaitscope.orientation._docs import parameter_table

DOC = Path(__file__).resolve().parents[2] / "docs" / "orientation.md"


def test_every_parameter_table_is_in_the_document() -> None:
    text = DOC.read_text(encoding="utf-8")
    for info in list_algorithms():
        if info.source != "gaitscope":
            continue
        assert parameter_table(info) in text, f"table of {info.name!r} is stale or missing"
        assert f"### {info.name}" in text or f", {info.name}" in text


def test_labels_appear_as_the_gui_shows_them() -> None:
    text = DOC.read_text(encoding="utf-8")
    for info in list_algorithms():
        if info.source == "gaitscope":
            assert f'"{info.label}"' in text, info.name

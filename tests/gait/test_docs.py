"""docs/gait.md carries every built-in algorithm's table as generated, and every parameter."""

from __future__ import annotations

from pathlib import Path

from gaitscope.gait import GaitResult, list_algorithms
from gaitscope.gait._docs import algorithm_table

DOC = Path(__file__).resolve().parents[2] / "docs" / "gait.md"


def test_every_algorithm_table_is_in_the_document() -> None:
    text = DOC.read_text(encoding="utf-8")
    for info in list_algorithms():
        if info.source == "gaitscope":
            assert algorithm_table(info) in text, f"table of {info.name!r} is stale or missing"
            # once, and no stale copy of its parameter table after it (a merge left two)
            start = text.index(algorithm_table(info)) + len(algorithm_table(info))
            following = text[start:].lstrip("\n")
            assert not following.startswith("| parameter |"), f"{info.name}: a stale table"
            assert text.count(f"(`{info.name}`, {info.family}") == 1, f"{info.name}: twice"


def test_every_stride_parameter_is_documented(walk_gait: GaitResult) -> None:
    text = DOC.read_text(encoding="utf-8")
    missing = [name for name in walk_gait.parameters if f"`{name}`" not in text]
    assert not missing, f"document these stride parameters in docs/gait.md: {missing}"


def test_parameter_names_are_unique_within_each_algorithm() -> None:
    """Names may repeat across algorithms (the CLI namespaces them: ``--foot-imu.x``), not
    within one: a configuration maps algorithm -> parameter name -> value."""
    for info in list_algorithms():
        names = [p.name for p in info.params]
        assert len(names) == len(set(names)), f"{info.name}: parameter names repeat"

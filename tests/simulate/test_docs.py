"""docs/simulator.md documents every simulation parameter exactly as declared."""

from __future__ import annotations

from pathlib import Path

from gaitscope.simulate._params import parameter_table

DOC = Path(__file__).resolve().parents[2] / "docs" / "simulator.md"


def test_parameter_table_matches_the_specs() -> None:
    text = DOC.read_text(encoding="utf-8")
    assert parameter_table() in text, (
        "docs/simulator.md's parameter table is out of date; regenerate it with "
        "gaitscope.simulate._params.parameter_table()"
    )

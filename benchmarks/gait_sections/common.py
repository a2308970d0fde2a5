"""What the gait validation's sections share: the Markdown tables, the UNISS groups, the
processed recordings and the parameter grids' keys."""

from __future__ import annotations

import itertools
from functools import cache
from typing import Any

import numpy as np
from tests.gait.datasets import uniss_recording

from gaitscope import process
from gaitscope.pipeline import Result

GROUPS = ("elderly", "stroke")


def table(header: list[str], rows: list[list[Any]]) -> None:
    """Print a Markdown table."""
    print("| " + " | ".join(header) + " |")
    print("|" + "|".join("---" for _ in header) + "|")
    for row in rows:
        print("| " + " | ".join(_cell(c) for c in row) + " |")
    print()


def _cell(value: Any) -> str:
    if isinstance(value, float):
        return (
            "–"
            if not np.isfinite(value)
            else f"{value:.1f}"
            if abs(value) >= 10
            else f"{value:.2f}"
        )
    return str(value)


@cache
def processed(subject: str) -> Result:
    """The UNISS recording of one subject, processed with the defaults."""
    return process(uniss_recording(subject))


Key = tuple[tuple[str, Any], ...]


def _key(params: dict[str, Any]) -> Key:
    return tuple(sorted(params.items()))


def _grid(grid: dict[str, list[Any]]) -> list[dict[str, Any]]:
    return [dict(zip(grid, combo, strict=True)) for combo in itertools.product(*grid.values())]

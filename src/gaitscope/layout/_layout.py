"""The figure layout model: tabs of 1×1 … 3×3 plot grids, each cell an ordered signal list.

Pure data, JSON-serialisable and validated. The JSON form is shared by the CLI (``--layout``),
the web app, figure exports and workspaces::

    {"figures": [{"number": 1, "rows": 2, "cols": 2,
                  "cells": [["right_shank/pitch/kf", "right_shank/pitch/acc"],
                            ["left_shank/pitch/kf"], [], ["trunk/yaw/ekf"]]}]}

Cells are in row-major order. Figure numbers need not be consecutive (the 2014 GUI keeps them
when a figure is deleted: deleting "Figure 2" of three leaves "Figure 1" and "Figure 3").

Layouts are edited in the web app (``web/src/lib/layout.ts``: add and delete figures, resize,
put signals in cells, as the user clicks); this module only checks and reads finished ones.
"""

from __future__ import annotations

import json
from collections.abc import Iterable
from pathlib import Path
from typing import Annotated, Any

from pydantic import (
    BaseModel,
    ConfigDict,
    Field,
    PlainSerializer,
    ValidationError,
    model_validator,
)

from gaitscope._json import parse_json
from gaitscope._validation import describe
from gaitscope._yaml import read_user_text
from gaitscope.exceptions import GaitScopeError

MAX_ROWS = 3
MAX_COLS = 3
#: Messages of the 2014 GUI, kept word for word.
INVALID_DIMENSIONS = "Figure's dimensions are invalid"
MISSING_FIELDS = "You must enter values for all required fields"


class LayoutError(GaitScopeError):
    """An invalid layout or layout operation."""


class Figure(BaseModel):
    """One tab: ``rows`` × ``cols`` cells (row-major), each an ordered list of signal ids."""

    model_config = ConfigDict(
        extra="forbid", frozen=True, json_schema_serialization_defaults_required=True
    )

    #: Left out, the layout numbers it (one above the highest so far); a figure the library
    #: gives back always has one, which the JSON Schema of the output says.
    number: Annotated[int | None, PlainSerializer(lambda n: n, return_type=int)] = Field(
        default=None, ge=1
    )
    rows: int = 1
    cols: int = 1
    cells: tuple[tuple[str, ...], ...] = ((),)

    @model_validator(mode="before")
    @classmethod
    def _default_cells(cls, data: Any) -> Any:
        if isinstance(data, dict) and "cells" not in data:
            rows, cols = data.get("rows", 1), data.get("cols", 1)
            if isinstance(rows, int) and isinstance(cols, int) and rows > 0 and cols > 0:
                data = {**data, "cells": [[] for _ in range(rows * cols)]}
        return data

    @model_validator(mode="after")
    def _check(self) -> Figure:
        try:
            check_dimensions(self.rows, self.cols)
        except LayoutError as exc:
            raise ValueError(f"{exc} ({self.rows}x{self.cols}; rows and cols are 1 to 3)") from None
        if len(self.cells) != self.rows * self.cols:
            raise ValueError(
                f"figure {self.number}: {len(self.cells)} cells for {self.rows}x{self.cols} "
                f"(expected {self.rows * self.cols}, row-major)"
            )
        return self

    @property
    def title(self) -> str:
        """ "Figure 3"."""
        return f"Figure {self.number}"

    def cell(self, row: int, col: int) -> tuple[str, ...]:
        """Signals of the cell at (row, col), 0-based."""
        return self.cells[row * self.cols + col]


def check_dimensions(rows: Any, cols: Any) -> tuple[int, int]:
    """Validate figure dimensions (numbers, or text as typed) with the 2014 GUI's messages.

    The web app checks the same way as the user types (``checkDimensions`` in
    ``web/src/lib/layout.ts``; both run ``tests/layout/dimension_cases.json``).
    """
    if any(v is None or str(v).strip() == "" for v in (rows, cols)):
        raise LayoutError(MISSING_FIELDS)
    try:
        r, c = float(str(rows).strip()), float(str(cols).strip())
    except ValueError:
        raise LayoutError(INVALID_DIMENSIONS) from None
    if not (r.is_integer() and c.is_integer() and 1 <= r <= MAX_ROWS and 1 <= c <= MAX_COLS):
        raise LayoutError(INVALID_DIMENSIONS)
    return int(r), int(c)


class Layout(BaseModel):
    """An unlimited list of figures (tabs)."""

    model_config = ConfigDict(
        extra="forbid", frozen=True, json_schema_serialization_defaults_required=True
    )

    figures: tuple[Figure, ...] = ()

    @model_validator(mode="after")
    def _number(self) -> Layout:
        numbers: list[int] = []
        fixed = []
        for fig in self.figures:
            n = fig.number if fig.number is not None else max(numbers, default=0) + 1
            if n in numbers:
                raise ValueError(f"figure number {n} appears twice")
            numbers.append(n)
            fixed.append(fig if fig.number == n else fig.model_copy(update={"number": n}))
        object.__setattr__(self, "figures", tuple(fixed))
        return self

    # -- construction ----------------------------------------------------------------
    @classmethod
    def default(cls) -> Layout:
        """One empty 1×1 figure, "Figure 1" (what the app starts with)."""
        return cls(figures=(Figure(number=1),))

    @classmethod
    def parse(cls, data: Any, source: str = "layout") -> Layout:
        """Validate a JSON-like mapping; errors name the figure and the problem."""
        try:
            return cls.model_validate(data)
        except ValidationError as exc:
            raise LayoutError(f"{source}: invalid layout: {describe(exc)}") from None

    @classmethod
    def load(cls, path: str | Path) -> Layout:
        """Read a layout JSON file."""
        path = Path(path)
        text = read_user_text(path, "layout file", LayoutError)
        try:
            data = parse_json(text)
        except json.JSONDecodeError as exc:
            raise LayoutError(f"{path}: not valid JSON ({exc})") from None
        return cls.parse(data, str(path))

    def to_json(self) -> dict[str, Any]:
        """The JSON form (cells as lists)."""
        return {
            "figures": [
                {
                    "number": f.number,
                    "rows": f.rows,
                    "cols": f.cols,
                    "cells": [list(c) for c in f.cells],
                }
                for f in self.figures
            ]
        }

    # -- queries ---------------------------------------------------------------------
    def figure(self, number: int) -> Figure:
        """The figure with this number."""
        for f in self.figures:
            if f.number == number:
                return f
        have = ", ".join(str(f.number) for f in self.figures) or "none"
        raise LayoutError(f"there is no Figure {number} (figures: {have})")

    def signal_ids(self) -> list[str]:
        """Every signal id used, in order of first appearance."""
        seen: dict[str, None] = {}
        for f in self.figures:
            for cell in f.cells:
                for sid in cell:
                    seen.setdefault(sid)
        return list(seen)

    def check_signals(self, known: Iterable[str]) -> None:
        """Raise naming the figure and cell of any signal id not in ``known``."""
        known_set = set(known)
        for f in self.figures:
            for k, cell in enumerate(f.cells):
                for sid in cell:
                    if sid not in known_set:
                        raise LayoutError(f"{f.title}, cell {k + 1}: unknown signal id {sid!r}")

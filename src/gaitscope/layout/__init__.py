"""Figure layouts: tabs of 1×1 … 3×3 plot grids holding signal ids."""

from gaitscope.layout._layout import (
    INVALID_DIMENSIONS,
    MAX_COLS,
    MAX_ROWS,
    MISSING_FIELDS,
    Figure,
    Layout,
    LayoutError,
    check_dimensions,
)

__all__ = [
    "INVALID_DIMENSIONS",
    "MAX_COLS",
    "MAX_ROWS",
    "MISSING_FIELDS",
    "Figure",
    "Layout",
    "LayoutError",
    "check_dimensions",
]

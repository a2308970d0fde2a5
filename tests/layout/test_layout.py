"""The figure layout model: dimensions, numbering, cell editing, JSON form."""

from __future__ import annotations

import json

import pytest

from gaitscope.layout import INVALID_DIMENSIONS, MISSING_FIELDS, Layout, LayoutError

EXAMPLE = {
    "figures": [
        {
            "number": 1,
            "rows": 2,
            "cols": 2,
            "cells": [
                ["right_shank/pitch/kf", "right_shank/pitch/acc"],
                ["left_shank/pitch/kf"],
                [],
                ["trunk/yaw/ekf"],
            ],
        }
    ]
}


def test_json_round_trip() -> None:
    layout = Layout.parse(EXAMPLE)
    assert layout.to_json() == EXAMPLE
    assert Layout.parse(json.loads(json.dumps(layout.to_json()))) == layout
    fig = layout.figure(1)
    assert fig.title == "Figure 1"
    assert fig.cell(1, 1) == ("trunk/yaw/ekf",)
    assert layout.signal_ids() == [
        "right_shank/pitch/kf", "right_shank/pitch/acc", "left_shank/pitch/kf", "trunk/yaw/ekf",
    ]  # fmt: skip


def test_numbers_are_optional_and_kept_across_deletions() -> None:
    layout = Layout.parse({"figures": [{"rows": 1}, {"rows": 2, "cols": 2}, {"cols": 3}]})
    assert [f.number for f in layout.figures] == [1, 2, 3]
    assert layout.figure(2).cells == ((), (), (), ())
    after = layout.delete_figure(2)
    assert [f.title for f in after.figures] == ["Figure 1", "Figure 3"]
    assert [f.number for f in after.add_figure(2, 2).figures] == [1, 3, 4]
    assert [f.number for f in layout.figures] == [1, 2, 3]  # operations return new layouts


@pytest.mark.parametrize(
    ("rows", "cols", "message"),
    [
        (0, 1, INVALID_DIMENSIONS),
        (4, 2, INVALID_DIMENSIONS),
        (2, -1, INVALID_DIMENSIONS),
        ("two", 1, INVALID_DIMENSIONS),
        (1.5, 1, INVALID_DIMENSIONS),
        (None, 2, MISSING_FIELDS),
        (2, "", MISSING_FIELDS),
    ],
)
def test_dimension_errors_use_the_2014_messages(rows: object, cols: object, message: str) -> None:
    layout = Layout.parse(EXAMPLE)
    with pytest.raises(LayoutError) as err:
        layout.set_dimensions(1, rows, cols)
    assert str(err.value) == message
    with pytest.raises(LayoutError, match=message):
        layout.add_figure(rows, cols)


def test_resizing_keeps_cells_that_remain() -> None:
    layout = Layout.parse(EXAMPLE).set_dimensions(1, 1, 3)
    assert layout.figure(1).cells == (
        ("right_shank/pitch/kf", "right_shank/pitch/acc"),
        ("left_shank/pitch/kf",),
        (),
    )
    assert Layout.parse(EXAMPLE).set_dimensions(1, 3, 3).figure(1).cell(1, 1) == ("trunk/yaw/ekf",)


def test_add_and_remove_signals_in_several_cells() -> None:
    layout = Layout.parse(EXAMPLE).add_signals(
        1, [0, 2], ["right_shank/pitch/kf", "left_thigh/pitch/kf"]
    )
    fig = layout.figure(1)
    assert fig.cells[0] == ("right_shank/pitch/kf", "right_shank/pitch/acc", "left_thigh/pitch/kf")
    assert fig.cells[2] == ("right_shank/pitch/kf", "left_thigh/pitch/kf")
    removed = layout.remove_signals(1, [0, 2], ["right_shank/pitch/kf"]).figure(1)
    assert removed.cells[0] == ("right_shank/pitch/acc", "left_thigh/pitch/kf")
    assert removed.cells[2] == ("left_thigh/pitch/kf",)
    assert layout.remove_signals(1, [3]).figure(1).cells[3] == ()
    with pytest.raises(LayoutError, match="Figure 1 has cells 0 to 3; got \\[4\\]"):
        layout.add_signals(1, [4], ["x"])
    with pytest.raises(LayoutError, match="select at least one cell"):
        layout.add_signals(1, [], ["x"])


def test_reset_and_missing_figure() -> None:
    layout = Layout.parse(EXAMPLE).add_figure(3, 3).reset()
    assert layout.to_json() == {"figures": [{"number": 1, "rows": 1, "cols": 1, "cells": [[]]}]}
    with pytest.raises(LayoutError, match="there is no Figure 7 \\(figures: 1\\)"):
        layout.delete_figure(7)


@pytest.mark.parametrize(
    ("data", "message"),
    [
        (
            {"figures": [{"rows": 5, "cols": 1}]},
            "figures.0: Value error, Figure's dimensions are invalid",
        ),
        (
            {"figures": [{"rows": 2, "cols": 1, "cells": [[]]}]},
            "1 cells for 2x1 \\(expected 2, row-major\\)",
        ),
        ({"figures": [{"number": 1}, {"number": 1}]}, "figure number 1 appears twice"),
        ({"figures": [{"rows": 1, "colour": "red"}]}, "colour: Extra inputs are not permitted"),
    ],
)
def test_invalid_layouts(data: dict, message: str) -> None:
    with pytest.raises(LayoutError, match=message):
        Layout.parse(data, "my-layout.json")


def test_unknown_signal_ids_name_figure_and_cell() -> None:
    layout = Layout.parse(EXAMPLE)
    with pytest.raises(LayoutError, match="Figure 1, cell 4: unknown signal id 'trunk/yaw/ekf'"):
        layout.check_signals(
            ["right_shank/pitch/kf", "right_shank/pitch/acc", "left_shank/pitch/kf"]
        )

"""The summary as shown: CV and symmetry left out where they mean nothing, one rule for the
CLI, the app and the report (``gaitscope.gait.summary_lines``)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from gaitscope.gait import (
    Table,
    cv_means_something,
    summary_lines,
    symmetry_means_something,
)


def _summary(rows: list[tuple[str, str, int, float, float, float, float, float]]) -> Table:
    """A summary table from (parameter, side, n, mean, sd, cv, si, ratio) rows."""
    names = ["parameter", "side", "n", "mean", "sd", "cv_pct", "symmetry_index_pct",
             "symmetry_ratio"]  # fmt: skip
    columns = {name: [r[k] for r in rows] for k, name in enumerate(names)}
    labels = [p.replace("_", " ").capitalize() for p in columns["parameter"]]
    return Table(
        {
            "parameter": np.array(columns["parameter"], dtype=object),
            "label": np.array(labels, dtype=object),
            "unit": np.array(["deg"] * len(rows), dtype=object),
            "side": np.array(columns["side"], dtype=object),
            "n": np.array(columns["n"], dtype=np.int64),
            **{c: np.array(columns[c], dtype=float) for c in names[3:]},
        }
    )


NAN = math.nan
# gw02.csv's foot turning angle (deg): left −0.924 ± 3.16, right +0.933 ± 1.86; the table's
# CVs are 342 %, 199 % and 7,946 %, its SI +44,255 %. The toe-off angle: both sides negative,
# well away from zero.
GW02 = _summary(
    [
        ("turning_angle", "left", 30, -0.924, 3.16, 342.0, NAN, NAN),
        ("turning_angle", "right", 32, 0.933, 1.86, 199.4, NAN, NAN),
        ("turning_angle", "both", 62, 0.0342, 2.71, 7946.0, 44255.4, -1.01),
        ("toe_off_angle", "left", 30, -32.3, 6.97, 21.6, NAN, NAN),
        ("toe_off_angle", "right", 32, -26.7, 8.07, 30.2, NAN, NAN),
        ("toe_off_angle", "both", 62, -29.4, 8.0, 27.2, -18.9, 0.827),
    ]
)


def test_a_signed_parameter_near_zero_shows_no_cv_and_no_symmetry() -> None:
    turning, toe_off = summary_lines(GW02)
    assert turning.parameter == "turning_angle" and turning.label == "Turning angle"
    assert turning.left is not None and turning.right is not None and turning.both is not None
    assert (turning.left.cv_pct, turning.right.cv_pct, turning.both.cv_pct) == (None,) * 3
    assert turning.symmetry_index_pct is None and turning.symmetry_ratio is None
    # the means and SDs stay: only the ratios that divide by a near-zero mean go
    assert (turning.left.n, turning.left.mean, turning.left.sd) == (30, -0.924, 3.16)
    assert toe_off.left is not None and toe_off.both is not None
    assert (toe_off.left.cv_pct, toe_off.both.cv_pct) == (21.6, 27.2)
    assert (toe_off.symmetry_index_pct, toe_off.symmetry_ratio) == (-18.9, 0.827)


@pytest.mark.parametrize(
    ("mean", "sd", "shown"),
    [
        (1.1, 0.05, True),
        (-32.3, 6.97, True),
        (0.9, 1.9, False),  # within one SD of zero
        (2.0, 2.0, False),  # exactly one SD: |mean| > SD is needed
        (1.2, NAN, True),  # one stride: no SD, nothing hides the (missing) CV
        (1.2, None, True),
        (0.0, NAN, False),
        (NAN, 0.1, False),
        (None, None, False),
    ],
)
def test_the_cv_rule(mean: float | None, sd: float | None, shown: bool) -> None:
    assert cv_means_something(mean, sd) is shown


@pytest.mark.parametrize(
    ("left", "right", "shown"),
    [
        ((1.10, 0.02), (1.15, 0.03), True),
        ((-32.3, 7.0), (-26.7, 8.1), True),
        ((-30.0, 5.0), (30.0, 5.0), False),  # opposite signs: the mean of the means is ~0
        ((-32.3, 7.0), (-1.0, 2.0), False),  # one side within its SD of zero
        ((1.1, 0.02), (NAN, NAN), False),
    ],
)
def test_the_symmetry_rule(
    left: tuple[float, float], right: tuple[float, float], shown: bool
) -> None:
    assert symmetry_means_something(*left, *right) is shown


def test_a_side_without_a_row_or_strides() -> None:
    table = _summary(
        [
            ("arm_swing", "left", 0, NAN, NAN, NAN, NAN, NAN),
            ("arm_swing", "both", 0, NAN, NAN, NAN, NAN, NAN),
            ("stride_time", "right", 1, 1.2, NAN, NAN, NAN, NAN),
            ("stride_time", "both", 1, 1.2, NAN, NAN, NAN, NAN),
        ]
    )
    arm, stride = summary_lines(table)
    assert arm.right is None and arm.left is not None and arm.left.mean is None
    assert not arm.measured
    assert stride.left is None and stride.right is not None and stride.right.sd is None
    assert stride.measured and stride.symmetry_index_pct is None

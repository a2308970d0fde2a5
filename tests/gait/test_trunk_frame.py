"""The trunk frame: its vertical, forward and rate signals are projections on its axes."""

from __future__ import annotations

import numpy as np
import pytest

from gaitscope.gait._inputs import units_from_result
from gaitscope.gait._trunk_frame import trunk_frame
from gaitscope.pipeline import Result


def test_trunk_signals_are_the_projections_on_its_orthonormal_axes(walk: tuple) -> None:
    result: Result = walk[1]
    unit = next(u for u in units_from_result(result).values() if u.segment == "trunk")
    frame = trunk_frame(unit)
    up, fwd, lat = frame.up, frame.forward_axis, frame.lateral_axis
    for a, b in ((up, up), (fwd, fwd), (lat, lat)):
        assert np.allclose(np.sum(a * b, axis=1), 1.0)
    for a, b in ((up, fwd), (up, lat), (fwd, lat)):
        assert np.allclose(np.sum(a * b, axis=1), 0.0, atol=1e-12)
    assert np.allclose(up, frame.gravity / np.linalg.norm(frame.gravity, axis=1)[:, None])
    acc = np.column_stack([unit.axis("acc", a) for a in "xyz"])
    gyr = np.column_stack([unit.axis("gyr", a) for a in "xyz"])
    assert np.allclose(frame.vertical, np.sum(acc * up, axis=1) - 1.0)
    assert np.allclose(frame.forward, np.sum(acc * fwd, axis=1))
    assert np.allclose(frame.yaw_rate, -np.sum(gyr * up, axis=1))
    assert np.allclose(frame.roll_rate, np.sum(gyr * fwd, axis=1))
    assert np.allclose(frame.pitch_rate, np.sum(gyr * lat, axis=1))
    assert np.all(fwd[:, 0] > 0)  # body X made horizontal points forward


@pytest.mark.parametrize("n", [0, 1, 3, 4, 5, 4001])
def test_the_axes_are_copied_in_one_pass_and_any_non_finite_value_is_seen(n: int) -> None:
    from gaitscope.gait._trunk_frame import _finite_copies

    rng = np.random.default_rng(n)
    values = rng.normal(size=(n, 3))
    cx, cy, cz, finite = _finite_copies(values[:, 0], values[:, 1], values[:, 2])
    assert finite
    for copy, column in zip((cx, cy, cz), values.T, strict=True):
        assert copy.flags.c_contiguous and np.array_equal(copy, column)
    for bad in (np.nan, np.inf, -np.inf):
        for row in {0, n // 2, n - 1} if n else set():
            for axis in range(3):
                spoiled = values.copy()
                spoiled[row, axis] = bad
                *_, finite = _finite_copies(spoiled[:, 0], spoiled[:, 1], spoiled[:, 2])
                assert not finite, (bad, row, axis)


def test_a_sensor_the_frame_found_finite_is_usable_where_the_unit_is_valid(walk: tuple) -> None:
    result: Result = walk[1]
    unit = next(u for u in units_from_result(result).values() if u.segment == "trunk")
    scanned = unit.usable(("acc", "gyr"))
    trunk_frame(unit)
    assert unit.cached("finite:acc") is True and unit.cached("finite:gyr") is True
    assert np.array_equal(unit.usable(("acc", "gyr")), scanned)
    assert np.array_equal(scanned, unit.valid)
    spoiled = next(u for u in units_from_result(result).values() if u.segment == "trunk")
    spoiled.acc["y"] = spoiled.acc["y"].copy()  # type: ignore[index]
    spoiled.acc["y"][100:110] = np.nan  # type: ignore[index]
    trunk_frame(spoiled)
    assert spoiled.cached("finite:acc") is None and spoiled.cached("finite:gyr") is True
    assert spoiled.usable(("acc",)).sum() == unit.valid.sum() - 10

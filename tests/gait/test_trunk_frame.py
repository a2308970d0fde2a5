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


def _frame_kernel_by_kernel(unit: object) -> tuple[np.ndarray, ...]:
    """The trunk frame one kernel at a time: each sensor's axes bridged and copied, the
    gravity's smooth low-pass, the projections."""
    from gaitscope.gait._signal import smooth_lowpass_many
    from gaitscope.gait._trunk_frame import GRAVITY_FILTER_HZ, _axes_of, _project

    has_gyr = unit.has("gyr", ("x", "y", "z"))  # type: ignore[attr-defined]
    acc = _axes_of(unit, "acc")  # type: ignore[arg-type]
    gravity = smooth_lowpass_many(acc, GRAVITY_FILTER_HZ, unit.fs, finite=True)  # type: ignore[attr-defined]
    gyr = _axes_of(unit, "gyr") if has_gyr else acc  # type: ignore[arg-type]
    return (*gravity, *_project(acc, gyr, tuple(gravity), has_gyr))


@pytest.mark.parametrize(
    "case",
    ["walk", "no gyroscope", "nan in acc", "nan in gyr", "flat", "short", "one", "empty", "long"],
)
def test_the_frame_in_one_call_is_the_frame_kernel_by_kernel(case: str) -> None:
    """``_trunk_frame`` (finite sensors: copies, gravity and projections in one kernel call)
    equals the kernels one by one on a walk, without a gyroscope, with a NaN in either sensor
    (bridged: the kernels one by one), flat sensors (ties) and recordings too short for the
    gravity's blocks (one sample, none) or longer than one call takes."""
    from gaitscope.gait import GaitUnit
    from gaitscope.gait._trunk_frame import _trunk_frame

    fs = 100.0
    n = {"short": 50, "one": 1, "empty": 0, "long": 20_000}.get(case, 3000)
    rng = np.random.default_rng(n)
    t = np.arange(n) / fs
    acc = np.column_stack([0.1 * np.sin(t), 0.2 * np.cos(3 * t), -1 + 0.3 * np.sin(11 * t)])
    acc += 0.01 * rng.normal(size=(n, 3))
    gyr = 30.0 * rng.normal(size=(n, 3))
    if case == "flat":
        acc[:] = [0.0, 0.0, -1.0]
    if case == "nan in acc":
        acc[n // 2, 1] = np.nan
    if case == "nan in gyr":
        gyr[n // 3, 2] = np.nan

    def unit() -> GaitUnit:
        sensors = {"acc": dict(zip("xyz", acc.T, strict=True))}
        if case != "no gyroscope":
            sensors["gyr"] = dict(zip("xyz", gyr.T, strict=True))
        return GaitUnit("trunk", "Trunk", "center", "trunk", fs, t, **sensors)

    one_call, by_kernel = _trunk_frame(unit()), _frame_kernel_by_kernel(unit())
    got = (*one_call.gravity_axes, one_call.vertical, one_call.forward)
    rates = (one_call.yaw_rate, one_call.roll_rate, one_call.pitch_rate)
    want_rates = by_kernel[5:]
    for g, w in zip(got, by_kernel[:5], strict=True):
        assert g.dtype == w.dtype and np.array_equal(g, w, equal_nan=True)
    if case == "no gyroscope":
        assert rates == (None, None, None)
    else:
        assert all(
            np.array_equal(g, w, equal_nan=True) for g, w in zip(rates, want_rates, strict=True)
        )

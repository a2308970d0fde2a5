"""The linear models' column-major results: the same values as ``apply``, each column one
contiguous block, so the orientation inputs can be the calibrated columns themselves."""

from __future__ import annotations

import numpy as np
import pytest

from gaitscope.calibration import GyroCalibration, calibrate_recording
from gaitscope.calibration.models.ellipsoid import EllipsoidCalibration
from gaitscope.calibration.models.two_point import TwoPointCalibration
from gaitscope.orientation import SegmentSignals
from gaitscope.simulate import simulate

AXES = ("x", "y", "z")


def _raw() -> np.ndarray:
    raw = np.random.default_rng(5).integers(-2000, 2000, size=(1000, 3)).astype(np.float64)
    raw[7, 1] = np.nan
    return raw


def _models() -> list[object]:
    k = np.array([0.0011, -0.0009, 0.00105])
    b = np.array([0.02, -0.01, 0.003])
    s = np.array([[950.0, 12.0, -3.0], [8.0, 1010.0, 5.0], [-2.0, 4.0, 990.0]])
    return [
        TwoPointCalibration(axes=AXES, physical_unit="g", k=k, b=b),
        GyroCalibration(axes=AXES, physical_unit="deg/s", k=1 / k, b=b * 1000),
        EllipsoidCalibration(
            axes=AXES,
            physical_unit="G",
            S=s,
            b=np.array([30.0, -12.0, 4.0]),
            signs=np.array([1.0, -1.0, 1.0]),
            norm=0.5,
        ),
    ]


@pytest.mark.parametrize("model", _models(), ids=lambda m: type(m).__name__)
def test_apply_by_axis_gives_applys_values_in_contiguous_columns(model: object) -> None:
    raw = _raw()
    before = raw.copy()
    expected = model.apply(raw)  # type: ignore[attr-defined]
    got = model.apply_by_axis(raw)  # type: ignore[attr-defined]
    np.testing.assert_array_equal(got, expected)  # to the bit, NaN where apply has NaN
    assert got.shape == (1000, 3)
    assert all(got[:, i].flags.c_contiguous for i in range(3))
    np.testing.assert_array_equal(raw, before)


def test_two_point_and_gyro_columns_are_the_per_axis_formulas() -> None:
    raw = _raw()
    two_point, gyro, _ = _models()
    for i in range(3):
        np.testing.assert_array_equal(
            two_point.apply_by_axis(raw)[:, i],  # type: ignore[attr-defined]
            raw[:, i] * two_point.k[i] + two_point.b[i],  # type: ignore[attr-defined]
        )
        np.testing.assert_array_equal(
            gyro.apply_by_axis(raw)[:, i],  # type: ignore[attr-defined]
            (raw[:, i] - gyro.b[i]) / gyro.k[i],  # type: ignore[attr-defined]
        )


def test_a_gaitwatch_units_orientation_inputs_are_its_calibrated_columns(tmp_path) -> None:  # type: ignore[no-untyped-def]
    path = tmp_path / "walk.sd"
    simulate("gaitwatch", 12.0, seed=2).write(path, format="sd")
    from gaitscope import read

    rec = read(path)
    cal = calibrate_recording(rec)  # the device's shipped set: two-point, gyro, ellipsoid
    shared = 0
    for unit in rec.units:
        for sensor in ("acc", "gyr", "mag"):
            if sensor not in rec.sensors(unit):
                continue
            arr = cal.signal(unit, sensor)
            assert not arr.values.flags.writeable
            given = {a: arr.values[:, i] for i, a in enumerate(arr.axes)}
            signals = SegmentSignals(fs=rec.fs, **{sensor: given})  # type: ignore[arg-type]
            for a, column in given.items():
                assert np.shares_memory(getattr(signals, sensor)[a], column), (unit, sensor, a)
                np.testing.assert_array_equal(getattr(signals, sensor)[a], column)
                shared += 1
    assert shared == 25  # legs acc x, z and gyr y; arms gyr x, y; trunk acc, gyr, mag x, y, z


def test_segment_signals_copy_every_array_some_array_can_still_write() -> None:
    owner = np.arange(30.0).reshape(3, 10).copy()  # owns its memory
    view = owner[1]
    view.setflags(write=False)  # read-only, but its owner is not: copied
    writable = np.arange(10.0)
    strided = np.arange(20.0)[::2]
    strided.setflags(write=False)  # read-only and owning nothing, but not contiguous
    signals = SegmentSignals(fs=100.0, acc={"x": view, "y": writable, "z": strided})
    for a, given in zip(AXES, (view, writable, strided), strict=True):
        assert not np.shares_memory(signals.acc[a], given)  # type: ignore[index]
        np.testing.assert_array_equal(signals.acc[a], given)  # type: ignore[index]
    owner.setflags(write=False)  # now nothing can write the row: shared
    assert np.shares_memory(SegmentSignals(fs=100.0, gyr={"y": owner[1]}).gyr["y"], owner)  # type: ignore[index]
    assert writable.flags.writeable  # the caller's array is left as it was


@pytest.mark.parametrize("model", _models()[:2], ids=lambda m: type(m).__name__)
def test_integer_counts_are_calibrated_without_a_float64_copy(model: object) -> None:
    import tracemalloc

    counts = np.random.default_rng(6).integers(-32768, 32767, size=(200_000, 3)).astype(np.int16)
    expected = model.apply(counts.astype(np.float64))  # type: ignore[attr-defined]
    tracemalloc.start()
    try:
        got = model.apply_by_axis(counts)  # type: ignore[attr-defined]
        _, peak = tracemalloc.get_traced_memory()
    finally:
        tracemalloc.stop()
    np.testing.assert_array_equal(got, expected)  # int16 → float64 is exact either way
    assert peak < 1.25 * got.nbytes  # the result only: no (N, 3) float64 copy of the counts

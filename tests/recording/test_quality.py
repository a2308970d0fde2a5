"""Dead channels and saturation flags."""

from __future__ import annotations

from itertools import pairwise
from pathlib import Path

import numpy as np
import pytest

import gaitscope
from gaitscope.devices import SensorSpec
from gaitscope.recording import Recording
from gaitscope.recording._quality import check_sensor, saturation_mask
from gaitscope.simulate import simulate
from tests.conftest import require

SPEC = SensorSpec(
    axes={"x": {"channel": 1}, "y": {"channel": 2}}, unit="g", adc_range=(-32768, 32767)
)


SPEC_3 = SensorSpec(
    axes={"x": {"channel": 1}, "y": {"channel": 2}, "z": {"channel": 3}}, unit="G", raw_unit="G"
)

SPEC_8 = SensorSpec(axes={a: {"channel": i + 1} for i, a in enumerate("abcdefgh")}, unit="g")
SPEC_8_FLOAT = SensorSpec(
    axes={a: {"channel": i + 1} for i, a in enumerate("abcdefgh")}, unit="G", raw_unit="G"
)


def test_clipped_swing_is_saturated_but_a_still_pose_is_not() -> None:
    t = np.arange(4000) / 200
    swing = (8000 * np.sin(2 * np.pi * 1.0 * t)).astype(np.int32)
    clipped = np.minimum(swing, 6000)  # clipped at 6000 counts near every peak
    pose = np.where(t < 10, 0, 300).astype(np.int32)  # a long still pose at the maximum
    pose = pose + (np.arange(t.size) % 2)
    values = np.column_stack([clipped, pose])
    mask = saturation_mask(values, SPEC)
    np.testing.assert_array_equal(mask[:, 0], clipped == 6000)
    assert not mask[:, 1].any()


def test_a_held_channel_at_its_extremes_is_not_clipped_but_a_long_plateau_is() -> None:
    """A field updated at every fifth sample (x-io's example CSV holds its magnetometer so)
    sits at its extremes for five samples, as at every other value: no clipping. The same
    channel pinned at its top for 40 samples is."""
    t = np.arange(0, 60, 0.05)
    field = np.repeat(30 * np.sin(2 * np.pi * 0.2 * t) + 5 * np.sin(2 * np.pi * 1.3 * t), 5)
    values = np.column_stack([field, field, field])
    values[3000:3040, 1] = field.max() + 2.0  # pinned above every value for 40 samples
    mask = saturation_mask(values, SPEC_3)
    assert not mask[:, 0].any()
    np.testing.assert_array_equal(np.flatnonzero(mask[:, 1]), np.arange(3000, 3040))
    for lower in (True, False):
        np.testing.assert_array_equal(
            saturation_mask(values, SPEC_3, lower_plateaus=lower),
            _reference_saturation(values, SPEC_3, lower),
        )


def test_converter_limits() -> None:
    values = np.column_stack([np.array([0, 5, 32767, 7, -32768] * 20), np.arange(100)])
    mask = saturation_mask(values, SPEC)
    assert mask[:, 0].sum() == 40 and not mask[:, 1].any()


def test_dead_channel_flag() -> None:
    values = np.column_stack([np.full(50, 7), np.arange(50)])
    (flag,) = check_sensor("left_foot", "acc", ("x", "y"), values, SPEC)
    assert flag.kind == "dead_channel" and flag.axes == ("x",)
    assert "constant over the whole recording (x (1) = 7 counts)" in flag.message


def test_dead_channel_flag_states_every_channel_value() -> None:
    """The insole case: every axis stuck, at different values; each value is named."""
    values = np.column_stack([np.zeros(50), np.full(50, 10), np.full(50, -1792)])
    spec = SensorSpec(
        axes={"x": {"channel": "GDY"}, "y": {"channel": "GDX"}, "z": {"channel": "GDZ"}},
        unit="deg/s",
    )
    (flag,) = check_sensor("right_foot", "gyr", ("x", "y", "z"), values, spec)
    assert flag.axes == ("x", "y", "z")
    assert "x (GDY) = 0, y (GDX) = 10, z (GDZ) = -1792 counts" in flag.message


def test_all_nan_axis_is_dead() -> None:
    """A column without a single finite value (an empty magnetometer column) is dead too."""
    values = np.column_stack([np.linspace(0, 1, 50), np.full(50, np.nan), np.linspace(1, 2, 50)])
    (flag,) = check_sensor("trunk", "mag", ("x", "y", "z"), values, SPEC_3)
    assert flag.kind == "dead_channel" and flag.axes == ("y",)
    assert "y (2) = NaN" in flag.message


# -- the one-pass run search gives the flags of the per-level search it replaced ----------------
def _reference_saturation(values: np.ndarray, spec: SensorSpec, lower: bool) -> np.ndarray:
    """The saturation mask written with NumPy only, one level at a time (its first form)."""
    out = np.zeros(values.shape, dtype=bool)
    integer = values.dtype.kind in "iu"
    for i in range(values.shape[1]):
        x = values[:, i]
        if x.size == 0 or x.min() == x.max() or (not integer and not np.isfinite(x).all()):
            continue
        if spec.adc_range is not None:
            a, b = spec.adc_range
            out[:, i] |= (x <= a) | (x >= b)
        lo, hi = float(x.min()), float(x.max())
        if integer and hi - lo < 64:
            continue
        runs = []
        for level in (hi, lo) if lower else (hi,):
            edges = np.diff(np.concatenate([[0], (x == level).astype(np.int8), [0]]))
            starts, stops = np.flatnonzero(edges == 1), np.flatnonzero(edges == -1)
            runs += [(s, e) for s, e in zip(starts, stops, strict=True) if e - s >= 3 and s > 0]
        if not runs:
            continue
        d2 = np.diff(x.astype(np.float64), 2)
        sigma = max(1.4826 * float(np.median(np.abs(d2 - np.median(d2)))), 1.0 if integer else 0.0)
        changes = [k for k in range(1, x.size) if x[k] != x[k - 1]]
        lengths = [b - a for a, b in pairwise(changes)]
        hold = float(np.median(lengths)) if lengths else 1.0  # samples a value is held
        for s, e in runs:
            if abs(float(x[s]) - float(x[s - 1])) > 6.0 * sigma and e - s > 2 * hold:
                out[s:e, i] = True
    return out


def _check_like_the_reference(rec: Recording) -> int:
    """Compare every sensor of ``rec``; return how many channels were compared."""
    compared = 0
    for unit in rec.units:
        for sensor in rec.sensors(unit):
            values = rec.raw(unit, sensor).values
            spec = rec.device.unit(unit).sensors[sensor]  # type: ignore[index]
            for lower in (True, False):
                got = saturation_mask(values, spec, lower_plateaus=lower)
                np.testing.assert_array_equal(got, _reference_saturation(values, spec, lower))
            compared += values.shape[1]
    return compared


def test_saturation_flags_are_the_per_level_searchs_on_synthetic_channels() -> None:
    gen = np.random.default_rng(2)
    t = np.arange(6000) / 200
    columns = []
    for k in range(8):
        swing = 9000 * np.sin(2 * np.pi * (0.5 + 0.2 * k) * t) + gen.normal(0, 30 * k + 1, t.size)
        x = np.clip(swing, -7000 + 500 * k, 6000 - 300 * k)  # clipped at both extremes
        x[: 10 * k] = x.max()  # a plateau from the first sample is never clipping
        x[3000 : 3002 + k] = x.min()  # runs of 2 + k samples at the floor
        columns.append(x)
    ints = np.column_stack(columns).astype(np.int32)
    floats = np.column_stack(columns) / 100.0
    floats[100, 7] = np.nan
    for values, spec in ((ints, SPEC_8), (floats, SPEC_8_FLOAT)):
        for lower in (True, False):
            got = saturation_mask(values, spec, lower_plateaus=lower)
            assert got.any()
            np.testing.assert_array_equal(got, _reference_saturation(values, spec, lower))


def test_saturation_flags_are_the_per_level_searchs_on_a_simulated_recording(
    tmp_path: Path,
) -> None:
    path = tmp_path / "walk.sd"
    simulate("gaitwatch", 120.0, seed=3).write(path, "sd", truth=False)
    assert _check_like_the_reference(gaitscope.read(path)) > 0


def test_saturation_flags_are_the_per_level_searchs_on_the_real_recordings(
    data_dir: Path,
) -> None:
    files = sorted((data_dir / "ecnsole").glob("*.csv"))
    files += sorted((data_dir / "wagyromag_pitch").glob("*.CSV"))[:3]
    if not files:
        pytest.skip(f"no ECnsole or Wagyromag recording in {data_dir}")
    assert sum(_check_like_the_reference(gaitscope.read(require(f))) for f in files) > 0

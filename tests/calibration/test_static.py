"""Quasi-static interval detection."""

from __future__ import annotations

import numpy as np
import pytest

from gaitscope.calibration import detect_static
from gaitscope.exceptions import CalibrationError, ParameterError
from tests.calibration.synthetic import FS, cube_directions, static_poses


def test_finds_every_rest_with_its_level() -> None:
    rng = np.random.default_rng(1)
    dirs = cube_directions()[[4, 21, 10, 15, 12, 13]]
    unit, truth = static_poses(dirs, rest_s=2.0, move_s=1.0)
    raw = np.round(unit * 250.0 + 20.0 + rng.normal(0, 2.0, unit.shape))
    found = detect_static(raw, FS)
    assert len(found) == len(truth)
    for iv, (start, stop), d in zip(found, truth, dirs, strict=True):
        # the window (0.5 s) trims at most a quarter second at each edge
        assert start <= iv.start <= start + 0.3 * FS
        assert stop - 0.3 * FS <= iv.stop <= stop
        np.testing.assert_allclose(iv.level, d * 250.0 + 20.0, atol=1.0)
    assert len({iv.position for iv in found}) == 6


def test_repeated_poses_share_a_position() -> None:
    dirs = cube_directions()[[4, 21, 4]]
    unit, _ = static_poses(dirs)
    raw = unit * 250.0 + np.random.default_rng(2).normal(0, 1.0, unit.shape)
    found = detect_static(raw, FS)
    assert [iv.position for iv in found] == [0, 1, 0]


def test_short_rests_are_dropped_and_thresholds_configurable() -> None:
    dirs = cube_directions()[[4, 21]]
    unit, _ = static_poses(dirs, rest_s=0.6)
    raw = unit * 250.0 + np.random.default_rng(3).normal(0, 1.0, unit.shape)
    assert detect_static(raw, FS) == []
    assert len(detect_static(raw, FS, params={"min_duration_s": 0.3})) == 2
    # an absolute threshold far above the movement makes everything one rest
    assert len(detect_static(raw, FS, params={"threshold": 1e6})) == 1


def test_irregular_time_stamps() -> None:
    dirs = cube_directions()[[4, 21, 10]]
    unit, truth = static_poses(dirs, rest_s=2.0)
    raw = unit * 250.0 + np.random.default_rng(4).normal(0, 1.0, unit.shape)
    time = np.arange(raw.shape[0]) / FS
    time[len(time) // 2 :] += 0.2  # one gap
    assert len(detect_static(raw, time=time)) == len(truth)


def test_saturated_samples_are_never_static() -> None:
    raw = np.full((500, 1), 32767.0)
    assert detect_static(raw, FS, adc_range=(-32768, 32767)) == []


def test_bad_input_is_named() -> None:
    with pytest.raises(CalibrationError, match="NaN"):
        detect_static(np.array([[1.0], [np.nan], [1.0]]), FS)
    with pytest.raises(CalibrationError, match="either the sampling rate fs or the sample times"):
        detect_static(np.zeros((10, 3)))
    with pytest.raises(ParameterError, match="window_s"):
        detect_static(np.zeros((10, 3)), FS, params={"window_s": -1})

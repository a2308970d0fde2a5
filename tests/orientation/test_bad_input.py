"""Bad input gives one clear error naming it; NaN and zero-norm samples are skipped."""

from __future__ import annotations

import numpy as np
import pytest

from gaitscope.exceptions import GaitScopeError, ParameterError
from gaitscope.orientation import SegmentSignals, apply, estimate, estimate_angle, list_algorithms
from tests.orientation.motion import static

THREE_D = [a.name for a in list_algorithms(kind="orientation") if a.source == "gaitscope"]

N = 300


def imu() -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    m = static(10.0, 5.0, -5.0, n=N)
    return m.gyr.copy(), m.acc.copy(), m.mag.copy()


@pytest.mark.parametrize("fs", [0, -100.0, float("nan"), "fast"])
def test_bad_sampling_rate(fs: object) -> None:
    gyr, acc, mag = imu()
    with pytest.raises(ParameterError, match="sampling rate fs must be"):
        estimate("madgwick", fs=fs, gyr=gyr, acc=acc, mag=mag)  # type: ignore[arg-type]
    with pytest.raises(ParameterError, match="sampling rate fs must be"):
        estimate_angle("int", fs=fs, rate=np.zeros(N))  # type: ignore[arg-type]
    with pytest.raises(ParameterError, match="sampling rate fs must be"):
        SegmentSignals(fs=fs, gyr={"y": np.zeros(N)})  # type: ignore[arg-type]


def test_mismatched_lengths() -> None:
    gyr, acc, mag = imu()
    with pytest.raises(GaitScopeError, match="acc has 299 samples but gyr has 300"):
        estimate("ekf", fs=100, gyr=gyr, acc=acc[1:], mag=mag)
    with pytest.raises(GaitScopeError, match="angle has 10 samples but rate has 300"):
        estimate_angle("kf", fs=100, rate=np.zeros(N), angle=np.zeros(10))
    with pytest.raises(GaitScopeError, match="gyr y has 5 samples but acc x has 300"):
        SegmentSignals(fs=100, acc={"x": np.zeros(N), "z": np.zeros(N)}, gyr={"y": np.zeros(5)})


def test_wrong_shapes() -> None:
    gyr, acc, _mag = imu()
    with pytest.raises(
        GaitScopeError, match=r"gyr must be an \(N, 3\) array; got shape \(300, 2\)"
    ):
        estimate("vqf", fs=100, gyr=gyr[:, :2], acc=acc)
    with pytest.raises(GaitScopeError, match="axis 'w' is not one of x, y, z"):
        SegmentSignals(fs=100, gyr={"w": np.zeros(3)})
    with pytest.raises(GaitScopeError, match="acc must map components"):
        estimate_angle("acc", fs=100, acc=np.zeros((N, 4)))


def test_unknown_algorithm_parameter_and_range() -> None:
    gyr, acc, _mag = imu()
    with pytest.raises(ParameterError, match="unknown orientation algorithm 'kalman'; known: acc"):
        estimate("kalman", fs=100, gyr=gyr, acc=acc)
    with pytest.raises(ParameterError, match=r"unknown parameter.*gain; known: beta"):
        estimate("madgwick", fs=100, gyr=gyr, acc=acc, gain=0.1)
    with pytest.raises(ParameterError, match=r"'beta' \(Beta\) is -0.1, below the minimum"):
        estimate("madgwick", fs=100, gyr=gyr, acc=acc, beta=-0.1)
    with pytest.raises(ParameterError, match="'kf' is a single-angle algorithm"):
        estimate("kf", fs=100, gyr=gyr, acc=acc)
    with pytest.raises(ParameterError, match="'vqf' is a 3-D algorithm"):
        estimate_angle("vqf", fs=100, rate=np.zeros(N))
    with pytest.raises(ParameterError, match="frame must be 'NED' or 'ENU'"):
        estimate("vqf", fs=100, gyr=gyr, acc=acc, frame="NWU")


def test_missing_inputs_of_estimate_angle() -> None:
    with pytest.raises(GaitScopeError, match=r"'kf' needs rate \(°/s\)"):
        estimate_angle("kf", fs=100, angle=np.zeros(N))
    with pytest.raises(GaitScopeError, match="needs a measured angle"):
        estimate_angle("kf", fs=100, rate=np.zeros(N))
    with pytest.raises(GaitScopeError, match=r"'mag' needs mag \(N, 3\)"):
        estimate_angle("mag", fs=100, acc=np.ones((N, 3)))
    with pytest.raises(GaitScopeError, match="needs acc with components x, y, z; got x, z"):
        estimate_angle("mag", fs=100, acc=np.ones((N, 2)), mag=np.ones((N, 3)))


def test_zero_sensor_is_an_error_dead_sensor_gives_nan_and_zero_samples_are_skipped() -> None:
    gyr, acc, mag = imu()
    with pytest.raises(GaitScopeError, match="accelerometer has zero norm in every sample"):
        estimate("madgwick", fs=100, gyr=gyr, acc=np.zeros_like(acc), mag=mag)
    with pytest.raises(GaitScopeError, match="magnetometer has zero norm in every sample"):
        estimate("ekf", fs=100, gyr=gyr, acc=acc, mag=np.zeros_like(mag))
    # A dead channel (all NaN, as calibration reports it) is not an error: flagged NaN output
    # for a dead accelerometer, a 6-D result for a dead magnetometer.
    for name in THREE_D:
        dead_acc = estimate(name, fs=100, gyr=gyr, acc=np.full_like(acc, np.nan), mag=mag)
        assert np.isnan(dead_acc.quat).all() and dead_acc.flags["skipped"].all()
        dead_mag = estimate(name, fs=100, gyr=gyr, acc=acc, mag=np.full_like(mag, np.nan))
        assert np.isfinite(dead_mag.quat).all() and dead_mag.flags["skipped"].all()
    acc[50] = 0.0
    mag[60] = 0.0
    for name in THREE_D:
        out = estimate(name, fs=100, gyr=gyr, acc=acc, mag=mag)
        assert out.flags["skipped"][[50, 60]].all() and out.flags["skipped"].sum() == 2
        assert np.isfinite(out.quat).all(), name


def test_nan_angle_input_is_flagged_not_spread() -> None:
    rate = np.zeros(N)
    angle = np.full(N, 12.0)
    angle[100:110] = np.nan
    out = estimate_angle("kf", fs=100, rate=rate, angle=angle)
    assert np.isfinite(out).all()
    np.testing.assert_allclose(out[-1], 12.0, atol=1e-6)
    unit = SegmentSignals(fs=100, segment="shank", acc={"x": np.zeros(N), "z": -np.ones(N)},
                          gyr={"y": np.where(np.arange(N) == 5, np.nan, 0.0)})  # fmt: skip
    result = apply("kf", unit)
    assert result.skipped.sum() == 1 and result.skipped[5]
    assert np.isnan(result.angles["pitch"][5]) and np.isfinite(result.angles["pitch"][6:]).all()


def test_segment_signals_are_copied_and_read_only() -> None:
    values = np.zeros(10)
    unit = SegmentSignals(fs=10, gyr={"y": values})
    values[0] = 5.0
    assert unit.axis("gyr", "y")[0] == 0.0
    with pytest.raises(ValueError):
        unit.axis("gyr", "y")[0] = 1.0
    with pytest.raises(GaitScopeError, match="no acc, gyr or mag signals"):
        SegmentSignals(fs=10)

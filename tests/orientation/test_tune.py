"""Parameter tuning with Nelder–Mead against a reference."""

from __future__ import annotations

import itertools

import numpy as np
import pytest

from gaitscope.exceptions import GaitScopeError, ParameterError
from gaitscope.orientation import SegmentSignals, kalman_angle, leg_pitch, tune
from tests.orientation.motion import G, noisy, swing

FS = 100.0


def _legs(seeds: tuple[int, ...]) -> tuple[list[SegmentSignals], list[np.ndarray]]:
    units, refs = [], []
    for seed in seeds:
        m = noisy(swing(n=3000, fs=FS, amplitude=30.0), seed=seed, gyr_bias_dps=(0, 1.5, 0),
                  acc_noise=1.0, gyr_noise_dps=1.0)  # fmt: skip
        acc = m.acc / G
        units.append(SegmentSignals(fs=FS, segment="shank", acc={"x": acc[:, 0], "z": acc[:, 2]},
                                    gyr={"y": m.gyr_dps[:, 1]}))  # fmt: skip
        refs.append(m.euler_deg[:, 1])
    return units, refs


def test_tuned_kf_reaches_the_grid_minimum() -> None:
    units, refs = _legs((1, 2))
    result = tune("kf", units, refs, ["alpha", "beta"], skip=300)
    assert result.rmse <= result.initial_rmse
    assert set(result.tuned) == {"alpha", "beta"} and result.params["yaw_alpha"] == 1000.0

    # An independent grid search with the filter itself (1/4 decade steps).
    def mean_rmse(alpha: float, beta: float) -> float:
        errs = []
        for unit, ref in zip(units, refs, strict=True):
            meas = leg_pitch(unit.axis("acc", "x"), unit.axis("acc", "z"))
            est, _ = kalman_angle(unit.axis("gyr", "y"), meas, FS, alpha, beta)
            errs.append(np.sqrt(np.mean((est[300:] - ref[300:]) ** 2)))
        return float(np.mean(errs))

    grid = [
        mean_rmse(10.0**a, 10.0**b)
        for a, b in itertools.product(np.arange(0, 6.01, 0.25), np.arange(-7, 1.01, 0.25))
    ]
    assert result.rmse <= min(grid) + 0.02
    assert result.rmse == pytest.approx(mean_rmse(result.tuned["alpha"], result.tuned["beta"]))
    assert len(result.per_recording) == 2


def test_tune_a_3d_algorithm_against_quaternions() -> None:
    m = noisy(swing(n=3000, fs=FS, amplitude=20.0), seed=3, gyr_bias_dps=(0.2, 0.2, 0.2))
    unit = SegmentSignals.from_arrays(FS, "trunk", acc=m.acc / G, gyr=m.gyr_dps, mag=m.mag)
    result = tune("madgwick", unit, m.quat, ["beta"], initial={"beta": 0.5}, skip=300)
    assert result.rmse < 0.8 * result.initial_rmse
    assert 0.0 <= result.tuned["beta"] < 0.5


def test_tune_errors() -> None:
    units, refs = _legs((1,))
    with pytest.raises(ParameterError, match="only float parameters can be tuned"):
        tune("gated_kf", units, refs, ["frame_length"])
    with pytest.raises(ParameterError, match="no parameter 'gamma'"):
        tune("kf", units, refs, ["gamma"])
    with pytest.raises(GaitScopeError, match="1 recordings but 2 references"):
        tune("kf", units, [refs[0], refs[0]], ["alpha"])
    with pytest.raises(ParameterError, match="name at least one parameter"):
        tune("kf", units, refs, [])

"""One-axis accelerometer two-point fit."""

from __future__ import annotations

import numpy as np
import pytest

from gaitscope.calibration import fit_two_point
from gaitscope.exceptions import CalibrationError
from tests.calibration.synthetic import FS, static_poses

# left shank of the lab's table: x 4.45e-4 / -5.59, z 4.49e-4 / -5.36 (a = k·raw + b)
K = np.array([4.45e-4, 4.49e-4])
B = np.array([-5.59, -5.36])


def _session(dirs_xz: list[tuple[float, float]], seed: int = 0, noise: float = 6.0):  # type: ignore[no-untyped-def]
    """Leg unit in the sagittal plane: (x, z) specific force in g → raw counts (inverse model)."""
    d = np.array([[x, 0.0, z] for x, z in dirs_xz])
    unit, rests = static_poses(d, rest_s=2.0, move_s=1.0)
    a = unit[:, [0, 2]]
    raw = np.round((a - B) / K + np.random.default_rng(seed).normal(0, noise, a.shape))
    return raw, rests


def test_recovers_gain_and_offset_of_both_axes() -> None:
    # x up, x down, z up, z down (a shank lying on a table, turned through the four poses)
    raw, _ = _session([(1, 0), (-1, 0), (0, 1), (0, -1)])
    cal = fit_two_point(raw, FS, axes=("x", "z"))
    np.testing.assert_allclose(cal.k, K, rtol=1e-3)
    np.testing.assert_allclose(cal.b, B, atol=1e-3 * 2)  # 0.1 % of the ±1 g range
    assert cal.quality is not None and cal.quality.residual_rms is not None
    assert cal.quality.residual_rms < 0.005
    np.testing.assert_allclose(
        cal.apply((np.array([[0.3, -0.7]]) - B) / K), [[0.3, -0.7]], atol=1e-3
    )


def test_axis_sign_goes_into_the_gain() -> None:
    """An axis whose counts fall when it points up (sign -1) gets a negative k."""
    raw, _ = _session([(1, 0), (-1, 0), (0, 1), (0, -1)])
    flipped = raw.copy()
    flipped[:, 0] = -raw[:, 0]
    cal = fit_two_point(flipped, FS, axes=("x", "z"), signs=[-1, 1])
    np.testing.assert_allclose(cal.k, [-K[0], K[1]], rtol=1e-3)
    np.testing.assert_allclose(cal.apply(flipped[:100]).mean(axis=0), [1.0, 0.0], atol=2e-3)


def test_explicit_positions_override_detection() -> None:
    raw, rests = _session([(1, 0), (0.7, 0.7), (-1, 0)])
    cal = fit_two_point(raw[:, :1], FS, axes=("x",), positions={"x": (rests[2], rests[0])})
    np.testing.assert_allclose(cal.k, K[:1], rtol=1e-3)


def test_one_position_is_refused_with_what_to_record() -> None:
    raw, _ = _session([(1, 0)])
    with pytest.raises(CalibrationError, match=r"found 1 static position.*straight down"):
        fit_two_point(raw, FS, axes=("x", "z"))


def test_tilted_positions_are_reported() -> None:
    """x not vertical (60° tilt) in its 'down' pose: the norm check flags it."""
    raw, _ = _session([(1, 0), (-0.5, 0.866), (0, 1), (0, -1)], noise=2.0)
    cal = fit_two_point(raw, FS, axes=("x", "z"))
    assert cal.quality is not None
    assert any("not vertical" in w for w in cal.quality.warnings)
    assert cal.quality.verdict != "good"

"""The BROAD error metric on analytic rotations and against scipy's rotation algebra."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from gaitscope.orientation import euler_to_quat
from gaitscope.validation import angle_rmse, orientation_errors, rmse


def _rot(axis: str, deg: float) -> np.ndarray:
    xyzw = Rotation.from_euler(axis, deg, degrees=True).as_quat()
    return np.roll(xyzw, 1)  # scalar first


@pytest.mark.parametrize("deg", [1.0, 10.0, 45.0, 170.0])
def test_pure_heading_and_pure_inclination_errors(deg: float) -> None:
    ref = euler_to_quat(np.radians(30.0), np.radians(-20.0), np.radians(10.0))
    # An error rotation about the earth's vertical applied on the left: heading only.
    about_z = np.array([np.cos(np.radians(deg) / 2), 0, 0, np.sin(np.radians(deg) / 2)])
    from gaitscope.orientation import quat_multiply

    est = quat_multiply(about_z, ref)
    e = orientation_errors(est[None], ref[None])
    assert e.total[0] == pytest.approx(deg)
    assert e.heading[0] == pytest.approx(deg)
    assert e.inclination[0] == pytest.approx(0.0, abs=1e-5)  # acos near 1: ~1e-8 rad
    # About an earth-horizontal axis: inclination only.
    about_x = np.array([np.cos(np.radians(deg) / 2), np.sin(np.radians(deg) / 2), 0, 0])
    e = orientation_errors(quat_multiply(about_x, ref)[None], ref[None])
    assert e.inclination[0] == pytest.approx(deg)
    assert e.heading[0] == pytest.approx(0.0, abs=1e-6)


def test_total_error_equals_scipys_relative_rotation_angle() -> None:
    rng = np.random.default_rng(0)
    est = Rotation.random(500, random_state=rng)
    ref = Rotation.random(500, random_state=rng)
    q_est = np.roll(est.as_quat(), 1, axis=1) * rng.choice([-1, 1], size=(500, 1))
    q_ref = np.roll(ref.as_quat(), 1, axis=1)
    e = orientation_errors(q_est, q_ref)
    np.testing.assert_allclose(e.total, np.degrees((est * ref.inv()).magnitude()), atol=1e-6)
    # Heading and inclination split the error: both bounded by the total.
    assert np.all(e.heading <= e.total + 1e-9) and np.all(e.inclination <= e.total + 1e-9)


def test_rmse_ignores_nan_and_uses_the_mask() -> None:
    assert rmse([3.0, 4.0, np.nan]) == pytest.approx(np.sqrt(12.5))
    assert rmse([3.0, 4.0, 100.0], mask=[True, True, False]) == pytest.approx(np.sqrt(12.5))
    assert np.isnan(rmse([np.nan]))
    assert angle_rmse([1.0, 2.0], [1.0, 4.0]) == pytest.approx(np.sqrt(2.0))
    q = _rot("x", 5.0)
    e = orientation_errors(np.vstack([q, [np.nan] * 4]), np.vstack([_rot("x", 0.0)] * 2))
    assert e.rmse()["total"] == pytest.approx(5.0)

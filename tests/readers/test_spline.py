"""The numba not-a-knot spline equals scipy's CubicSpline (MATLAB's interp1 'spline')."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.interpolate import CubicSpline

from gaitscope.readers._spline import not_a_knot_spline


@pytest.mark.parametrize("n", [4, 5, 9, 300, 24_000])
def test_matches_scipy_on_irregular_knots(n: int) -> None:
    rng = np.random.default_rng(n)
    x = np.cumsum(rng.uniform(0.5, 1.5, n))
    y = np.sin(x / 3.0) * 500 + rng.normal(0, 5, n)
    t = np.linspace(x[0] - 2.0, x[-1] + 2.0, 5 * n)
    ref = CubicSpline(x, y)(np.clip(t, x[0], x[-1]))
    np.testing.assert_allclose(not_a_knot_spline(x, y, t), ref, rtol=1e-10, atol=1e-9)


def test_passes_through_the_knots_and_reproduces_cubics() -> None:
    x = np.array([0.0, 0.7, 1.1, 2.5, 3.0, 4.2])
    cubic = 2.0 * x**3 - x**2 + 0.5 * x - 3.0
    t = np.linspace(0.0, 4.2, 101)
    np.testing.assert_allclose(not_a_knot_spline(x, cubic, x), cubic, atol=1e-12)
    # A not-a-knot spline is exact for any cubic.
    np.testing.assert_allclose(
        not_a_knot_spline(x, cubic, t), 2 * t**3 - t**2 + 0.5 * t - 3, atol=1e-9
    )

"""The ``none`` model: each value times its axis's sign and the unit factor, as NumPy does."""

from __future__ import annotations

import numpy as np
import pytest

from gaitscope.calibration.models.identity import IdentityCalibration, unit_factor


@pytest.mark.parametrize("signs", [(1, -1, 1), (-1, -1, -1), ()])
def test_the_three_axes_are_the_products_numpy_takes(signs: tuple[int, ...]) -> None:
    rng = np.random.default_rng(len(signs))
    raw = rng.normal(scale=20.0, size=(5000, 3))
    raw[7, 1], raw[9, 2], raw[11, 0] = np.nan, np.inf, -0.0
    cal = IdentityCalibration(axes=("x", "y", "z"), raw_unit="m/s^2", physical_unit="g",
                              signs=signs)  # fmt: skip
    f = unit_factor("m/s^2", "g")
    want = raw * (f * np.asarray(signs, dtype=np.float64)) if signs else raw * f
    got = cal.apply(raw)
    assert got.dtype == np.float64 and got.shape == raw.shape and got.flags.c_contiguous
    assert np.array_equal(np.signbit(got), np.signbit(want))
    assert np.array_equal(got, want, equal_nan=True)
    strided = np.asfortranarray(raw)  # not C-contiguous: NumPy's column products
    assert np.array_equal(cal.apply(strided), want, equal_nan=True)

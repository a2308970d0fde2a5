"""Hampel spike detection and the sliding-window median behind it."""

from __future__ import annotations

import numpy as np
import pytest

from gaitscope.recording import hampel_mask
from gaitscope.recording._spikes import _moving_median


@pytest.mark.parametrize("half", [1, 3, 5])
def test_moving_median_matches_numpy(half: int) -> None:
    rng = np.random.default_rng(half)
    for n in (1, 2, 7, 50, 333):
        x = rng.integers(-4, 5, n).astype(float)  # many ties
        expected = [np.median(x[max(0, i - half) : i + half + 1]) for i in range(n)]
        np.testing.assert_array_equal(_moving_median(x, half), expected)


def test_isolated_spikes_are_found_and_nothing_else() -> None:
    rng = np.random.default_rng(0)
    t = np.arange(6000) / 66.7
    x = 600 * np.sin(2 * np.pi * 0.2 * t) + rng.normal(0, 3, t.size)
    where = np.array([100, 1500, 1501, 4000, 5999])
    x[where] += np.array([400, -350, -360, 250, 300])
    flagged = np.flatnonzero(hampel_mask(x))
    np.testing.assert_array_equal(flagged, where)


def test_flat_quantised_signal_has_no_spikes() -> None:
    x = np.repeat([10.0, 11.0, 10.0, 11.0], 500)
    assert not hampel_mask(x).any()


def test_floor_ignores_single_count_steps() -> None:
    x = np.zeros(400)
    x[::50] = 1.0  # isolated one-count blips in a clean quantised signal
    x[200] = 40.0
    assert np.flatnonzero(hampel_mask(x)).size > 1
    np.testing.assert_array_equal(np.flatnonzero(hampel_mask(x, floor=1.0)), [200])

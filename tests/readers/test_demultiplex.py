"""Demultiplexing a channel that carries several axes: each value goes to the first range
(in the description's order) holding it, in stream order; the rest are dropped. Checked
against the rule written out with NumPy masks, one range after the other."""

from __future__ import annotations

import numpy as np
import pytest

from gaitscope.devices import Multiplexed
from gaitscope.readers._multiplex import demultiplex


def _by_masks(v: np.ndarray, spec: Multiplexed) -> tuple[dict[str, np.ndarray], int]:
    assigned = np.zeros(v.shape[0], dtype=bool)
    out = {}
    for rule in spec.ranges:
        sel = np.ones(v.shape[0], dtype=bool)
        if rule.min is not None:
            sel &= v >= rule.min
        if rule.max is not None:
            sel &= v < rule.max
        sel &= ~assigned
        assigned |= sel
        out[rule.axis] = np.flatnonzero(sel)
    return out, int((~assigned).sum())


@pytest.mark.parametrize(
    "ranges",
    [
        [  # GaitWatch-like: three value bands, offsets, a gap and values above every band
            {"axis": "x", "max": 1000, "offset": 0.0},
            {"axis": "y", "min": 1000, "max": 2000, "offset": -1500.0},
            {"axis": "z", "min": 2000, "max": 3000, "offset": -2500.0},
        ],
        [  # overlapping ranges (the first one wins), an unbounded one that takes NaN too
            {"axis": "x", "min": 0, "max": 1000},
            {"axis": "y"},
            {"axis": "z", "min": 500},
        ],
    ],
)
def test_each_value_goes_to_the_first_range_holding_it(ranges: list[dict]) -> None:
    rng = np.random.default_rng(5)
    stream = rng.integers(-100, 4000, 20_000).astype(np.float64)
    stream[::97] = np.nan
    time = np.arange(stream.shape[0]) / 200.0
    spec = Multiplexed.model_validate({"channel": 23, "ranges": ranges})
    result = demultiplex(stream, time, spec)
    expected, dropped = _by_masks(stream, spec)
    assert result.n_dropped == dropped
    for rule in spec.ranges:
        idx = expected[rule.axis]
        np.testing.assert_array_equal(result.native_index[rule.axis], idx)
        np.testing.assert_array_equal(result.native[rule.axis].time, time[idx])
        np.testing.assert_array_equal(result.native[rule.axis].values, stream[idx] + rule.offset)
    assert sum(len(i) for i in expected.values()) + dropped == stream.shape[0]


def test_an_integer_stream_splits_as_its_float_values() -> None:
    stream = np.array([5, 1500, 2500, 7, 3100, 1999, 2000], dtype=np.int16)
    spec = Multiplexed.model_validate(
        {
            "channel": 1,
            "ranges": [
                {"axis": "x", "max": 1000},
                {"axis": "y", "min": 1000, "max": 2000},
                {"axis": "z", "min": 2000, "max": 3000},
            ],
        }
    )
    result = demultiplex(stream, np.arange(7) / 100.0, spec)
    assert [result.native_index[a].tolist() for a in "xyz"] == [[0, 3], [1, 5], [2, 6]]
    assert result.n_dropped == 1  # 3100

"""What the engine reads off the calibrated sensors before orienting them."""

from __future__ import annotations

import numpy as np

from gaitscope.pipeline._inputs import live_columns


def test_live_columns_is_any_finite_value_per_column() -> None:
    gen = np.random.default_rng(3)
    for n in (0, 1, 2, 50):
        values = gen.normal(size=(n, 6))
        if n:
            values[:, 1] = np.nan  # dead: NaN throughout
            values[0, 2] = np.nan  # NaN first, finite later: live
            values[: n - 1, 3] = np.inf  # only the last value finite: live
            values[:, 4] = -np.inf  # never finite: dead
            values[gen.random((n, 6)) < 0.3] = np.nan
        expected = np.isfinite(values).any(axis=0)
        assert live_columns(values).tolist() == expected.tolist()
        assert live_columns(values.astype(np.float32)).tolist() == expected.tolist()
    assert live_columns(np.full((4, 2), np.nan)).tolist() == [False, False]


def test_a_units_signals_are_built_once_when_two_threads_read_them_together() -> None:
    """The unit's first two algorithms start together on the pool: one build, not two."""
    import threading
    import time

    from gaitscope.orientation import SegmentSignals
    from gaitscope.pipeline._inputs import UnitInputs

    built: list[SegmentSignals] = []

    def make() -> SegmentSignals:
        time.sleep(0.05)  # a build long enough for the other thread to arrive
        signals = SegmentSignals(fs=100.0, gyr={"y": np.arange(10.0)})
        built.append(signals)
        return signals

    inputs = UnitInputs(make)
    got: list[SegmentSignals | None] = []
    start = threading.Barrier(2)

    def read() -> None:
        start.wait()
        got.append(inputs.signals)

    threads = [threading.Thread(target=read) for _ in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert len(built) == 1
    assert got[0] is got[1] is built[0]

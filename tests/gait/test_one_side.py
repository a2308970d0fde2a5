"""One leg's unit alone: its strides across a pause or a freeze are not measured strides."""

from __future__ import annotations

import numpy as np
import pytest

from gaitscope.gait import analyse
from gaitscope.pipeline import Result
from gaitscope.simulate import GroundTruth
from tests.gait.datasets import uniss_dir, uniss_recording
from tests.gait.recordings import subset


def test_a_lone_shank_does_not_measure_strides_across_pauses_and_freezes(
    parkinson: tuple[GroundTruth, Result],
) -> None:
    truth, result = parkinson
    stops = [(a["start_s"], a["stop_s"]) for a in truth.activities
             if a["kind"] in ("pause", "freeze")]  # fmt: skip
    assert len(stops) >= 2
    st = analyse(subset(result.recording, units=("right_shank",))).strides
    measured = ~st["excluded"]
    assert measured.sum() > 20
    spans = [(st["ic_s"][i], st["next_ic_s"][i]) for i in range(len(st))]
    for start, stop in stops:  # every stride containing a whole stop is left out, saying why
        across = [i for i, (a, b) in enumerate(spans) if a <= start and stop <= b]
        assert across, (start, stop)
        for i in across:
            assert not measured[i]
            assert st["reason"][i].startswith("a pause or freeze within it"), st["reason"][i]
    times = st["stride_time"][measured]
    assert times.max() <= 1.54 * np.median(times)


@pytest.mark.skipif(not uniss_dir().is_dir(), reason=f"UNISS-UNIGE data not found at {uniss_dir()}")
def test_a_lone_real_shank_leaves_out_the_stops_between_walkway_passes() -> None:
    """S001's right shank alone: between passes the walker stops and turns; the strides of
    over 1.54 times the median (1.9 and 2.2 s against 0.93 s) were measured before."""
    from gaitscope import process

    rec = subset(uniss_recording("S001"), units=("right_shank",))
    st = analyse(process(rec)).strides
    measured = ~st["excluded"]
    times = st["stride_time"][measured]
    assert measured.sum() >= 50
    assert times.max() <= 1.54 * np.median(times)
    paused = [r for r in st["reason"] if r.startswith("a pause or freeze within it")]
    assert len(paused) >= 2

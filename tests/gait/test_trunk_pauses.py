"""A trunk-only analysis: its steps through quiet standing make no measured stride."""

from __future__ import annotations

import numpy as np

from gaitscope import gait, process
from gaitscope.simulate import simulate
from tests.gait.recordings import subset


def test_a_trunk_s_strides_out_of_quiet_standing_are_not_measured() -> None:
    """A healthy 60 s GaitWatch walker (seed 1) stands for its first 5 s and its last 3 s;
    analysed from the trunk alone, its steps alternate sides by construction, so a stride
    from a step in the standing to the first walking one (3.79 → 6.11 s, twice the 1.14 s
    median) passed as measured and the stride time CV read 11 % (the walker's strides vary
    by about 2 %). No measured stride may hold over half a second of the truth's standing,
    and the measured strides vary as walking does."""
    sim = simulate("gaitwatch", 60.0, seed=1)
    standing = [(a["start_s"], a["stop_s"]) for a in sim.truth.activities if a["kind"] == "stand"]
    assert standing == [(0.0, 5.0), (57.0, 60.0)]
    strides = gait.analyse(process(subset(sim.recording(), units=("trunk",)))).strides
    measured = ~strides["excluded"]
    lo, hi = strides["ic_s"][measured], strides["next_ic_s"][measured]
    for start, stop in standing:
        inside = np.minimum(hi, stop) - np.maximum(lo, start)
        assert (inside < 0.5).all(), (start, stop, lo[inside >= 0.5], hi[inside >= 0.5])
    duration = hi - lo
    assert measured.sum() > 70
    assert np.std(duration, ddof=1) / np.mean(duration) < 0.05

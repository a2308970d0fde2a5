"""The walker's turns are turns while walking: none in calibration manoeuvres or standing."""

from __future__ import annotations

import numpy as np

from gaitscope import gait, process
from gaitscope.simulate import simulate


def test_turns_in_the_calibration_manoeuvres_are_no_walker_s_turns() -> None:
    """A 60 s simulated GaitWatch walk after its calibration manoeuvres (seed 2): the
    manoeuvres rotate the trunk about every axis before the first step, and 18 of the 22
    turns found lay there. Every turn reported overlaps the truth's walking, and each of
    the truth's turns is still found."""
    sim = simulate("gaitwatch", 60.0, seed=2, with_calibration=True)
    acts = sim.truth.activities
    walking = np.array([(a["start_s"], a["stop_s"]) for a in acts if a["kind"] in ("walk", "turn")])
    true_turns = [(a["start_s"], a["stop_s"]) for a in acts if a["kind"] == "turn"]
    assert walking[:, 0].min() > 150.0 and len(true_turns) >= 3  # the manoeuvres come first
    turns = gait.analyse(process(sim.recording())).turns
    start, end = np.asarray(turns["start_s"]), np.asarray(turns["end_s"])
    assert start.shape[0] >= len(true_turns)
    for a, b in zip(start, end, strict=True):
        assert ((walking[:, 0] < b) & (walking[:, 1] > a)).any(), (a, b)
    for a, b in true_turns:
        assert ((start < b) & (end > a)).any(), (a, b)

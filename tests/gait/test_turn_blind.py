"""Without a unit that shows turns, the analysis says its straight walking includes them."""

from __future__ import annotations

from gaitscope.gait import GaitResult, analyse
from gaitscope.gait._analyse import TURN_BLIND
from gaitscope.pipeline import Result
from gaitscope.simulate import GroundTruth
from tests.gait.recordings import subset


def test_shanks_alone_say_their_turns_are_counted_as_straight_walking(
    walk: tuple[GroundTruth, Result],
) -> None:
    truth, result = walk
    assert any(a["kind"] == "turn" for a in truth.activities)  # the walker turns twice
    shanks = analyse(subset(result.recording, units=("right_shank", "left_shank")))
    assert len(shanks.strides) > 40 and not shanks.strides["turning"].any()
    assert "turning strides are counted as straight walking" in TURN_BLIND
    assert TURN_BLIND in shanks.warnings


def test_a_trunk_with_a_gyroscope_shows_the_turns_and_says_nothing(walk_gait: GaitResult) -> None:
    assert walk_gait.strides["turning"].any()
    assert TURN_BLIND not in walk_gait.warnings


def test_steps_without_strides_do_not_speak_of_turning_strides(
    walk: tuple[GroundTruth, Result],
) -> None:
    """A lower-back accelerometer alone: its steps give bouts and cadence but no strides, so
    there are no turning strides to speak of."""
    import dataclasses

    from gaitscope import process
    from gaitscope.gait import GaitConfig, analyse_units, units_from_result

    rec = subset(walk[1].recording, units=("trunk",))
    units = {
        u: dataclasses.replace(g, gyr=None, mag=None)
        for u, g in units_from_result(process(rec)).items()
    }
    gait = analyse_units(units, GaitConfig().resolve())
    assert len(gait.bouts) > 0 and len(gait.strides) == 0
    assert TURN_BLIND not in gait.warnings

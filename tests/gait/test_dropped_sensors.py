"""A sensor a check leaves out (an accelerometer in a wrong unit, a gyroscope no walking
explains) is said once per unit, in one line naming what it costs; no algorithm that then
has nothing to work with adds a line of its own, and a trunk keeps its turns from its
gyroscope (issue 14 §6: a clear message, never a wrong number)."""

from __future__ import annotations

import dataclasses
from functools import cache

import numpy as np
import pytest

from gaitscope import process
from gaitscope.gait import GaitConfig, GaitResult, analyse_units, units_from_result
from gaitscope.gait._analyse import NOTHING_LEFT, TURN_BLIND
from gaitscope.gait._types import GaitUnit
from gaitscope.gait.turns.gyro_vertical import turning_axis
from gaitscope.pipeline import Result
from gaitscope.simulate import GroundTruth, simulate
from tests.gait.recordings import subset

PLAN = GaitConfig().resolve()
#: What an algorithm says when its unit simply lacks a sensor (said no more after a drop).
LACKING = ("which the unit lacks", "needs acc", "needs gyroscope", "no pitch angle",
           "needs a 3-axis accelerometer")  # fmt: skip


def _without_acc(unit: GaitUnit) -> GaitUnit:
    """``unit`` as the reader's ``wrong_unit`` flag leaves it (accelerometer and angles out)."""
    why = f"{unit.label}: its accelerometer's values do not look like m/s^2 … is not used"
    return dataclasses.replace(unit, acc=None, angles={}, orientation=None,
                               dropped={"acc": why})  # fmt: skip


def _truth_turns(truth: GroundTruth) -> list[dict]:
    return [a for a in truth.activities if a["kind"] == "turn"]


def test_a_trunk_without_its_accelerometer_keeps_its_turns(
    walk: tuple[GroundTruth, Result], walk_gait: GaitResult
) -> None:
    """The simulated walker turns three times by 180°: the trunk's gyroscope alone finds
    them, as the accelerometer's vertical does, with the same angles within 2 %."""
    truth, result = walk
    units = units_from_result(result)
    units["trunk"] = _without_acc(units["trunk"])
    gait = analyse_units(units, PLAN)
    ref, got = walk_gait.turns, gait.turns
    assert len(_truth_turns(truth)) == len(ref) == len(got) == 3
    np.testing.assert_allclose(np.abs(got["angle_deg"]), 180.0, rtol=0.05)
    np.testing.assert_allclose(got["angle_deg"], ref["angle_deg"], rtol=0.02)
    np.testing.assert_allclose(got["start_s"], ref["start_s"], atol=0.1)
    assert gait.strides["turning"].sum() == walk_gait.strides["turning"].sum()
    assert TURN_BLIND not in gait.warnings
    (note,) = [w for w in gait.warnings if w.startswith("Center Trunk:")]
    assert "its turns are measured from its gyroscope alone" in note
    assert "no trunk steps (vertical acceleration)" in note and "trunk sway" in note
    assert not [w for w in gait.warnings if any(k in w for k in LACKING)]


def test_the_gyroscope_vertical_is_the_axis_of_a_tilted_turn() -> None:
    """A sensor tilted 20° about its X axis turning about the true vertical: the axis found
    is that vertical in body axes (down, towards +Z), not body Z."""
    fs, t = 100.0, np.arange(0.0, 30.0, 0.01)
    rate = np.where((t > 10) & (t < 12), 90.0, 0.0) + np.where((t > 20) & (t < 22), -90.0, 0.0)
    tilt = np.deg2rad(20.0)
    down = np.array([0.0, -np.sin(tilt), np.cos(tilt)])  # the vertical in the tilted body axes
    gyr = {a: rate * down[i] for i, a in enumerate("xyz")}
    unit = GaitUnit("trunk", "Trunk", "center", "trunk", fs, t, gyr=gyr)
    axis = turning_axis(unit, 1.5, 15.0)
    np.testing.assert_allclose(axis, down, atol=1e-9)


@cache
def _gyro_scaled(unit: str, gain: float) -> GaitResult:
    """A simulated GaitWatch walk (60 s) with ``unit``'s gyroscope at ``gain`` times its rate
    (a wrong full-scale range in the device description)."""
    units = units_from_result(process(simulate("gaitwatch", 60.0, seed=3).recording()))
    scaled = units[unit]
    units[unit] = dataclasses.replace(scaled, gyr={a: gain * v for a, v in scaled.gyr.items()})
    return analyse_units(units, PLAN)


def test_a_dropped_gyroscope_is_said_once_and_nothing_else_speaks_of_it() -> None:
    gait = _gyro_scaled("right_shank", 4.0)
    about = [w for w in gait.warnings if w.startswith("Right Shank:")]
    assert len(about) == 1, about
    (note,) = about
    assert "Its gyroscope is not used, nor the orientation's angles made with it: no shank " \
        "gyroscope events" in note  # fmt: skip
    assert "stride length" in note
    assert not [w for w in gait.warnings if any(k in w for k in LACKING)]
    # the right side's strides come from another unit, its shank's stride length is not given
    assert gait.sources["right"] != "shank_gyro@right_shank"
    st = gait.strides
    right = st["side"] == "right"
    assert not np.isfinite(st["stride_length"][right]).any()


def test_every_unit_dropped_gives_one_message_and_no_number(
    walk: tuple[GroundTruth, Result],
) -> None:
    """Both shanks and the trunk lose their gyroscope and accelerometer: one line per dropped
    sensor, one saying nothing is measured, and no count (not even "0 strides", "0 turns")."""
    rec = subset(walk[1].recording, units=("right_shank", "left_shank", "trunk"))
    units = {
        name: dataclasses.replace(_without_acc(u), gyr=None,
                                  dropped={"acc": f"{u.label}: acc … not used",
                                           "gyr": f"{u.label}: gyr … not used"})
        for name, u in units_from_result(process(rec)).items()
    }  # fmt: skip
    gait = analyse_units(units, PLAN)
    assert NOTHING_LEFT in gait.warnings
    assert not [w for w in gait.warnings if "has an event detector" in w]
    assert not [w for w in gait.warnings if any(k in w for k in LACKING)]
    assert len(gait.warnings) == 2 * 3 + 1, gait.warnings
    assert len(gait.strides) == 0 and len(gait.overall) == 0


def test_no_turn_count_where_no_unit_shows_turns(walk: tuple[GroundTruth, Result]) -> None:
    """Shanks alone: turning strides count as straight (said), and no "Turns 0" is given."""
    from gaitscope.gait import analyse

    shanks = analyse(subset(walk[1].recording, units=("right_shank", "left_shank")))
    assert TURN_BLIND in shanks.warnings
    assert "n_turns" not in list(shanks.overall["name"])
    assert "n_strides" in list(shanks.overall["name"])


@pytest.mark.parametrize("segment", ["shank", "trunk"])
def test_an_undropped_unit_still_says_what_it_lacks(segment: str) -> None:
    """Without a drop, a unit that lacks a sensor is still named by the algorithm that needs
    it (a description without that sensor is not a check's doing)."""
    from gaitscope.gait._dropped import unless_dropped

    t = np.arange(0.0, 1.0, 0.01)
    unit = GaitUnit("u", "U", "center", segment, 100.0, t)
    assert unless_dropped(unit, "U: needs acc") == ["U: needs acc"]
    assert unless_dropped(dataclasses.replace(unit, dropped={"acc": "x"}), "U: needs acc") == []


def test_no_event_detector_is_said_as_such_when_a_unit_also_lost_a_sensor(
    walk: tuple[GroundTruth, Result],
) -> None:
    """Thighs and arms (no unit any event detector runs on), the right thigh's accelerometer
    dropped: the reason is still that no unit has an event detector, not the drop."""
    rec = subset(walk[1].recording, units=("right_thigh", "left_thigh", "left_arm", "right_arm"))
    units = dict(units_from_result(process(rec)))
    units["right_thigh"] = _without_acc(units["right_thigh"])
    gait = analyse_units(units, PLAN)
    assert "no unit of this recording has an event detector (shank, trunk...)" in gait.warnings
    assert NOTHING_LEFT not in gait.warnings


def test_a_shank_without_its_accelerometer_says_its_angles_are_lost(
    walk: tuple[GroundTruth, Result],
) -> None:
    """The right shank's accelerometer dropped: its knee angles go (the left ones stay), and
    its one note says so (leg_angles' own "no pitch angle" note is silenced by the drop)."""
    units = dict(units_from_result(walk[1]))
    units["right_shank"] = _without_acc(units["right_shank"])
    gait = analyse_units(units, PLAN)
    (note,) = [w for w in gait.warnings if w.startswith("Right Shank:")]
    assert "shank and knee angles" in note, note
    assert "its steps are still timed from its gyroscope, less precisely" in note
    st = gait.strides
    right, left = st["side"] == "right", st["side"] == "left"
    assert not np.isfinite(st["knee_rom"][right]).any()
    assert np.isfinite(st["knee_rom"][left]).mean() > 0.5

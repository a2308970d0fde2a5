"""A thigh worn the other way round: its knee values are not reported, and the note says so."""

from __future__ import annotations

import dataclasses

import numpy as np

from gaitscope.gait import GaitConfig, GaitResult, GaitUnit, analyse_units, units_from_result
from gaitscope.gait.parameters.leg_angles import KNEE_PLAUSIBLE_DEG
from gaitscope.pipeline import Result
from gaitscope.simulate import GroundTruth

KNEE = ("knee_flexion_ic", "knee_flexion_swing_peak", "knee_rom")


def _reversed(unit: GaitUnit) -> GaitUnit:
    """The unit turned half a turn about its long axis: X and Y, and so its pitch about Y,
    change sign."""
    assert unit.gyr is not None and unit.acc is not None
    return dataclasses.replace(
        unit, gyr={**unit.gyr, "y": -unit.gyr["y"]}, acc={**unit.acc, "x": -unit.acc["x"]},
        angles={**unit.angles, "pitch": -unit.angles["pitch"]},
    )  # fmt: skip


def test_a_reversed_thigh_gives_no_knee_values_on_its_side(
    walk: tuple[GroundTruth, Result],
) -> None:
    units = dict(units_from_result(walk[1]))
    plan = GaitConfig().resolve()
    before = analyse_units(units, plan)
    units["right_thigh"] = _reversed(units["right_thigh"])
    gait: GaitResult = analyse_units(units, plan)
    st, was = gait.strides, before.strides
    right, left = st["side"] == "right", st["side"] == "left"
    low, high = KNEE_PLAUSIBLE_DEG
    # as worn, every measured knee value lies within the range
    for name in KNEE[:2]:
        v = was[name][np.isfinite(was[name])]
        assert v.size > 40 and ((v >= low) & (v <= high)).all()
    assert np.isfinite(was["knee_flexion_ic"][was["side"] == "right"]).sum() > 20
    for name in (*KNEE, "thigh_pitch_max", "thigh_rom"):
        assert np.isnan(st[name][right]).all(), name
        np.testing.assert_array_equal(st[name][left], was[name][was["side"] == "left"])
    note = [w for w in gait.warnings if "knee flexion" in w]
    measured = int((right & ~st["excluded"]).sum())
    assert note == [f"Right Thigh and Right Shank: {measured} strides with a knee flexion outside "
                    "-30 to 120 deg (not possible in walking) are not reported"]  # fmt: skip
    assert gait.cycles["right/knee_flexion"].values.shape[0] == 0
    assert gait.cycles["left/knee_flexion"].values.shape[0] > 10
    assert not any("knee flexion" in w for w in before.warnings)


def test_a_reversed_thigh_leaves_no_stride_of_its_side_that_happened_to_stay_inside(
    hanging_parkinson: tuple[GroundTruth, Result],
) -> None:
    """The Parkinsonian walker's knee bends little: reversed, a few of its strides stay
    within the range by chance, with wrong values (-27 deg at contact where it is +8); most
    do not, so the side's knee and thigh values are all dropped."""
    # the hanging legs' walk (with the planted legs a reversed thigh's stride keeps a value)
    units = dict(units_from_result(hanging_parkinson[1]))
    units["right_thigh"] = _reversed(units["right_thigh"])
    st = analyse_units(units, GaitConfig().resolve()).strides
    right = st["side"] == "right"
    assert (right & ~st["excluded"]).sum() > 20
    for name in (*KNEE, "thigh_pitch_max", "thigh_pitch_min", "thigh_rom"):
        assert np.isnan(st[name][right]).all(), name

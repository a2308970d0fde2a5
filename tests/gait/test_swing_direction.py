"""A shank whose sagittal rate is reversed (mounted the other way round, or a wrong axis sign in
its device description) gives no events and says why, instead of strides with ~20 % stance."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
from scipy import stats

from gaitscope.gait import GaitConfig, GaitUnit, analyse_units, units_from_result
from gaitscope.gait.events._swing_direction import walking_shape
from gaitscope.pipeline import Result
from gaitscope.simulate import GroundTruth
from tests.gait.datasets import UNISS_SUBJECTS, uniss_dir, uniss_recording
from tests.gait.simulated import trunk_sides

REVERSED = "its sagittal rate turns the wrong way for walking"


def _reversed(unit: GaitUnit) -> GaitUnit:
    """The unit turned half a turn about its long axis: X and Y change sign."""
    assert unit.gyr is not None and unit.acc is not None
    return dataclasses.replace(
        unit, gyr={**unit.gyr, "y": -unit.gyr["y"]}, acc={**unit.acc, "x": -unit.acc["x"]}
    )


def _notes(gait_warnings: tuple[str, ...] | list[str]) -> list[str]:
    return [w for w in gait_warnings if REVERSED in w]


def test_walking_shape_is_the_skewness_and_positive_share_of_the_walking_samples() -> None:
    fs = 100.0
    t = np.arange(3000) / fs
    rate = np.where(t < 10.0, 5.0 * np.sin(t), 300.0 * np.sin(2 * np.pi * t) ** 3 + 50.0)
    rate[2500] = np.nan
    # walking: within 1.5 s of a sample beyond 100 deg/s (every sample from 8.5 s on here)
    fast = np.flatnonzero(np.abs(np.nan_to_num(rate)) > 100.0)
    near = (np.abs(np.arange(3000)[:, None] - fast[None, :]) <= 150).any(axis=1)
    chosen = rate[near & np.isfinite(rate)]
    shape = walking_shape(rate, fs)
    assert shape is not None
    assert shape[0] == pytest.approx(stats.skew(chosen), rel=1e-9)
    assert shape[1] == pytest.approx(np.mean(chosen > 0), rel=1e-12)


def test_too_little_walking_gives_no_verdict() -> None:
    fs = 100.0
    rate = np.zeros(2000)
    rate[1000:1100] = -300.0  # one second fast, 4 s within its margin: under 5 s of walking
    assert walking_shape(rate, fs) is None
    assert walking_shape(np.full(2000, np.nan), fs) is None
    assert walking_shape(np.full(2000, 200.0), fs) is None  # no spread: no shape


def test_a_reversed_simulated_shank_gives_no_strides_and_says_why(
    walk: tuple[GroundTruth, Result],
) -> None:
    units = units_from_result(walk[1])
    shank = units["right_shank"]
    plan = GaitConfig().resolve()
    fine = analyse_units({"right_shank": shank}, plan)
    assert (~fine.strides["excluded"]).sum() > 20 and not _notes(fine.warnings)
    turned = analyse_units({"right_shank": _reversed(shank)}, plan)
    assert len(turned.strides) == 0, "strides from a reversed rate"
    notes = _notes(turned.warnings)
    assert len(notes) == 1 and notes[0].startswith("Right Shank: ")
    assert "no events from it" in notes[0]


needs_uniss = pytest.mark.skipif(
    not uniss_dir().is_dir(), reason=f"UNISS-UNIGE data not found at {uniss_dir()}"
)
#: The post-stroke shanks whose waves are nearly symmetric (skewness +0.13) or never pass
#: 100 deg/s (a paretic leg): reversed, they give no verdict, and keep their strides.
NO_VERDICT = {("S023", "right_shank"), ("S024", "left_shank")}


@needs_uniss
@pytest.mark.parametrize("subject", UNISS_SUBJECTS)
def test_real_shanks_are_never_called_reversed_and_their_reversed_copies_are(
    subject: str,
) -> None:
    from gaitscope import process

    units = units_from_result(process(uniss_recording(subject)))
    plan = GaitConfig().resolve()
    for name in ("right_shank", "left_shank"):
        assert not _notes(analyse_units({name: units[name]}, plan).warnings), (subject, name)
        turned = analyse_units({name: _reversed(units[name])}, plan)
        if (subject, name) in NO_VERDICT:
            assert not _notes(turned.warnings)
        else:
            assert _notes(turned.warnings) and len(turned.strides) == 0, (subject, name)


def test_a_shank_without_a_swing_says_how_fast_it_turned(walk: tuple[GroundTruth, Result]) -> None:
    """A gyroscope in rad/s read as deg/s (57 times too small): the note gives the fastest
    rate, which tells it from a recording without walking."""
    shank = units_from_result(walk[1])["right_shank"]
    assert shank.gyr is not None
    fastest = float(np.nanmax(shank.gyr["y"])) / np.degrees(1.0)  # the raw rate's peak in rad/s
    slow = dataclasses.replace(shank, gyr={**shank.gyr, "y": shank.gyr["y"] / np.degrees(1.0)})
    gait = analyse_units({"right_shank": slow}, GaitConfig().resolve())
    assert len(gait.strides) == 0
    note = next(w for w in gait.warnings if w.startswith("Right Shank: no swing of at least 40"))
    shown = float(note.split("fastest forward rate is ")[1].split(" deg/s")[0])
    assert 0.6 * fastest < shown < 1.1 * fastest  # the low-passed peak: near the raw one
    assert "walking swings a shank at 150–500 deg/s" in note


@needs_uniss
def test_with_one_real_shank_reversed_the_other_side_comes_from_the_lower_back() -> None:
    """UNISS S001, the left shank reversed: no events from it, and the left side's strides
    come from the lower back, whose steps carry their sides; both sides keep their strides
    (the same on a simulated walk: the next test)."""
    from gaitscope import process

    units = dict(units_from_result(process(uniss_recording("S001"))))
    units["left_shank"] = _reversed(units["left_shank"])
    gait = analyse_units(units, GaitConfig().resolve())
    assert gait.sources == {"right": "shank_gyro@right_shank", "left": "trunk_acc@lower_back"}
    assert [n.split(":")[0] for n in _notes(gait.warnings)] == ["Left Shank"]
    st = gait.strides
    for side in ("left", "right"):
        assert ((st["side"] == side) & ~st["excluded"]).sum() >= 40, side


def test_with_one_simulated_shank_reversed_the_other_side_comes_from_the_trunk(
    walk: tuple[GroundTruth, Result],
) -> None:
    """The simulated walk, the left shank reversed: the left side's strides come from the
    trunk, whose steps carry the sides of the truth's contacts (the simulated lower back
    rolls and turns towards the swing side after a contact, as the real ones the trunk's
    sides were set on)."""
    truth, result = walk
    units = dict(units_from_result(result))
    units["left_shank"] = _reversed(units["left_shank"])
    gait = analyse_units(units, GaitConfig().resolve())
    assert gait.sources == {"right": "shank_gyro@right_shank", "left": "trunk_acc@trunk"}
    # every trunk step against the nearest of the truth's contacts (either foot)
    score = trunk_sides(truth, gait)
    assert score.n_matched >= 0.9 * score.n_contacts
    assert score.n_correct >= 0.95 * score.n_matched
    # the left strides are the trunk's, starting at the truth's left contacts
    st = gait.strides
    left = st.where((st["side"] == "left") & ~st["excluded"])
    assert set(left["source"]) == {"trunk_acc@trunk"}
    left_contacts = np.asarray(truth.event_times["left"]["initial_contact"])
    off = np.min(np.abs(left["ic_s"][:, None] - left_contacts[None, :]), axis=1)
    assert len(left) >= 0.8 * len(truth.strides["left"]) and np.mean(off < 0.1) >= 0.95

"""Bad input (issue 14 §6): every case gives a clear message or a warning, never a wrong number;
a stride is either measured or absent with its reason."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from gaitscope import process
from gaitscope.devices import load_device
from gaitscope.exceptions import GaitScopeError, ParameterError
from gaitscope.gait import GaitConfig, GaitUnit, analyse, analyse_units, units_from_result
from gaitscope.pipeline import Result
from gaitscope.simulate import GroundTruth, simulate
from tests.gait.recordings import subset


def test_no_walking_gives_no_strides_and_says_why(walk: tuple[GroundTruth, Result]) -> None:
    truth, result = walk
    stand = next(a for a in truth.activities if a["kind"] == "stand")
    rec = subset(result.recording, np.arange(stand["start"], stand["stop"]))
    gait = analyse(rec)
    assert len(gait.strides) == 0 and len(gait.bouts) == 0
    assert "no walking bout of at least 3 strides found" in gait.warnings
    assert gait.value("n_strides") == 0
    assert np.isnan(gait.mean("stride_time"))


def test_a_single_unit_gives_its_own_side_only(walk: tuple[GroundTruth, Result]) -> None:
    _, result = walk
    rec = subset(result.recording, units=("right_shank",))
    gait = analyse(rec)
    assert gait.sources == {"right": "shank_gyro@right_shank"}
    st = gait.strides
    assert set(st["side"]) == {"right"} and (~st["excluded"]).sum() > 20
    measured = ~st["excluded"]
    assert np.isfinite(st["stride_time"][measured]).all()
    # the other foot is unknown: no step time, no double support (absent, not zero)
    assert np.isnan(st["step_time"]).all() and np.isnan(st["double_support_pct"]).all()
    assert "knee_flexion_ic" not in st  # no thigh


def test_failed_orientation_drops_its_angles_with_a_warning(
    walk: tuple[GroundTruth, Result],
) -> None:
    _, result = walk
    thigh = result.units["right_thigh"]
    kf = thigh.orientation["kf"]
    broken = dataclasses.replace(kf, angles={"pitch": np.full_like(kf.angles["pitch"], np.nan)})
    units = {
        **result.units,
        "right_thigh": dataclasses.replace(thigh, orientation={**thigh.orientation, "kf": broken}),
    }
    broken_result = dataclasses.replace(result, units=units)
    from_kf = {"parameters": {"leg_angles": {"angle_source": "orientation"}}}
    gait = analyse(broken_result, from_kf)
    assert any("Right Thigh: orientation (kf) failed" in w for w in gait.warnings)
    st = gait.strides
    right = (st["side"] == "right") & ~st["excluded"]
    left = (st["side"] == "left") & ~st["excluded"]
    assert np.isnan(st["knee_flexion_ic"][right]).all()
    assert np.isfinite(st["knee_flexion_ic"][left]).all()
    assert "right/knee_flexion" not in gait.cycles and "left/knee_flexion" in gait.cycles
    # the default angles come from the gyroscope and accelerometer, not the failed KF: the
    # warning stays, the knee is measured on both sides
    default = analyse(broken_result)
    assert any("Right Thigh: orientation (kf) failed" in w for w in default.warnings)
    assert np.isfinite(default.strides["knee_flexion_ic"][right]).all()
    assert "right/knee_flexion" in default.cycles


def test_strides_spanning_a_gap_are_dropped_and_counted(walk: tuple[GroundTruth, Result]) -> None:
    _, result = walk
    rec = result.recording
    n = rec.n_samples
    gap = np.arange(n // 2, n // 2 + 60)  # 0.3 s of dropped samples in the middle of a straight
    rec = subset(rec, np.setdiff1d(np.arange(n), gap))
    gait = analyse(rec)
    st = gait.strides
    t0, t1 = result.recording.time[gap[0]], result.recording.time[gap[-1]]
    spanning = (st["ic_s"] < t1) & (st["next_ic_s"] > t0)
    assert spanning.sum() >= 2  # one per side at least
    assert st["excluded"][spanning].all()
    assert all(r.startswith("gap or unusable samples") for r in st["reason"][spanning])
    assert np.isnan(st["stride_time"][spanning]).all()
    assert gait.value("n_excluded") >= spanning.sum()


def test_saturated_gyroscope_during_swing_excludes_the_stride() -> None:
    # A device whose right-shank gyroscope converter clips at about +-250 deg/s: the
    # swing peaks (about 350 deg/s) saturate.
    base = load_device("gaitwatch")
    units = []
    for unit in base.units:
        if unit.id == "right_shank":
            gyr = unit.sensors["gyr"].model_copy(update={"adc_range": (10100.0, 13100.0)})
            unit = unit.model_copy(update={"sensors": {**unit.sensors, "gyr": gyr}})
        units.append(unit)
    device = base.model_copy(update={"units": units})
    sim = simulate(device, 30.0, seed=1)
    assert sim.truth.saturation["right_shank"]["gyr"]["count"] > 0
    gait = analyse(process(sim.recording()))
    st = gait.strides
    right = st["side"] == "right"
    saturated = st["reason"] == "saturated gyroscope (Right Shank) during swing"
    assert saturated.sum() >= 0.75 * right.sum()  # most swings clip (their peaks vary)
    assert not (saturated & (st["side"] == "left")).any()
    assert np.isnan(st["stride_length"][saturated]).all()
    # a stride measured on the right has no saturated sample in its swing
    sat_times = sim.recording().time[sim.truth.saturation["right_shank"]["gyr"]["samples"]]
    for i in np.flatnonzero(right & ~st["excluded"]):
        assert not ((sat_times > st["fc_s"][i]) & (sat_times < st["next_ic_s"][i])).any()
    left = (st["side"] == "left") & ~st["excluded"]
    assert left.sum() > 10  # the other leg is still measured


def test_parameters_out_of_range_are_refused_with_one_message() -> None:
    with pytest.raises(
        ParameterError, match=r"'max_stride_s' \(Longest stride\) is 0.1, below the minimum"
    ):
        GaitConfig.parse({"bouts": {"walking_bouts": {"max_stride_s": 0.1}}})
    with pytest.raises(ParameterError, match="unknown parameter"):
        GaitConfig.parse({"parameters": {"temporal": {"speed": 1}}})
    with pytest.raises(GaitScopeError, match="needs a processed Result or a Recording"):
        analyse("walk.mat")  # type: ignore[arg-type]


def test_a_sagittal_unit_asked_for_3d_stride_length_says_so(
    walk: tuple[GroundTruth, Result],
) -> None:
    _, result = walk
    gait = analyse(result, {"parameters": {"shank_stride_length": {"stride_model": "3d"}}})
    assert any(
        "3-D stride length needs 3-axis acc and gyr; not measured" in w for w in gait.warnings
    )
    assert np.isnan(gait.strides["stride_length"]).all()


def test_implausible_values_are_not_reported() -> None:
    # A shank whose rate swings like walking but whose accelerometer says it leaps: the
    # integrated stride lengths are far beyond 3 m and are dropped with a note.
    fs, n = 100.0, 3000
    t = np.arange(n) / fs
    u = t % 1.0  # 1 stride per second: swing from 0.6 to 1.0, contact at 0, toe off at 0.55
    swing = np.where(u > 0.6, 300.0 * np.sin(np.pi * (u - 0.6) / 0.4) ** 2, 0.0)
    dips = -150.0 * np.exp(-(((u - 0.02) / 0.02) ** 2)) - 200.0 * np.exp(
        -(((u - 0.55) / 0.04) ** 2)
    )
    rate = swing + dips - 30.0 * (u < 0.6)
    # the accelerometer claims a forward lunge of +-15 g within every swing
    lunge = np.where(u > 0.6, 15.0 * np.sin(2 * np.pi * (u - 0.6) / 0.4), 0.0)
    acc = {"x": lunge, "z": np.full(n, -1.0)}
    unit = GaitUnit("right_shank", "Right Shank", "right", "shank", fs, t, acc=acc, gyr={"y": rate})
    gait = analyse_units({"right_shank": unit}, GaitConfig().resolve())
    st = gait.strides
    assert (~st["excluded"]).sum() > 10
    assert np.isnan(st["stride_length"]).all()
    n = int((~st["excluded"]).sum())
    note = (f"Right Shank: {n} strides with a stride length outside 0.05–3 m (not possible in "
            "walking) are not reported")  # fmt: skip
    assert note in gait.warnings, gait.warnings


def test_a_unit_without_the_sensor_a_detector_needs_is_named_in_plain_words() -> None:
    """A shank with only an accelerometer (Daphnet's): no shank events, and the warning names
    the missing sensor in words, not by its code ("needs gyr")."""
    fs, n = 100.0, 2000
    t = np.arange(n) / fs
    acc = {"x": np.zeros(n), "y": np.zeros(n), "z": np.full(n, -1.0)}
    unit = GaitUnit("ankle", "Ankle", "right", "shank", fs, t, acc=acc)
    gait = analyse_units({"ankle": unit}, GaitConfig().resolve())
    assert "Ankle: Shank gyroscope events need a gyroscope, which the unit lacks" in gait.warnings
    assert len(gait.strides) == 0 and gait.sources == {}


def test_trunk_steps_without_a_gyroscope_say_what_comes_of_them(
    walk: tuple[GroundTruth, Result],
) -> None:
    """A lower-back accelerometer alone beside shank units with gyroscopes: the strides come
    from the shanks, and the trunk's steps, whose sides need the trunk's rotation, say that no
    strides are built from them (with the trunk alone: ``test_step_bouts``)."""
    _, result = walk
    rec = subset(result.recording, units=("trunk", "left_shank", "right_shank"))
    units = {
        u: dataclasses.replace(g, gyr=None, mag=None) if g.segment == "trunk" else g
        for u, g in units_from_result(process(rec)).items()
    }
    gait = analyse_units(units, GaitConfig().resolve())
    steps = int(
        ((gait.events["kind"] == "initial_contact") & (gait.events["unit"] == "trunk")).sum()
    )
    assert steps > 40 and len(gait.strides) > 40
    note = (f"Center Trunk: {steps} steps found without a gyroscope, so their sides are "
            "unknown and no strides are built from them")  # fmt: skip
    assert note in gait.warnings, gait.warnings
    assert "n_steps" not in set(gait.overall["name"])


def test_a_stride_across_a_pause_says_so() -> None:
    """The simulated Parkinsonian walker pauses (10.7-17.2 s) and freezes (39.0-43.5 s): the
    strides spanning them last 3-5 median strides and the other foot steps twice inside.
    Their reason names the pause, not a spurious contact; strides of about a median stride
    whose feet do not alternate keep that reason (real walks' turns: UNISS, gaitpdb)."""
    sim = simulate("gaitwatch", 60.0, seed=2, preset="parkinson")
    spans = [(a["start_s"], a["stop_s"]) for a in sim.truth.activities
             if a["kind"] in ("pause", "freeze")]  # fmt: skip
    st = analyse(process(sim.recording())).strides
    paused = [i for i in range(len(st)) if st["reason"][i].startswith("a pause or freeze")]
    assert paused
    for i in paused:
        assert any(st["ic_s"][i] < b and a < st["next_ic_s"][i] for a, b in spans)
    assert not any("do not alternate" in r for r in st["reason"])
    assert "a pause or freeze within it (over twice the median stride), or a missed contact" in (
        set(st["reason"])
    )

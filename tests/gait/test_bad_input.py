"""Bad input (issue 14 §6): every case gives a clear message or a warning, never a wrong number;
a stride is either measured or absent with its reason."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np
import pytest

import gaitscope
from gaitscope import process
from gaitscope.devices import load_device
from gaitscope.exceptions import GaitScopeError, ParameterError
from gaitscope.gait import GaitConfig, GaitUnit, analyse, analyse_units, units_from_result
from gaitscope.pipeline import Result
from gaitscope.recording import Recording, SensorArray
from gaitscope.simulate import GroundTruth, simulate
from tests.gait.recordings import subset
from tests.gait.simulated import HANGING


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
    rate -= np.where(u < 0.6, rate.mean() / np.mean(u < 0.6), 0.0)  # pitch back each stride
    # the accelerometer claims a forward lunge of +-15 g (along the floor) within every swing,
    # read in the shank's frame as it pitches by what the gyroscope integrates to (the two
    # agree on the rotation: the gyroscope keeps gravity still)
    lunge = np.where(u > 0.6, 15.0 * np.sin(2 * np.pi * (u - 0.6) / 0.4), 0.0)
    pitch = np.deg2rad(np.concatenate(([0.0], np.cumsum(0.5 * (rate[1:] + rate[:-1]) / fs))))
    acc = {"x": lunge * np.cos(pitch) + np.sin(pitch), "z": lunge * np.sin(pitch) - np.cos(pitch)}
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


def test_a_stride_far_beyond_the_walker_has_no_length() -> None:
    """The simulated Parkinsonian walker (``gaitscope simulate --preset parkinson --duration
    60``, seed 0) freezes at 36.96-41.46 s; a contact detected in the freeze's trembling ends
    a right "stride" just before it whose integrated length was 3.0 m (the walker's true
    strides: 0.6 m). No stride length beyond 2.5 times the truth's largest stride is
    reported, and a note says which were dropped. (By default the stride is dropped before
    this check, its next stance being the freeze's: the check is asked for alone here.)"""
    # the hanging legs' recording (with the planted legs a stride reaches 0.99 m/s)
    sim = simulate("gaitwatch", 60.0, seed=0, preset="parkinson", **HANGING)
    truth = [s["length_m"] for side in sim.truth.strides.values() for s in side]
    alone = {"parameters": {"shank_stride_length": {"max_next_stance": 1000.0}}}
    for config, note in ((alone, "not a stride of this walker"), (None, "a freeze")):
        result = analyse(process(sim.recording()), config)
        st = result.strides
        length = st["stride_length"][~st["excluded"]]
        assert np.nanmax(length) < 2.5 * max(truth)
        assert np.nanmax(st["gait_speed"][~st["excluded"]]) < 2.5 * 0.35  # the preset's speed
        assert any(note in w for w in result.warnings), result.warnings


@pytest.mark.parametrize("seed", [2, 4])
def test_a_stride_into_a_freeze_has_no_length(seed: int) -> None:
    """The simulated Parkinsonian walker's freezes begin half a second into a stance (seed 4:
    right contact 76.96 s, freeze 79.25-83.75 s, toe off 83.2 s). That stance's mid-stance
    falls in the trembling, where the ankle is not still: the stride before it integrated to
    1.47 m (truth 0.63 m), under 2.5 times the side's median. Every straight stride's reported
    length is within 30 % of the truth's stride it matches (the hanging leg model's straight
    strides: within 13 %), and a note names the strides left without one."""
    sim = simulate("gaitwatch", 120.0, seed=seed, preset="parkinson")
    result = analyse(process(sim.recording()))
    st = result.strides
    errors = []
    for side in ("left", "right"):
        truth = [s for s in sim.truth.strides[side] if not s["turning"]]
        starts = np.array([s["start_s"] for s in truth])
        stops = np.array([s["stop_s"] for s in truth])
        for i in np.flatnonzero((st["side"] == side) & np.isfinite(st["stride_length"])):
            j = int(np.argmin(np.abs(starts - st["ic_s"][i])))
            if abs(starts[j] - st["ic_s"][i]) < 0.15 and abs(stops[j] - st["next_ic_s"][i]) < 0.15:
                errors.append(st["stride_length"][i] / truth[j]["length_m"] - 1)
    assert len(errors) > 40
    assert np.max(np.abs(errors)) < 0.3
    assert any("next stances last over 2 times their own (a stop, a freeze or a missed step)"
               in w for w in result.warnings), result.warnings  # fmt: skip


def test_a_gyroscope_declared_in_rad_s_when_it_reads_deg_s_is_not_used(
    tmp_path: Path, data_dir: Path
) -> None:
    """UNISS S001 read through a copy of its device description whose gyroscopes say rad/s
    (they read deg/s): rates 57 times too large gave 66 turns, a 171° trunk sway and a summary
    from one stride. Each unit's gyroscope is left out with one note naming the unit and the
    likely cause; nothing from it is reported."""
    from tests.conftest import require
    from tests.gait.datasets import UNISS_DEVICE_FILE, uniss_dir

    path = require(uniss_dir() / "S001-dataMIMU.mat")
    text = UNISS_DEVICE_FILE.read_text()
    device = tmp_path / "uniss-rad.yaml"
    device.write_text(text.replace("raw_unit: deg/s, unit: deg/s", "raw_unit: rad/s, unit: deg/s"))
    assert device.read_text() != text
    result = analyse(process(gaitscope.read(path, device)))
    notes = [w for w in result.warnings if "is the gyroscope's unit right" in w]
    assert sorted(w.split(":")[0] for w in notes) == ["Left Shank", "Lower Back", "Right Shank"]
    assert len(result.turns) == 0
    st = result.strides
    for name in ("stride_length", "trunk_roll_rms", "trunk_pitch_rms"):
        assert name not in st.columns or not np.isfinite(st[name]).any(), name


def test_turns_faster_than_people_turn_are_not_reported() -> None:
    """The simulated GaitWatch walk's trunk gyroscope read 8 times too large (a range setting
    mistaken in a device description: below the sustained 2000 °/s a unit's gyroscope is
    dropped at): its three 180° turns (peaks ~140 °/s) would peak near 1,100 °/s. No turn
    faster than 720 °/s is reported, and one note names the unit and the likely cause."""
    # the hanging legs' recording (with the planted legs one stride keeps a roll sway)
    sim = simulate("gaitwatch", 50.0, seed=3, **HANGING)
    units = units_from_result(process(sim.recording()))
    trunk = units["trunk"]
    assert trunk.gyr is not None
    fast = dataclasses.replace(trunk, gyr={a: 8.0 * np.asarray(v) for a, v in trunk.gyr.items()})
    plain = analyse_units(units, GaitConfig().resolve())
    assert len(plain.turns) == 3 and np.all(plain.turns["peak_rate_dps"] < 200)
    result = analyse_units({**units, "trunk": fast}, GaitConfig().resolve())
    assert np.all(result.turns["peak_rate_dps"] <= 720.0)
    notes = [w for w in result.warnings if "people do not turn so fast" in w]
    assert len(notes) == 1 and notes[0].startswith("Center Trunk: 3 turns at up to "), notes
    assert "is the gyroscope's unit right in the device description?" in notes[0]


def test_a_trunk_sway_beyond_30_degrees_is_not_reported() -> None:
    """The simulated GaitWatch walk's trunk rocked by ±70° in roll and in pitch every 1.1 s
    (a 400 °/s wobble, under the 2000 °/s a gyroscope is dropped at), its gyroscope and its
    accelerometer turned with it (they agree: the gyroscope is not dropped for disagreeing
    with gravity): RMS ~50°, which no walker does. No sway is reported, with a note per
    angle; the strides stay."""
    from scipy.spatial.transform import Rotation

    # the hanging legs' recording (with the planted legs one stride keeps a roll sway)
    sim = simulate("gaitwatch", 50.0, seed=3, **HANGING)
    units = units_from_result(process(sim.recording()))
    trunk = units["trunk"]
    assert trunk.gyr is not None and trunk.acc is not None
    w = 2 * np.pi / 1.1
    a = b = np.deg2rad(400.0 / w) * np.sin(w * trunk.time)  # roll a, then pitch b (body axes)
    da = db = np.deg2rad(400.0) * np.cos(w * trunk.time)
    extra = Rotation.from_rotvec(np.column_stack([a, 0 * a, 0 * a])) * Rotation.from_rotvec(
        np.column_stack([0 * b, b, 0 * b]))  # fmt: skip
    pitch_only = Rotation.from_rotvec(np.column_stack([0 * b, b, 0 * b]))
    # the new body's rate: the old rate seen in it, plus the rocking's own rate
    own = pitch_only.inv().apply(np.column_stack([da, 0 * da, 0 * da]))
    own[:, 1] += db
    old_gyr = np.column_stack([trunk.gyr[k] for k in "xyz"])
    old_acc = np.column_stack([trunk.acc[k] for k in "xyz"])
    gyr_xyz = extra.inv().apply(old_gyr) + np.rad2deg(own)
    acc_xyz = extra.inv().apply(old_acc)
    gyr = {k: gyr_xyz[:, i] for i, k in enumerate("xyz")}
    acc = {k: acc_xyz[:, i] for i, k in enumerate("xyz")}
    plain = analyse_units(units, GaitConfig().resolve()).strides
    assert np.nanmax(plain["trunk_roll_rms"]) < 10.0
    result = analyse_units({**units, "trunk": dataclasses.replace(trunk, gyr=gyr, acc=acc)},
                           GaitConfig().resolve())  # fmt: skip
    assert not [w for w in result.warnings if "away from gravity" in w]
    st = result.strides
    assert len(st) == len(plain)
    for name in ("trunk_roll_rms", "trunk_pitch_rms"):
        assert name not in st.columns or not np.isfinite(st[name]).any(), name
    for what in ("roll", "pitch"):
        assert any(f"with a trunk {what} sway outside 0–30 deg" in w for w in result.warnings)


def test_a_unit_whose_gyroscope_is_dropped_reports_no_angle_from_its_orientation(
    walk: tuple[GroundTruth, Result],
) -> None:
    """The right thigh's gyroscope read 57.3 times too large is dropped as impossible; its
    orientation (the KF) integrated the same rates, so no knee or thigh value of the right
    side is reported either (the KF's angles were the fallback without a gyroscope)."""
    units = dict(units_from_result(walk[1]))
    thigh = units["right_thigh"]
    assert thigh.gyr is not None
    units["right_thigh"] = dataclasses.replace(
        thigh, gyr={a: 57.3 * np.asarray(v) for a, v in thigh.gyr.items()}
    )
    result = analyse_units(units, GaitConfig().resolve())
    assert any(w.startswith("Right Thigh: rates up to") for w in result.warnings)
    st = result.strides
    right, left = st["side"] == "right", st["side"] == "left"
    for name in ("knee_flexion_ic", "knee_flexion_swing_peak", "thigh_rom"):
        assert not np.isfinite(st[name][right]).any(), name
        assert np.isfinite(st[name][left & ~st["excluded"]]).all(), name


def test_two_feet_turning_twice_are_two_turns() -> None:
    """Each foot turns twice, the feet overlapping: two turns of about 90 deg, not one turn
    holding all four (a merged turn took the same foot's next turn, averaging the angles)."""
    from gaitscope.gait._types import Turn
    from gaitscope.gait._walker_turns import walker_turns

    t = np.arange(0.0, 20.0, 0.01)
    feet = {s: GaitUnit(f"{s}_foot", f"{s.title()} Foot", s, "foot", 100.0, t,
                        gyr={"z": np.zeros_like(t)}) for s in ("left", "right")}  # fmt: skip
    turns = [
        Turn(10.0, 12.0, 90.0, 100.0, "left_foot", "foot_heading"),
        Turn(10.5, 12.5, 92.0, 100.0, "right_foot", "foot_heading"),
        Turn(13.0, 15.0, 90.0, 100.0, "left_foot", "foot_heading"),
        Turn(13.5, 15.5, 88.0, 100.0, "right_foot", "foot_heading"),
    ]
    merged = walker_turns(turns, {u.unit: u for u in feet.values()}, gap_s=1.1)
    assert [(m.start_s, m.end_s, m.angle_deg) for m in merged] == [(10.0, 12.5, 91.0),
                                                                    (13.0, 15.5, 89.0)]  # fmt: skip


@pytest.mark.parametrize("kind", ["dropped", "nan"])
def test_knee_angles_beside_a_gap_are_right_or_absent(
    hanging_walk: tuple[GroundTruth, Result], kind: str
) -> None:
    """0.3 s of samples dropped (or NaN) in a straight: with samples dropped, a measured stride
    beside the gap had a knee 7 deg off at contact (its mid-stance's tilt window integrated the
    rate across the 0.3 s time step). Every measured
    steady stride's knee at contact and peak in swing is now within 2 deg of the truth, or
    absent. (The hanging legs' walk: with the planted legs a stride beside the gap has its
    knee at contact 2.3 deg off.)"""
    truth, result = hanging_walk
    rec = result.recording
    n = rec.n_samples
    gap = np.arange(n // 2, n // 2 + 60)
    if kind == "dropped":
        rec = subset(rec, np.setdiff1d(np.arange(n), gap))
    else:
        sensors = {}
        for u in rec.units:
            for s in rec.sensors(u):
                raw = rec.raw(u, s)
                values = np.asarray(raw.values, dtype=float).copy()
                values[gap] = np.nan
                sensors[(u, s)] = SensorArray(u, s, raw.axes, values, raw.raw_unit)
        meta = dataclasses.replace(rec.metadata, sha256=rec.metadata.sha256 + "-nan-gap")
        rec = Recording(rec.device, rec.time, sensors, meta, rec.fs)
    st = analyse(process(rec)).strides
    checked = 0
    for side in ("left", "right"):
        steady = [s for s in truth.strides[side] if s["steady"]]
        starts = np.array([s["start_s"] for s in steady])
        for i in np.flatnonzero((st["side"] == side) & ~st["excluded"]):
            j = int(np.argmin(np.abs(starts - st["ic_s"][i])))
            true = steady[j]
            if abs(true["start_s"] - st["ic_s"][i]) > 0.15:
                continue  # not a steady stride of the truth (starting, turning)
            for name in ("knee_flexion_ic", "knee_flexion_swing_peak"):
                if np.isfinite(st[name][i]):
                    assert abs(st[name][i] - true[f"{name}_deg"]) < 2.0, (side, st["ic_s"][i], name)
                    checked += 1
    assert checked > 60

"""The signal catalogue: ids, the 2014 display names, groups, units and derived signals."""

from __future__ import annotations

import numpy as np
import pytest

import gaitscope
from gaitscope.pipeline import GROUPS, Result, process


@pytest.fixture(scope="module")
def result(gaitwatch_rec: gaitscope.Recording) -> Result:
    return process(gaitwatch_rec)


@pytest.mark.parametrize(
    ("sid", "name", "group", "unit"),
    [
        ("right_shank/acc/x/raw", "Acceleration(X axis)-Right Shank", "Raw data", "counts"),
        ("right_shank/acc/x/cal", "Acceleration(X axis)-Right Shank-C", "Calibrated", "g"),
        ("right_shank/gyr/y/cal", "Ang.Rate(Y axis)-Right Shank-C", "Calibrated", "deg/s"),
        ("trunk/mag/x/raw", "Mag.Field(X axis)-Center Trunk", "Raw data", "counts"),
        ("trunk/mag/x/cal", "Mag.Field(X axis)-Center Trunk-C", "Calibrated", "G"),
        ("right_shank/pitch/kf", "Pitch-KF-Right Shank", "Orientation", "deg"),
        ("right_arm/pitch/hpf", "Pitch-HPF-Right Arm", "Orientation", "deg"),
        ("right_arm/roll/int", "Roll-A.Int-Right Arm", "Orientation", "deg"),
        ("trunk/yaw/ekf", "Yaw-EKF-Center Trunk", "Orientation", "deg"),
        ("trunk/yaw/double_kf", "Yaw-Double KF-Center Trunk", "Orientation", "deg"),
        ("left_knee/flexion/kf", "Flexion-KF-Left Knee", "Orientation", "deg"),
    ],
)
def test_ids_names_groups_units(result: Result, sid: str, name: str, group: str, unit: str) -> None:
    s = result.signal(sid)
    assert (s.name, s.group, s.unit) == (name, group, unit)
    assert s.values.shape == result.recording.time.shape


def test_groups_are_in_the_2014_order(result: Result) -> None:
    groups = [s.group for s in result.signals.values()]
    assert groups == sorted(groups, key=GROUPS.index)
    assert set(result.groups()) == set(GROUPS)


def test_raw_signals_are_the_recordings_and_read_only(result: Result) -> None:
    raw = result.recording.raw("left_thigh", "acc")["z"]
    s = result.signal("left_thigh/acc/z/raw")
    np.testing.assert_array_equal(s.values, raw)
    with pytest.raises(ValueError, match="read-only"):
        s.values[0] = 0


def test_knee_flexion_is_thigh_minus_shank(result: Result) -> None:
    for algo in ("acc", "gyro", "kf"):
        knee = result.signal(f"right_knee/flexion/{algo}").values
        thigh = result.signal(f"right_thigh/pitch/{algo}").values
        shank = result.signal(f"right_shank/pitch/{algo}").values
        np.testing.assert_array_equal(knee, thigh - shank)


def test_spike_flags_are_signals(result: Result) -> None:
    flags = result.signal("trunk/mag/x/spikes")
    mask = result.recording.spike_mask("trunk", "mag")
    assert mask is not None
    np.testing.assert_array_equal(flags.values, mask[:, 0].astype(np.uint8))
    assert flags.group == "Raw data" and flags.name == "Mag.Field spikes(X axis)-Center Trunk"


def test_unknown_signal_suggests_close_ids(result: Result) -> None:
    with pytest.raises(gaitscope.GaitScopeError, match="did you mean right_shank/pitch/kf"):
        result.signal("right_shank/pitch/kf2")


def test_ecnsole_foot_signals(ecnsole_rec: gaitscope.Recording) -> None:
    res = process(ecnsole_rec)
    assert res.signal("left_foot/pitch/acc").name == "Pitch-Acc-Left Foot"
    heel = res.signal("right_foot/pressure/heel/cal")
    assert heel.name == "Pressure(Heel)-Right Foot-C"
    total = res.signal("right_foot/load/total")
    cells = np.column_stack(
        [
            res.signal(f"right_foot/pressure/{c}/cal").values
            for c in ("hallux", "met1", "met5", "heel")
        ]
    )
    np.testing.assert_allclose(total.values, cells.sum(axis=1))
    assert {"right_foot/yaw/ekf", "right_foot/pitch/kf"} <= set(res.signals)


def test_gated_kf_motion_marker(gaitwatch_rec: gaitscope.Recording) -> None:
    res = process(
        gaitwatch_rec, {"units": ["right_shank"], "orientation": {"right_shank": {"gated_kf": {}}}}
    )
    marker = res.signal("right_shank/motion/gated_kf")
    assert set(np.unique(marker.values)) <= {0, 1} and marker.values.any()
    assert marker.group == "Orientation"


def test_lab_matlab_names(result: Result) -> None:
    names = result.lab_names()
    assert names["right_shank/acc/x/cal"] == "a_X_right_shank_1_C"
    assert names["trunk/gyr/y/cal"] == "g_Y_center_trunk_1_C"
    assert names["trunk/acc/z/cal"] == "a_Z_center_trunk_3_C"
    assert names["trunk/mag/x/raw"] == "h_X_center_trunk_3"
    assert names["right_shank/pitch/kf"] == "pitch_KF_right_shank"
    assert names["trunk/yaw/double_kf"] == "yaw_2KF_center_trunk"
    assert names["left_arm/pitch/hpf"] == "pitch_gyro_left_arm_f"
    assert names["left_arm/roll/int"] == "roll_gyro_left_arm"
    assert len(set(names.values())) == len(names)

"""The unit-level entry point on GaitWatch-shaped units: defaults, outputs, NaN handling."""

from __future__ import annotations

import numpy as np
import pytest

from gaitscope.devices import load_device
from gaitscope.exceptions import GaitScopeError
from gaitscope.orientation import SegmentSignals, apply, get_algorithm
from tests.orientation.motion import G, noisy, swing

FS = 200.0


@pytest.fixture(scope="module")
def motion() -> object:
    return noisy(swing(n=4000, fs=FS, amplitude=25.0), seed=8, gyr_bias_dps=(0.2, -0.3, 0.1))


def gaitwatch_units(m: object) -> dict[str, SegmentSignals]:
    """Units laid out like GaitWatch's: legs acc {x, z} + gyr {y}, arms gyr {x, y}, trunk all."""
    acc, gyr, mag = m.acc / G, m.gyr_dps, m.mag / 100.0  # g, °/s, gauss
    leg = {"acc": {"x": acc[:, 0], "z": acc[:, 2]}, "gyr": {"y": gyr[:, 1]}}
    units = {
        uid: SegmentSignals(fs=FS, segment=seg, unit=uid, **leg)
        for uid, seg in (("right_shank", "shank"), ("right_thigh", "thigh"),
                         ("left_shank", "shank"), ("left_thigh", "thigh"))
    }  # fmt: skip
    for uid in ("left_arm", "right_arm"):
        units[uid] = SegmentSignals(
            fs=FS, segment="arm", unit=uid, gyr={"x": gyr[:, 0], "y": gyr[:, 1]}
        )
    units["trunk"] = SegmentSignals.from_arrays(
        FS, "trunk", acc=acc, gyr=gyr, mag=mag, unit="trunk"
    )
    return units


EXPECTED_ANGLES = {
    ("shank", "acc"): ["pitch"],
    ("shank", "gyro"): ["pitch"],
    ("shank", "kf"): ["pitch"],
    ("arm", "int"): ["pitch", "roll"],
    ("arm", "hpf"): ["pitch", "roll"],
    ("trunk", "acc"): ["pitch", "roll"],
    ("trunk", "gyro"): ["pitch", "roll", "yaw"],
    ("trunk", "mag"): ["yaw"],
    ("trunk", "kf"): ["pitch", "roll", "yaw"],
    ("trunk", "double_kf"): ["yaw"],
    ("trunk", "ekf"): ["yaw", "pitch", "roll"],
}


def test_every_gaitwatch_default_runs_on_its_unit(motion: object) -> None:
    device = load_device("gaitwatch")
    units = gaitwatch_units(motion)
    for uid, unit in units.items():
        names = device.orientation_algorithms(uid)
        assert names, uid
        for name in names:
            result = apply(name, unit)
            assert result.algorithm == name and result.segment == unit.segment
            assert (
                list(result.angles)
                == EXPECTED_ANGLES[(unit.segment if unit.segment != "thigh" else "shank", name)]
            )
            for values in result.angles.values():
                assert values.shape == (unit.n_samples,) and np.isfinite(values).all()
            assert result.params == get_algorithm(name).defaults_for(unit.segment)
            assert (result.quat is None) == (get_algorithm(name).kind == "angle")


def test_pitch_of_every_leg_algorithm_follows_the_truth(motion: object) -> None:
    truth = motion.euler_deg[:, 1]
    leg = gaitwatch_units(motion)["right_shank"]
    for name, limit in (("acc", 3.0), ("kf", 2.0), ("gated_kf", 3.0)):
        pitch = apply(name, leg).angles["pitch"]
        assert np.sqrt(np.mean((pitch[400:] - truth[400:]) ** 2)) < limit, name


def test_missing_sensor_is_named() -> None:
    trunk = SegmentSignals.from_arrays(
        100.0, "trunk", acc=np.ones((10, 3)), gyr=np.zeros((10, 3)), unit="trunk"
    )
    with pytest.raises(GaitScopeError) as err:
        apply("mag", trunk)
    assert str(err.value) == (
        "algorithm 'mag' needs a magnetometer; unit 'trunk' has acc x, y, z; gyr x, y, z"
    )
    arm = SegmentSignals(fs=100.0, segment="arm", unit="left_arm", gyr={"x": np.zeros(5)})
    with pytest.raises(
        GaitScopeError, match="'kf' needs an accelerometer; unit 'left_arm' has gyr x"
    ):
        apply("kf", arm)
    with pytest.raises(GaitScopeError, match=r"'ekf' needs an? accelerometer with axes x, y, z"):
        apply(
            "ekf",
            SegmentSignals(
                fs=100.0, acc={"x": np.ones(5), "z": np.ones(5)}, gyr={"y": np.zeros(5)}
            ),
        )


def test_nan_samples_do_not_poison_the_rest(motion: object) -> None:
    units = gaitwatch_units(motion)
    leg = units["left_shank"]
    ax = leg.axis("acc", "x").copy()
    gy = leg.axis("gyr", "y").copy()
    ax[1000:1010] = np.nan
    gy[2000] = np.nan
    broken = SegmentSignals(
        fs=FS, segment="shank", acc={"x": ax, "z": leg.axis("acc", "z")}, gyr={"y": gy}
    )
    for name in ("kf", "gated_kf", "gyro", "acc"):
        result = apply(name, broken)
        pitch = result.angles["pitch"]
        assert np.isfinite(pitch[2500:]).all(), name
        assert result.skipped[1000:1010].all() or name == "gyro"
        if name != "acc":
            assert result.skipped[2000]
    # The KF keeps predicting with the gyroscope over the accelerometer gap.
    assert np.isfinite(apply("kf", broken).angles["pitch"][1000:1010]).all()


def test_user_parameters_override_segment_defaults(motion: object) -> None:
    trunk = gaitwatch_units(motion)["trunk"]
    result = apply("kf", trunk, {"beta": 0.5})
    assert result.params["alpha"] == 100.0 and result.params["beta"] == 0.5
    with pytest.raises(GaitScopeError, match="unknown parameter"):
        apply("kf", trunk, {"gamma": 1})


def test_enu_units_report_the_same_clinical_angles(motion: object) -> None:
    ned = gaitwatch_units(motion)["trunk"]
    enu = SegmentSignals.from_arrays(
        FS, "trunk", acc=ned.vector("acc"), gyr=ned.vector("gyr"), mag=ned.vector("mag"),
        frame="ENU",
    )  # fmt: skip
    a, b = apply("madgwick", ned), apply("madgwick", enu)
    assert b.frame == "ENU"
    for angle in ("yaw", "pitch", "roll"):
        np.testing.assert_allclose(a.angles[angle], b.angles[angle], atol=1e-9)
    assert not np.allclose(a.quat, b.quat)

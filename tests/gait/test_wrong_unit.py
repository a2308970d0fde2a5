"""An accelerometer declared in the wrong unit (data in g declared m/s², the reverse) is flagged
when the recording is read, and the gait analysis does not use it (issue 14 §6: never a wrong
number): before, UNISS-UNIGE S001 in g read as m/s² gave 0.19-m strides at 0.20 m/s (truly
about 1.23 m, 1.33 m/s) and gaitmap's m/s² read as g a lateral excursion of 0.42 m (0.043 m)."""

from __future__ import annotations

import numpy as np
import pytest

import gaitscope
from gaitscope import process
from gaitscope.devices import DeviceSpec, load_device
from gaitscope.gait import analyse
from tests.conftest import require
from tests.gait.datasets import UNISS_DEVICE_FILE, uniss_dir
from tests.gait.foot_datasets import DEVICES, gaitmap_dir

pytestmark = pytest.mark.realdata


def _acc_unit(device: DeviceSpec, raw_unit: str) -> DeviceSpec:
    """``device`` with every accelerometer's ``raw_unit`` set to ``raw_unit``."""
    units = []
    for unit in device.units:
        sensors = dict(unit.sensors)
        if "acc" in sensors:
            sensors["acc"] = sensors["acc"].model_copy(update={"raw_unit": raw_unit})
        units.append(unit.model_copy(update={"sensors": sensors}))
    return device.model_copy(update={"units": units})


def test_real_recordings_are_not_flagged() -> None:
    uniss = gaitscope.read(require(uniss_dir() / "S001-dataMIMU.mat"), UNISS_DEVICE_FILE)
    feet = gaitscope.read(require(gaitmap_dir() / "imu_sample.csv"), DEVICES / "gaitmap-imu.yaml")
    assert not uniss.flags("wrong_unit") and not feet.flags("wrong_unit")


def test_g_declared_as_m_s2_is_flagged_and_not_used() -> None:
    device = _acc_unit(load_device(UNISS_DEVICE_FILE), "m/s^2")
    rec = gaitscope.read(require(uniss_dir() / "S001-dataMIMU.mat"), device)
    flags = {f.unit: f for f in rec.flags("wrong_unit")}
    assert set(flags) == {"left_shank", "right_shank", "lower_back"}
    assert {f.sensor for f in flags.values()} == {"acc"}
    back = flags["lower_back"].message
    # the unit by its label in the description ("Lower Back") and the sensor as a word; the
    # ids where the description is to be checked
    assert back.startswith("Lower Back accelerometer: the vector's median length is 0.9")
    assert back.endswith(
        "m/s^2: g, not m/s^2? Check raw_unit of lower_back acc in the device description (its "
        "values are read as m/s^2)"
    )
    gait = analyse(process(rec))
    st = gait.strides
    measured = ~st["excluded"]
    assert measured.sum() > 80  # the shanks' gyroscopes still give the events
    assert np.isnan(st["stride_length"]).all() and np.isnan(st["gait_speed"]).all()
    notes = [w for w in gait.warnings if "accelerometer's values do not look like m/s^2" in w]
    assert sorted(n.split(":")[0] for n in notes) == ["Left Shank", "Lower Back", "Right Shank"]


def test_m_s2_declared_as_g_is_flagged_and_not_used() -> None:
    device = _acc_unit(load_device(DEVICES / "gaitmap-imu.yaml"), "g")
    rec = gaitscope.read(require(gaitmap_dir() / "imu_sample.csv"), device)
    assert {(f.unit, f.sensor) for f in rec.flags("wrong_unit")} == {
        ("left_foot", "acc"),
        ("right_foot", "acc"),
    }
    assert "g: m/s^2, not g?" in rec.flags("wrong_unit")[0].message
    st = analyse(process(rec)).strides
    for name in ("stride_length", "lateral_excursion", "max_clearance"):
        if name in st:
            assert np.isnan(st[name]).all(), name


def test_a_lower_back_in_the_wrong_unit_keeps_its_turns_from_its_gyroscope() -> None:
    """Only the lower back's accelerometer declared m/s^2 (its data are g): its steps and sway
    go, its 6 turns stay (the gyroscope's own vertical), within 1 % of the turns the
    accelerometer's vertical gives, said in the one line about that accelerometer."""
    good = load_device(UNISS_DEVICE_FILE)
    units = [
        u.model_copy(update={"sensors": {**u.sensors, "acc": u.sensors["acc"].model_copy(
            update={"raw_unit": "m/s^2"})}}) if u.id == "lower_back" else u
        for u in good.units
    ]  # fmt: skip
    file = require(uniss_dir() / "S001-dataMIMU.mat")
    ref = analyse(process(gaitscope.read(file, good)))
    gait = analyse(process(gaitscope.read(file, good.model_copy(update={"units": units}))))
    assert len(ref.turns) == len(gait.turns) == 6
    np.testing.assert_allclose(gait.turns["angle_deg"], ref.turns["angle_deg"], rtol=0.01)
    np.testing.assert_allclose(gait.turns["start_s"], ref.turns["start_s"], atol=0.05)
    assert gait.strides["turning"].sum() == ref.strides["turning"].sum() > 0
    (note,) = [w for w in gait.warnings if w.startswith("Lower Back:")]
    assert "its turns are measured from its gyroscope alone" in note
    assert "no trunk steps (vertical acceleration)" in note
    assert not [w for w in gait.warnings if "which the unit lacks" in w or "shows the walker" in w]

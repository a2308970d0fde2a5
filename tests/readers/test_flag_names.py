"""A reader's flags name the unit by its label in the device description and the sensor as a
word ("Center Trunk magnetometer: …"), as a clinician reads them in the app's banner and the
CLI's warnings; the unit's id stays where the description is to be edited."""

from __future__ import annotations

from pathlib import Path

import gaitscope
from gaitscope.simulate import simulate

#: Unit ids as the built-in descriptions spell them: no flag message may start with one.
UNIT_IDS = ("trunk", "right_shank", "left_shank", "right_foot", "left_foot", "rshank", "imu")


def _no_ids_in_front(rec: gaitscope.Recording) -> None:
    for flag in rec.warnings:
        if flag.unit is not None:
            assert not flag.message.startswith(UNIT_IDS), flag.message


def test_csv_impossible_value_names_the_unit_and_sensor(tmp_path: Path) -> None:
    path = tmp_path / "insole.csv"
    simulate("ecnsole", 12, seed=2, walkway_m=4).write(path, truth=False)
    lines = path.read_text().splitlines()
    names, cells = lines[0].split(","), lines[11].split(",")
    cells[names.index("GIX")] = "1e20"  # the left insole's gyroscope, body y
    lines[11] = ",".join(cells)
    path.write_text("\n".join(lines) + "\n")
    rec = gaitscope.read(path)
    (flag,) = rec.flags("out_of_range")
    assert flag.unit == "left_foot" and flag.sensor == "gyr"  # the fields keep the ids
    assert flag.message.startswith("Left Foot gyroscope y: "), flag.message
    _no_ids_in_front(rec)


def test_simulated_gaitwatch_multiplexed_magnetometer(tmp_path: Path) -> None:
    path = tmp_path / "walk.mat"
    simulate("gaitwatch", 30, seed=1).write(path, truth=False)
    rec = gaitscope.read(path)
    (dropped,) = rec.flags("dropped_values")
    assert dropped.message.startswith("Center Trunk magnetometer: "), dropped.message
    assert dropped.message.endswith("multiplexed values in no axis range were dropped")
    for spikes in rec.flags("mag_spikes"):
        assert spikes.message.startswith("Center Trunk magnetometer: "), spikes.message
    _no_ids_in_front(rec)


def test_insole_dead_gyroscope_is_named_by_its_label(tmp_path: Path) -> None:
    path = tmp_path / "insole.csv"
    simulate("ecnsole", 12, seed=2, walkway_m=4, dead_imu="left").write(path, truth=False)
    rec = gaitscope.read(path)
    said = {f.sensor: f.message for f in rec.flags("dead_channel") if f.unit == "left_foot"}
    assert said["gyr"].startswith("Left Foot gyroscope x/y/z: constant over the whole recording")
    assert said["acc"].startswith("Left Foot accelerometer x/y/z: constant over the whole")
    _no_ids_in_front(rec)

"""Units stated in column names (``acc_x [m/s^2]``, ``Gyroscope X (deg/s)``) are read.

Before, the unit in brackets was read as a word of the name: ``Gyroscope X (deg/s)`` ended in
``s)`` and was no sensor axis, so the x-io Fusion example (below) was proposed as ten unknown
``aux`` channels, and the axes were named ``acc_x_m_s_2``.
"""

from __future__ import annotations

import csv
from pathlib import Path

import numpy as np
import pytest
import yaml

import gaitscope
from gaitscope.describe._sniff_names import guess_from_name, split_unit
from gaitscope.describe.propose import propose_device
from gaitscope.describe.sniff import axis_name_of, sniff_file
from gaitscope.devices import parse_device
from tests.conftest import require


@pytest.mark.parametrize(
    ("name", "bare", "unit"),
    [
        ("acc_x [m/s^2]", "acc_x", "m/s^2"),
        ("Gyroscope X (deg/s)", "Gyroscope X", "deg/s"),
        ("AccX[g]", "AccX", "g"),
        ("time", "time", None),
        ("[g]", "[g]", None),  # nothing left of the name: not a unit
        ("x (a) b", "x (a) b", None),  # not at the end
    ],
)
def test_a_unit_at_the_end_of_a_name_is_split_off(name: str, bare: str, unit: str | None) -> None:
    assert split_unit(name) == (bare, unit)


@pytest.mark.parametrize(
    ("name", "sensor", "axis", "stated"),
    [
        ("acc_x [m/s^2]", "acc", "x", "m/s^2"),
        ("Accelerometer Z (g)", "acc", "z", "g"),
        ("Gyroscope Y (°/s)", "gyr", "y", "deg/s"),
        ("gyro_z [rad/s]", "gyr", "z", "rad/s"),
        ("Magnetometer X (uT)", "mag", "x", "uT"),
        ("Hx [gauss]", "mag", "x", "G"),
        ("ax [LSB]", "acc", "x", "counts"),
        ("temp (C)", "aux", "temperature", None),  # a unit GaitScope does not know
    ],
)
def test_the_unit_a_sensor_name_states(
    name: str, sensor: str, axis: str, stated: str | None
) -> None:
    g = guess_from_name(name)
    assert (g.role, g.sensor, g.axis, g.stated_unit) == ("sensor", sensor, axis, stated)
    assert g.written_unit == split_unit(name)[1]


def test_a_time_name_states_its_unit() -> None:
    assert guess_from_name("Time (ms)").time_unit == "ms"
    assert guess_from_name("time [s]").time_unit == "s"


def test_axis_names_leave_the_unit_out() -> None:
    assert axis_name_of(2, "acc_x [m/s^2]") == "acc_x"
    assert axis_name_of(3, "Left Sensor/Temp (C)") == "left_sensor_temp"
    assert axis_name_of(4, None) == "c4"
    assert axis_name_of(5, "1st") == "c1st"


def _write(path: Path, header: list[str], rows: list[list[float]]) -> Path:
    with path.open("w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow(header)
        writer.writerows(rows)
    return path


def test_a_stated_unit_beats_the_size_of_the_values(tmp_path: Path) -> None:
    """Whole numbers in °/s are physical values (not counts to calibrate), and an
    accelerometer in m/s² whose values are small is still in m/s²."""
    t = np.arange(300) / 100.0
    rows = [[ti, round(40 * np.sin(6 * ti)), 0.3 * np.cos(ti), 0.2, 1.1] for ti in t]
    header = ["time [s]", "gyro_y [deg/s]", "acc_x [m/s^2]", "acc_y [m/s^2]", "acc_z [m/s^2]"]
    proposal = propose_device(sniff_file(_write(tmp_path / "s.csv", header, rows)), device_id="s")
    sensors = yaml.safe_load(proposal.yaml)["units"][0]["sensors"]
    assert (sensors["gyr"]["raw_unit"], sensors["gyr"]["calibration"]) == ("deg/s", "none")
    assert sensors["gyr"]["axes"] == {"y": {"channel": "gyro_y [deg/s]"}}
    assert (sensors["acc"]["raw_unit"], sensors["acc"]["unit"]) == ("m/s^2", "g")
    assert any("the names say m/s^2 but the values' size looks like g" in e for e in proposal.edits)


def test_axes_that_state_different_units_are_flagged(tmp_path: Path) -> None:
    t = np.arange(100) / 100.0
    rows = [[ti, 0.1, 0.2, 9.8] for ti in t]
    header = ["t (s)", "acc_x [g]", "acc_y [m/s^2]", "acc_z"]
    proposal = propose_device(sniff_file(_write(tmp_path / "s.csv", header, rows)), device_id="s")
    assert any("the axes' names state different units" in e for e in proposal.edits)
    acc = yaml.safe_load(proposal.yaml)["units"][0]["sensors"]["acc"]
    assert acc["raw_unit"] == "m/s^2"  # then from the values' size, as without units


@pytest.mark.realdata
def test_the_xio_fusion_example_is_proposed_as_gyroscope_accelerometer_and_magnetometer(
    data_dir: Path,
) -> None:
    """x-io Fusion's example CSV (``Time (s)``, ``Gyroscope X (deg/s)`` … ``Magnetometer Z
    (uT)``): the proposal reads every column in the unit its header states."""
    sample = require(
        data_dir / "orientation" / "xio_fusion" / "Examples" / "Python" / "sensor_data.csv"
    )
    proposal = propose_device(sniff_file(sample), device_id="xio")
    assert parse_device(proposal.yaml) == proposal.spec
    (unit,) = proposal.spec.units
    expected = {
        "gyr": ("Gyroscope", "deg/s"),
        "acc": ("Accelerometer", "g"),
        "mag": ("Magnetometer", "uT"),
    }
    assert set(unit.sensors) == set(expected)
    for sensor, (word, raw_unit) in expected.items():
        spec = unit.sensors[sensor]
        assert spec.raw_unit == raw_unit and spec.calibration == "none"
        assert {a: x.channel for a, x in spec.axes.items()} == {
            a: f"{word} {a.upper()} ({raw_unit})" for a in "xyz"
        }
    table = np.loadtxt(sample, delimiter=",", skiprows=1)  # the file read independently
    rec = gaitscope.read(sample, proposal.spec)
    assert np.array_equal(rec.time, table[:, 0])
    assert np.array_equal(rec.raw(unit.id, "gyr").values, table[:, 1:4])
    assert np.array_equal(rec.raw(unit.id, "mag").values, table[:, 7:10])
    # its magnetometer is held for five samples at a time, at its extremes too: not clipping
    assert [w.kind for w in rec.warnings] == ["gap"]

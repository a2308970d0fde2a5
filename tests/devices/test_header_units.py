"""Units stated as a name's last word (``acc_x_g``, ``time_ms``) or in a row of units under the
names (Shimmer's Consensys export) are read, with the same rules as bracketed units.

Before, ``acc_x_g`` ended in ``g`` and was no sensor axis (an unknown ``aux`` channel), and a
row of units was read as part of the names (``Shimmer_8665_Accel_LN_X_CAL/CAL/m/(s^2)``: no
sensor axis either), so such files were proposed as unknown channels in unknown units.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import yaml
from numpy.typing import NDArray

import gaitscope
from gaitscope.describe._sniff_header import column_unit, is_unit_row
from gaitscope.describe._sniff_names import guess_from_name
from gaitscope.describe.propose import Proposal, propose_device
from gaitscope.describe.sniff import axis_name_of, sniff_file
from gaitscope.devices import parse_device

# --- a unit as the name's last word -------------------------------------------------------


@pytest.mark.parametrize(
    ("name", "sensor", "axis", "stated"),
    [
        ("acc_x_g", "acc", "x", "g"),
        ("AccX_mg", "acc", "x", "mg"),
        ("gyro_x_dps", "gyr", "x", "deg/s"),
        ("gyr_y_rads", "gyr", "y", "rad/s"),
        ("gyr_y_rad_s", "gyr", "y", "rad/s"),
        ("gyro_z_degps", "gyr", "z", "deg/s"),
        ("mag_x_uT", "mag", "x", "uT"),
        ("acc_z_mps2", "acc", "z", "m/s^2"),
        ("accel_x_ms2", "acc", "x", "m/s^2"),
        ("GYRO_X_DPS", "gyr", "x", "deg/s"),  # any case where case does not matter
        ("left_shank_acc_y_m_s_2", "acc", "y", "m/s^2"),
        ("ax_raw", "acc", "x", None),  # raw says unfiltered as often as counts: values decide
        ("acc_x_raw_g", "acc", "x", "g"),
    ],
)
def test_a_unit_as_the_last_word_of_a_sensor_axis(
    name: str, sensor: str, axis: str, stated: str
) -> None:
    g = guess_from_name(name)
    assert (g.role, g.sensor, g.axis, g.stated_unit) == ("sensor", sensor, axis, stated)


@pytest.mark.parametrize(
    ("name", "unit"), [("time_ms", "ms"), ("timestamp_us", "us"), ("t_s", "s"), ("TIME_MS", "ms")]
)
def test_a_unit_as_the_last_word_of_a_time_column(name: str, unit: str) -> None:
    g = guess_from_name(name)
    assert (g.role, g.time_unit) == ("time", unit)


@pytest.mark.parametrize(
    ("name", "role", "sensor", "axis", "stated"),
    [
        # g: gravity after a sensor axis, the gyroscope's word before an axis
        ("acc_x_g", "sensor", "acc", "x", "g"),
        ("g_x", "sensor", "gyr", "x", None),
        ("gx", "sensor", "gyr", "x", None),
        ("acc_g", None, None, None, None),  # names no axis: g is not read as a unit
        ("x_g", None, None, None, None),  # names no sensor
        # G: gauss (on an accelerometer read as gravity, see below), g: gravity
        ("mag_x_G", "sensor", "mag", "x", "G"),
        ("acc_x_G", "sensor", "acc", "x", "G"),
        # m, h, b: magnetometer words, never units
        ("m_x", "sensor", "mag", "x", None),
        ("h_y", "sensor", "mag", "y", None),
        ("b_z", "sensor", "mag", "z", None),
        ("acc_x_m", None, None, None, None),
        ("acc_x_h", None, None, None, None),
        ("acc_x_b", None, None, None, None),
        # s, t: time words alone, seconds after a time name
        ("t_s", "time", None, None, "s"),
        ("s", "time", None, None, None),
        ("t", "time", None, None, None),
        ("gyro_x_s", "sensor", "gyr", "x", "s"),  # stated, but no gyroscope unit (below)
        # mg: milli-g as written; in another case (milli-g or milligauss?) not read
        ("acc_x_mg", "sensor", "acc", "x", "mg"),
        ("ACC_X_MG", "sensor", "acc", "x", None),
        # ms: milliseconds, and with 2 metres per second squared
        ("time_ms", "time", None, None, "ms"),
        ("accel_x_ms2", "sensor", "acc", "x", "m/s^2"),
        ("acc_x_ms", "sensor", "acc", "x", "ms"),
    ],
)
def test_both_sides_of_every_ambiguous_last_word(
    name: str, role: str | None, sensor: str | None, axis: str | None, stated: str | None
) -> None:
    g = guess_from_name(name)
    assert (g.role, g.sensor, g.axis, g.stated_unit) == (role, sensor, axis, stated)


def test_a_last_word_that_is_no_unit_of_the_sensor_is_left_out(tmp_path: Path) -> None:
    t = np.arange(100) / 100.0
    path = _write(tmp_path / "s.csv", ["t_s", "gyro_x_s", "acc_x_ms", "acc_y_G"], t, 3, 0.5)
    columns = sniff_file(path).columns
    assert columns[1].guess.unit is None and "s is not a unit of gyr" in columns[1].guess.reason
    assert columns[2].guess.unit is None and "ms is not a unit of acc" in columns[2].guess.reason
    assert columns[3].guess.unit == "g"  # a capital G on an accelerometer is gravity


def test_axis_names_leave_a_last_word_unit_out() -> None:
    assert axis_name_of(2, "acc_x_g") == "acc_x"
    assert axis_name_of(3, "gyr_y_rad_s") == "gyr_y"
    assert axis_name_of(4, "acc_g") == "acc_g"  # no unit read: nothing left out
    assert axis_name_of(5, "temp_C") == "temp_c"


# --- round trips ---------------------------------------------------------------------------


def _values(n: int, rng: np.random.Generator) -> dict[str, NDArray[np.float64]]:
    """An IMU at rest-ish: gravity in g, turns in deg/s, a field in µT."""
    return {
        "acc": rng.normal([0.05, -0.1, 0.98], 0.02, (n, 3)),
        "gyr": rng.normal(0.0, 30.0, (n, 3)),
        "mag": rng.normal([20.0, -5.0, 40.0], 0.5, (n, 3)),
    }


def _write(path: Path, names: list[str], t: NDArray[np.float64], n_cols: int, scale: float) -> Path:
    rng = np.random.default_rng(1)
    data = np.column_stack([t, scale + 0.01 * rng.standard_normal((t.size, n_cols))])
    path.write_text(
        ",".join(names) + "\n" + "\n".join(",".join(f"{v:.6g}" for v in r) for r in data) + "\n"
    )
    return path


def _read_back(path: Path, proposal: Proposal) -> gaitscope.Recording:
    spec = parse_device(proposal.yaml)  # the YAML as written, not the proposal's object
    assert spec == proposal.spec
    return gaitscope.read(path, spec)


def test_last_word_units_round_trip(tmp_path: Path) -> None:
    rng = np.random.default_rng(0)
    n = 300
    t_ms = 1000.0 + 10.0 * np.arange(n)
    v = _values(n, rng)
    names = ["time_ms", "acc_x_g", "acc_y_g", "acc_z_g", "gyro_x_dps", "gyro_y_dps",
             "gyro_z_dps", "mag_x_uT", "mag_y_uT", "mag_z_uT"]  # fmt: skip
    table = np.column_stack([t_ms, v["acc"], v["gyr"], v["mag"]])
    path = tmp_path / "imu.csv"
    lines = [",".join(names)] + [",".join(f"{x:.6f}" for x in row) for row in table]
    path.write_text("\n".join(lines) + "\n")

    proposal = propose_device(sniff_file(path), device_id="imu")
    data = yaml.safe_load(proposal.yaml)
    assert data["format"]["time"] == {"column": "time_ms", "unit": "ms"}
    sensors = data["units"][0]["sensors"]
    assert {s: sensors[s]["raw_unit"] for s in sensors} == {
        "acc": "g",
        "gyr": "deg/s",
        "mag": "uT",
    }
    assert sensors["gyr"]["axes"] == {a: {"channel": f"gyro_{a}_dps"} for a in "xyz"}
    assert not any("names say" in e or "different units" in e for e in proposal.edits)

    rec = _read_back(path, proposal)
    read = np.loadtxt(path, delimiter=",", skiprows=1)  # the file read independently
    unit = proposal.spec.units[0].id
    assert np.array_equal(rec.time, (read[:, 0] - read[0, 0]) * 1e-3)
    assert np.array_equal(rec.raw(unit, "acc").values, read[:, 1:4])
    assert np.array_equal(rec.raw(unit, "gyr").values, read[:, 4:7])
    assert np.array_equal(rec.raw(unit, "mag").values, read[:, 7:10])


def _shimmer(
    path: Path, delimiter: str, sep_line: bool, cal_row: bool, n: int = 256
) -> NDArray[np.float64]:
    """A Consensys-style export (names, CAL row, units row; a trailing delimiter on every
    line, as Consensys writes), values in m/s², deg/s and local flux; returns the table."""
    rng = np.random.default_rng(2)
    v = _values(n, rng)
    t = 1.7e12 + 7.8125 * np.arange(n)  # Unix time in ms, 128 Hz
    table = np.column_stack([t, 9.80665 * v["acc"], v["gyr"], v["mag"]])
    dev = "Shimmer_8665"
    names = [f"{dev}_Timestamp_Unix_CAL"]
    names += [f"{dev}_Accel_LN_{a}_CAL" for a in "XYZ"]
    names += [f"{dev}_Gyro_{a}_CAL" for a in "XYZ"]
    names += [f"{dev}_Mag_{a}_CAL" for a in "XYZ"]
    units = ["ms"] + ["m/(s^2)"] * 3 + ["deg/s"] * 3 + ["local_flux*"] * 3
    lines = ['"sep=\t"' if delimiter == "\t" else f"sep={delimiter}"] if sep_line else []
    lines.append(delimiter.join(names) + delimiter)
    if cal_row:
        lines.append(delimiter.join(["CAL"] * len(names)) + delimiter)
    lines.append(delimiter.join(units) + delimiter)
    lines += [delimiter.join(f"{x:.4f}" for x in row) + delimiter for row in table]
    path.write_text("\n".join(lines) + "\n")
    return np.loadtxt(
        path, delimiter=delimiter, skiprows=sep_line + 2 + cal_row, usecols=range(len(names))
    )


@pytest.mark.parametrize(
    ("delimiter", "sep_line", "cal_row"),
    [("\t", True, True), ("\t", False, True), (",", True, True), (",", False, False),
     ("\t", True, False)],
)  # fmt: skip
def test_a_row_of_units_under_the_names_round_trips(
    tmp_path: Path, delimiter: str, sep_line: bool, cal_row: bool
) -> None:
    path = tmp_path / "shimmer.csv"
    table = _shimmer(path, delimiter, sep_line, cal_row)
    sniff = sniff_file(path)
    assert sniff.text is not None
    assert (sniff.text.delimiter, sniff.text.skip_rows, sniff.text.header_rows) == (
        delimiter,
        int(sep_line),
        2 + cal_row,
    )
    accel = sniff.column(2)
    assert (accel.guess.sensor, accel.guess.axis, accel.guess.unit) == ("acc", "x", "m/s^2")
    assert accel.axis_name == "shimmer_8665_accel_ln_x_cal"  # the units row left out
    assert sniff.column(1).guess.time_unit == "ms"
    assert sniff.sampling_rate_hz == pytest.approx(128.0)

    proposal = propose_device(sniff, device_id="shimmer")
    (unit,) = proposal.spec.units
    assert unit.id == "shimmer_8665"
    assert {s: x.raw_unit for s, x in unit.sensors.items()} == {
        "acc": "m/s^2",
        "gyr": "deg/s",
        "mag": "unknown",  # local flux: arbitrary units, never guessed (its size is µT's)
    }
    assert any("arbitrary units" in e and "local_flux" in e for e in proposal.edits)
    rec = _read_back(path, proposal)
    assert np.array_equal(rec.time, (table[:, 0] - table[0, 0]) * 1e-3)
    assert np.array_equal(rec.raw(unit.id, "acc").values, table[:, 1:4])
    assert np.array_equal(rec.raw(unit.id, "gyr").values, table[:, 4:7])
    assert np.array_equal(rec.raw(unit.id, "mag").values, table[:, 7:10])


def test_a_consensys_export_with_its_other_channels(tmp_path: Path) -> None:
    """Beside the IMU, Consensys writes the wide-range accelerometer, the battery and the
    BMP280 barometer (``kPa``, ``Degrees Celsius``): the IMU stays one unit of its own (the
    barometer is no foot's pressure cell that would pull the IMU onto a foot), and every
    column is read."""
    rng = np.random.default_rng(3)
    n = 200
    dev = "Shimmer_8665"
    columns = [
        ("Timestamp_Unix_CAL", "ms", 1.7e12 + 7.8125 * np.arange(n)),
        *((f"Accel_LN_{a}_CAL", "m/(s^2)*", rng.normal(m, 0.2, n))
          for a, m in zip("XYZ", (0, 0, 9.8), strict=True)),
        ("Accel_WR_X_CAL", "m/(s^2)*", rng.normal(0, 0.3, n)),
        ("Battery_CAL", "mV", rng.normal(3900, 5, n)),
        *((f"Gyro_{a}_CAL", "deg/s*", rng.normal(0, 20, n)) for a in "XYZ"),
        *((f"Mag_{a}_CAL", "local_flux*", rng.normal(0.3, 0.01, n)) for a in "XYZ"),
        ("Pressure_BMP280_CAL", "kPa", rng.normal(101.3, 0.01, n)),
        ("Temperature_BMP280_CAL", "Degrees Celsius", rng.normal(25, 0.1, n)),
    ]  # fmt: skip
    table = np.column_stack([v for _, _, v in columns])
    lines = ['"sep=\t"', "\t".join(f"{dev}_{c}" for c, _, _ in columns) + "\t"]
    lines += ["\t".join("CAL" for _ in columns) + "\t", "\t".join(u for _, u, _ in columns) + "\t"]
    lines += ["\t".join(f"{x:.5f}" for x in row) + "\t" for row in table]
    path = tmp_path / "consensys.csv"
    path.write_text("\n".join(lines) + "\n")
    table = np.loadtxt(path, delimiter="\t", skiprows=4, usecols=range(len(columns)))

    sniff = sniff_file(path)
    assert (sniff.column(13).guess.sensor, sniff.column(13).guess.axis) == ("aux", "air_pressure")
    proposal = propose_device(sniff, device_id="consensys")
    units = {u.id: u for u in proposal.spec.units}
    imu = units["shimmer_8665"]
    assert imu.segment == "body" and set(imu.sensors) == {"acc", "gyr", "mag", "aux"}
    assert not any(s == "pressure" for u in units.values() for s in u.sensors)
    rec = _read_back(path, proposal)
    assert np.array_equal(rec.raw(imu.id, "acc").values, table[:, 1:4])
    assert np.array_equal(rec.raw(imu.id, "gyr").values, table[:, 6:9])
    assert np.array_equal(rec.raw(imu.id, "mag").values, table[:, 9:12])
    read = {  # every other column, by its channel, read unchanged
        a: rec.raw(u.id, "aux").values[:, k]
        for u in units.values() if "aux" in u.sensors
        for k, a in enumerate(u.sensors["aux"].axis_names)
    }  # fmt: skip
    assert np.array_equal(read["shimmer_8665_accel_wr_x_cal"], table[:, 4])
    assert np.array_equal(read["air_pressure"], table[:, 12])


def test_unit_rows_and_name_rows_are_told_apart() -> None:
    assert is_unit_row(["ms", "m/(s^2)*", "deg/s", "local_flux*"])
    assert is_unit_row(["CAL", "CAL", "RAW"])
    assert is_unit_row(["ms", "kOhms", "uS", "mV", "no_units"])  # a GSR's units
    assert not is_unit_row(["axis", "acc_x", "acc_y", "gyr_x"])  # gaitmap's second row
    assert not is_unit_row(["signal", "Hx", "Hy", "Hz"])  # Hz: a magnetometer axis here
    assert not is_unit_row(["time", "left", "right", "ax"])
    assert column_unit(["CAL", "m/(s^2)*"]) == "m/(s^2)"
    assert column_unit(["RAW", "no_units"]) == "RAW"  # counts
    assert column_unit(["CAL", "no_units"]) is None
    raw = guess_from_name("Shimmer_1_Accel_LN_X_RAW", column_unit(["RAW", "no_units"]))
    assert (raw.sensor, raw.axis, raw.stated_unit) == ("acc", "x", "counts")


def test_quoted_names_over_a_unit_row(tmp_path: Path) -> None:
    """Quotes around the header cells are no part of the names read (the channel names keep
    them, as the reader does)."""
    path = tmp_path / "s.csv"
    rows = "\n".join(
        f"{10 * i},{0.01 * (i % 7):.2f},{0.98 + 0.001 * (i % 5):.3f}" for i in range(40)
    )
    path.write_text('"sep=,"\n"Time","AccX","AccZ"\n"ms","g","g"\n' + rows + "\n")
    sniff = sniff_file(path)
    assert (sniff.column(2).guess.sensor, sniff.column(2).guess.unit) == ("acc", "g")
    assert sniff.column(2).axis_name == "accx" and sniff.column(1).guess.time_unit == "ms"
    proposal = propose_device(sniff, device_id="q")
    rec = _read_back(path, proposal)
    table = np.loadtxt(path, delimiter=",", skiprows=3)
    assert np.array_equal(rec.raw(proposal.spec.units[0].id, "acc").values, table[:, 1:3])


def test_two_rows_of_names_stay_names(tmp_path: Path) -> None:
    """gaitmap's layout (``left_sensor`` over ``acc_x``) is not a unit row."""
    path = tmp_path / "s.csv"
    path.write_text(
        "sensor,left_sensor,left_sensor\naxis,acc_x,acc_y\n"
        + "\n".join(f"{i},{0.1 * (i % 5):.1f},{9.8 + 0.01 * i:.2f}" for i in range(30))
        + "\n"
    )
    sniff = sniff_file(path)
    assert [c.name for c in sniff.columns][1:] == ["left_sensor/acc_x", "left_sensor/acc_y"]
    assert sniff.column(2).guess.side == "left" and sniff.column(2).axis_name == "left_sensor_acc_x"


# --- contradictions, as for bracketed units --------------------------------------------------


def test_a_last_word_unit_the_values_contradict_is_flagged(tmp_path: Path) -> None:
    t = np.arange(200) / 100.0
    path = _write(tmp_path / "s.csv", ["t_s", "acc_x_g", "acc_y_g", "acc_z_g"], t, 3, 5.6)
    proposal = propose_device(sniff_file(path), device_id="s")
    acc = yaml.safe_load(proposal.yaml)["units"][0]["sensors"]["acc"]
    assert acc["raw_unit"] == "g"  # the stated unit is kept
    assert any("the names say g but the values' size looks like m/s^2" in e for e in proposal.edits)


def test_a_unit_row_the_values_contradict_is_flagged(tmp_path: Path) -> None:
    path = tmp_path / "s.csv"
    rows = "\n".join(f"{i * 10},0.01,-0.02,{0.99 + 0.001 * (i % 3):.3f}" for i in range(50))
    path.write_text("Time,AccX,AccY,AccZ\nms,m/s^2,m/s^2,m/s^2\n" + rows + "\n")
    proposal = propose_device(sniff_file(path), device_id="s")
    assert proposal.spec.format.header_rows == 2  # type: ignore[union-attr]
    acc = proposal.spec.units[0].sensors["acc"]
    assert acc.raw_unit == "m/s^2"
    assert any("the names say m/s^2 but the values' size looks like g" in e for e in proposal.edits)


def test_axes_whose_last_words_state_different_units_are_flagged(tmp_path: Path) -> None:
    t = np.arange(100) / 100.0
    path = _write(tmp_path / "s.csv", ["t_s", "acc_x_g", "acc_y_mps2", "acc_z_g"], t, 3, 0.5)
    proposal = propose_device(sniff_file(path), device_id="s")
    assert any("the axes' names state different units" in e for e in proposal.edits)


# --- what the review of the first version found ------------------------------------------


def test_raw_floats_are_physical_values_not_counts(tmp_path: Path) -> None:
    """``acc_x_raw`` (unfiltered) over values in g: counts would refuse every sample; whole
    numbers under the same names stay counts to calibrate."""
    t = np.arange(300) / 100.0
    names = ["time", "acc_x_raw", "acc_y_raw", "acc_z_raw"]
    path = _write(tmp_path / "raw.csv", names, t, 3, 0.5)
    proposal = propose_device(sniff_file(path), device_id="raw")
    acc = yaml.safe_load(proposal.yaml)["units"][0]["sensors"]["acc"]
    assert acc["raw_unit"] == "g" and acc["calibration"] == "none"
    rec = _read_back(path, proposal)
    values = np.loadtxt(path, delimiter=",", skiprows=1)
    assert np.array_equal(rec.raw(proposal.spec.units[0].id, "acc").values, values[:, 1:4])
    counts = tmp_path / "counts.csv"
    rows = "\n".join(f"{k / 100:.2f},{512 + k % 7},{500 - k % 5},{830 + k % 3}" for k in range(300))
    counts.write_text(",".join(names) + "\n" + rows + "\n")
    whole = yaml.safe_load(propose_device(sniff_file(counts), device_id="c").yaml)
    assert whole["units"][0]["sensors"]["acc"]["raw_unit"] == "counts"


def test_a_bracketed_raw_over_floats_is_an_edit(tmp_path: Path) -> None:
    t = np.arange(300) / 100.0
    names = ["time", "acc_x [raw]", "acc_y [raw]", "acc_z [raw]"]
    proposal = propose_device(
        sniff_file(_write(tmp_path / "r.csv", names, t, 3, 0.5)), device_id="r"
    )
    assert proposal.spec.units[0].sensors["acc"].raw_unit == "g"
    assert any("says raw counts but the values are not whole numbers" in e for e in proposal.edits)


def test_one_acceleration_in_three_units_keeps_every_column(tmp_path: Path) -> None:
    """A phone app's export: the same axes in g, m/s^2 and mg. Every column is read, none is
    overwritten by another with the same name once the unit is left out."""
    t = np.arange(200) / 100.0
    names = ["time", "acc_x", "acc_y", "acc_z", "acc_x_mps2", "acc_y_mps2", "acc_z_mps2",
             "acc_x_mg", "acc_y_mg", "acc_z_mg"]  # fmt: skip
    path = _write(tmp_path / "three.csv", names, t, 9, 0.5)
    proposal = propose_device(sniff_file(path), device_id="three")
    read = {
        str(axis["channel"])
        for unit in yaml.safe_load(proposal.yaml)["units"]
        for sensor in unit["sensors"].values()
        for axis in sensor["axes"].values()
    }
    assert read == set(names[1:])
    _read_back(path, proposal)


def test_a_force_plate_moment_is_no_magnetometer(tmp_path: Path) -> None:
    """Vicon's force plate export: ``Mx`` over ``N.mm`` is a moment, not a magnetometer's x."""
    path = tmp_path / "vicon.csv"
    rows = "\n".join(f"{k},0,{k % 5}.0,1.0,700.{k % 9},12.5,-3.0,40.{k % 7}" for k in range(200))
    path.write_text("Frame,Sub Frame,Fx,Fy,Fz,Mx,My,Mz\n,,N,N,N,N.mm,N.mm,N.mm\n" + rows + "\n")
    found = sniff_file(path)
    moments = [c for c in found.columns if (c.name or "").startswith("M")]
    assert moments and all(c.guess.sensor != "mag" for c in moments)
    proposal = propose_device(found, device_id="plate")
    assert all("mag" not in u.sensors for u in proposal.spec.units)


def test_a_time_unit_that_gives_no_plausible_rate_is_not_trusted(tmp_path: Path) -> None:
    """``t_s`` rising by 10 would be 0.1 Hz: the values' own unit (ms, 100 Hz) is taken, and
    the reason says why."""
    path = tmp_path / "t.csv"
    rows = "\n".join(f"{10 * k},0.01,0.02,0.98" for k in range(200))
    path.write_text("t_s,acc_x,acc_y,acc_z\n" + rows + "\n")
    time = next(c for c in sniff_file(path).columns if c.name == "t_s")
    assert time.guess.time_unit == "ms"
    assert "100 Hz" in time.guess.reason and "in s as named it would be 0.1 Hz" in time.guess.reason


def test_rad_s_beyond_any_gyroscope_is_an_edit(tmp_path: Path) -> None:
    t = np.arange(200) / 100.0
    names = ["time", "gyr_x_rads", "gyr_y_rads", "gyr_z_rads"]
    proposal = propose_device(
        sniff_file(_write(tmp_path / "g.csv", names, t, 3, 80.0)), device_id="g"
    )
    assert any("beyond any gyroscope's range in rad/s" in e for e in proposal.edits)
    slow = propose_device(sniff_file(_write(tmp_path / "s.csv", names, t, 3, 2.0)), device_id="s")
    assert not any("beyond any gyroscope" in e for e in slow.edits)


@pytest.mark.parametrize(
    ("name", "sensor"),
    [
        ("air_bladder_pressure_L", "pressure"),  # a pneumatic insole's cell
        ("heel_pressure_air", "pressure"),
        ("Pressure_BMP280_CAL", "aux"),  # a barometer
        ("baro_pressure", "aux"),
    ],
)
def test_air_pressure_under_a_foot_is_a_cell_a_barometer_is_not(name: str, sensor: str) -> None:
    assert guess_from_name(name).sensor == sensor


def test_a_data_row_with_missing_values_is_no_unit_row() -> None:
    assert not is_unit_row(["0.00", "-", "-", "-"])
    assert not is_unit_row(["nan", "NaN", "-"])
    assert is_unit_row(["ms", "-", "m/(s^2)", "deg/s"])


@pytest.mark.parametrize(
    ("cell", "unit"),
    [("Seconds", "s"), ("MS", "ms"), ("Deg/s", "deg/s"), ("DEG/S", "deg/s"), ("Rad/s", "rad/s"),
     ("UT", "uT"), ("M/S^2", "m/s^2"), ("Degrees", "deg"), ("g", "g"), ("G", "G"),
     ("mg", "mg"), ("MG", None), ("mG", None)],
)  # fmt: skip
def test_unit_cells_in_any_case_where_case_says_nothing(cell: str, unit: str | None) -> None:
    from gaitscope.describe._sniff_names import unit_in_cell

    assert unit_in_cell(cell) == unit

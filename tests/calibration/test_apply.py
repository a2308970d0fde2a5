"""Applying a calibration set to a recording."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

import gaitscope
from gaitscope.calibration import (
    GyroCalibration,
    calibrate_recording,
    calibrate_unit,
    load_set,
    save_calibration,
)
from gaitscope.constants import GAUSS_IN_MICROTESLA, STANDARD_GRAVITY
from gaitscope.devices import load_device
from gaitscope.exceptions import CalibrationError, DeviceError
from gaitscope.recording import Metadata, QualityFlag, Recording, SensorArray
from tests.conftest import require

FS = 200.0
N = 400
LAB = "gaitwatch-lab-2014"


def _truth() -> dict[tuple[str, str], np.ndarray]:
    """Physical signals (g, °/s, G) of some GaitWatch units, smooth and known."""
    t = np.arange(N) / FS
    theta = np.radians(20 * np.sin(2 * np.pi * t))
    leg_acc = np.column_stack([np.sin(theta), -np.cos(theta)])  # x, z of a pitched shank
    leg_gyr = np.degrees(np.gradient(theta, t))[:, None]
    field = np.column_stack([0.2 * np.cos(t), 0.2 * np.sin(t), np.full(N, 0.43)])
    return {
        ("left_shank", "acc"): leg_acc,
        ("left_shank", "gyr"): leg_gyr,
        ("trunk", "mag"): field,
        ("left_arm", "gyr"): np.column_stack([10 * np.sin(3 * t), 30 * np.cos(2 * t)]),
    }


def _recording(
    truth: dict[tuple[str, str], np.ndarray],
    *,
    spikes: dict[tuple[str, str], np.ndarray] | None = None,
    warnings: list[QualityFlag] | None = None,
    raw_override: dict[tuple[str, str], np.ndarray] | None = None,
) -> Recording:
    """A GaitWatch recording whose counts come from inverting the lab's shipped tables."""
    device = load_device("gaitwatch")
    cal_set = load_set(LAB)
    sensors = {}
    for (unit, sensor), x in truth.items():
        raw = np.round(cal_set.get(unit, sensor).inverse(x))
        if raw_override and (unit, sensor) in raw_override:
            raw = raw_override[(unit, sensor)]
        axes = device.unit(unit).sensors[sensor].axis_names  # type: ignore[index]
        sensors[(unit, sensor)] = SensorArray(unit, sensor, axes, raw.astype(np.int16))
    meta = Metadata(source=None, sha256="0" * 64, format="memory")
    return Recording(device, np.arange(N) / FS, sensors, meta, FS, warnings=warnings, spikes=spikes)


def test_counts_calibrate_back_to_the_truth_and_raw_is_untouched() -> None:
    truth = _truth()
    rec = _recording(truth)
    before = {k: np.array(rec.raw(*k).values) for k in truth}
    cal = calibrate_recording(rec)  # the device's default set
    assert cal.calibration_set is not None and cal.calibration_set.id == LAB
    # counts are rounded: half a count of error
    tol = {"acc": 0.5 * 4.8e-4, "gyr": 0.5 / 5.6, "mag": 0.5 / 1750}
    for (unit, sensor), x in truth.items():
        sig = cal.signal(unit, sensor)
        assert sig.unit == {"acc": "g", "gyr": "deg/s", "mag": "G"}[sensor]
        np.testing.assert_allclose(sig.values, x, atol=tol[sensor] * 1.01)
        np.testing.assert_array_equal(rec.raw(unit, sensor).values, before[(unit, sensor)])
    assert cal.signal("left_shank", "acc")["z"].mean() < -0.9  # Z down reads -1 g


def test_si_conversion() -> None:
    cal = calibrate_recording(_recording(_truth()))
    acc = cal.signal("left_shank", "acc")
    np.testing.assert_allclose(acc.to_si().values, acc.values * STANDARD_GRAVITY)
    assert acc.to_si().unit == "m/s^2"
    gyr = cal.signal("left_shank", "gyr").to_si()
    assert gyr.unit == "rad/s"
    np.testing.assert_allclose(gyr.values, np.radians(cal.signal("left_shank", "gyr").values))
    mag = cal.signal("trunk", "mag").to_si()
    assert mag.unit == "uT"
    np.testing.assert_allclose(mag.values, cal.signal("trunk", "mag").values * GAUSS_IN_MICROTESLA)


def test_flagged_spikes_are_interpolated_in_the_calibrated_signal() -> None:
    truth = _truth()
    raw = np.round(load_set(LAB).get("trunk", "mag").inverse(truth[("trunk", "mag")]))
    raw[100, 1] += 3000  # a spike on y
    mask = np.zeros((N, 3), dtype=bool)
    mask[100, 1] = True
    rec = _recording(truth, raw_override={("trunk", "mag"): raw}, spikes={("trunk", "mag"): mask})
    sig = calibrate_recording(rec).signal("trunk", "mag")
    expected = 0.5 * (truth[("trunk", "mag")][99] + truth[("trunk", "mag")][101])
    np.testing.assert_allclose(sig.values[100], expected, atol=1e-3)
    assert sig.replaced is not None and sig.replaced[100].all()
    # an edited mask replaces the automatic one: unflag it and the spike stays
    edited = calibrate_recording(rec, spike_masks={("trunk", "mag"): np.zeros((N, 3), dtype=bool)})
    assert edited.signal("trunk", "mag").values[100, 1] > 1.0


def test_dead_channels_give_nan_and_a_warning() -> None:
    truth = _truth()
    dead = QualityFlag(
        kind="dead_channel", message="dead", unit="left_arm", sensor="gyr", axes=("x",), count=N
    )
    raw = np.round(load_set(LAB).get("left_arm", "gyr").inverse(truth[("left_arm", "gyr")]))
    raw[:, 0] = 12000
    rec = _recording(truth, warnings=[dead], raw_override={("left_arm", "gyr"): raw})
    cal = calibrate_recording(rec, LAB)
    sig = cal.signal("left_arm", "gyr")
    assert np.isnan(sig["x"]).all() and np.isfinite(sig["y"]).all()
    assert sig.dead_axes == ("x",)
    assert any(
        w.startswith("Left Arm gyroscope: raw channel x") and "NaN" in w for w in cal.warnings
    )


def test_missing_calibration_names_unit_sensor_and_set(tmp_path: Path) -> None:
    cal = GyroCalibration(
        axes=("y",), physical_unit="deg/s", k=np.array([-5.84]), b=np.array([11591.0])
    )
    save_calibration(tmp_path / "partial", "left_shank", "gyr", cal, device="gaitwatch")
    rec = _recording(_truth())
    with pytest.raises(CalibrationError, match=r"'partial'.*unit 'left_shank' sensor 'acc'"):
        calibrate_recording(rec, tmp_path / "partial")
    # only the calibrated unit/sensor selected: fine
    unit = calibrate_unit(
        _recording({("left_shank", "gyr"): _truth()[("left_shank", "gyr")]}),
        load_set(tmp_path / "partial"),
        "left_shank",
    )
    assert list(unit.signals) == ["gyr"]


def test_a_set_for_another_device_is_refused() -> None:
    with pytest.raises(CalibrationError, match="is for device 'ecnsole'"):
        calibrate_recording(_recording(_truth()), "ecnsole-default")


def test_unit_selection() -> None:
    rec = _recording(_truth())
    cal = calibrate_recording(rec, units=["trunk"])
    assert cal.units == ("trunk",)
    with pytest.raises(CalibrationError, match="'left_shank' was not calibrated"):
        cal.signal("left_shank", "acc")
    with pytest.raises(DeviceError, match="no unit 'pelvis'"):
        calibrate_recording(rec, units=["pelvis"])
    with pytest.raises(CalibrationError, match="'right_thigh' has no data"):
        calibrate_recording(rec, units=["right_thigh"])


@pytest.mark.realdata
def test_ecnsole_with_dead_imus_keeps_pressure(data_dir: Path) -> None:
    rec = gaitscope.read(require(data_dir / "ecnsole" / "insoles_subj11_01.csv"))
    cal = calibrate_recording(rec)
    for unit in ("right_foot", "left_foot"):
        for sensor in ("acc", "gyr", "mag"):
            assert np.isnan(cal.signal(unit, sensor).values).all()
        pressure = cal.signal(unit, "pressure")
        np.testing.assert_array_equal(
            pressure.values, np.asarray(rec.raw(unit, "pressure").values, dtype=float)
        )
    assert len(cal.warnings) == 6


@pytest.mark.realdata
def test_wagyromag_rig_recording(data_dir: Path) -> None:
    rec = gaitscope.read(require(data_dir / "wagyromag_pitch" / "pitch_fast_slow_01.CSV"))
    cal = calibrate_recording(rec, load_set("wagyromag-inmed2014", data_dir=data_dir))
    assert cal.signal("imu", "reference").unit == "deg"
    assert cal.signal("imu", "aux").unit == "counts"
    norm = np.linalg.norm(cal.signal("imu", "acc").values, axis=1)
    assert np.median(norm) == pytest.approx(1.0, abs=0.05)

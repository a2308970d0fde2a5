"""Signal warnings (issue 11 A2, B10; issue 12 C11): implausible values, nominal calibration,
the gyroscope bias read on the rests, and dead inputs — never a silent number."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

import gaitscope
from gaitscope.pipeline import ResultCache, process
from gaitscope.pipeline._plausibility import (
    RANGES,
    PhysicalRange,
    check_range,
    physical_range,
    ranges_table,
)
from gaitscope.recording import Recording
from gaitscope.recording._quality import check_sensor
from gaitscope.recording._sensor_array import SensorArray
from gaitscope.simulate import simulate
from tests.conftest import require


def _kinds(signal: gaitscope.pipeline.Signal) -> set[str]:
    return {w.kind for w in signal.warnings}


def _replace(rec: Recording, unit: str, sensor: str, values: np.ndarray) -> Recording:
    """``rec`` with one sensor's raw array replaced, flagged as the reader would flag it."""
    arr = rec.raw(unit, sensor)
    spec = rec.device.unit(unit).sensors[sensor]
    sensors = {(u, s): rec.raw(u, s) for u in rec.units for s in rec.sensors(u)}
    sensors[(unit, sensor)] = SensorArray(unit, sensor, arr.axes, values, arr.raw_unit)
    flags = [f for f in rec.warnings if (f.unit, f.sensor) != (unit, sensor)]
    flags += check_sensor(unit, sensor, arr.axes, values, spec)
    spikes = {
        (u, s): rec.spike_mask(u, s)
        for u in rec.units
        for s in rec.sensors(u)
        if rec.spike_mask(u, s) is not None and (u, s) != (unit, sensor)
    }
    return Recording(rec.device, rec.time, sensors, rec.metadata, rec.fs, warnings=flags,
                     spikes=spikes)  # fmt: skip


# -- the table ------------------------------------------------------------------------------
def test_range_table_has_one_justified_entry_per_segment_and_angle() -> None:
    keys = [(r.segment, r.angle) for r in RANGES]
    assert len(keys) == len(set(keys))
    assert physical_range("knee", "flexion") is not None
    knee = physical_range("knee", "flexion")
    assert knee is not None and (knee.low, knee.high) == (-15.0, 140.0)
    for seg in ("shank", "thigh", "foot", "trunk"):
        assert physical_range(seg, "pitch") is not None
    trunk = physical_range("trunk", "roll")
    assert trunk is not None and (trunk.low, trunk.high, trunk.while_moving) == (-60, 60, True)
    assert all(len(r.source) > 60 and r.low < r.high for r in RANGES)


def test_docs_show_the_range_table() -> None:
    text = (Path(__file__).resolve().parents[2] / "docs" / "pipeline.md").read_text()
    assert ranges_table() in text


def test_check_range_counts_only_moving_finite_samples() -> None:
    rng = physical_range("trunk", "pitch")
    assert rng is not None
    values = np.zeros(1000)
    values[:500] = 90.0  # lying down...
    moving = np.zeros(1000, dtype=bool)
    moving[500:] = True  # ...then walking upright: no warning
    assert check_range(values, rng, moving) is None
    moving[495:] = True  # 5 of 505 checked samples out (1 %): still none
    assert check_range(values, rng, moving) is None
    moving[480:] = True  # 20 of 520 out: 3.8 %
    warning = check_range(values, rng, moving)
    assert warning is not None and warning.kind == "implausible"
    assert "3.8 %" in warning.message and "−60…+60°" in warning.message
    assert check_range(np.full(10, np.nan), rng, np.ones(10, dtype=bool)) is None


def _reference_warning(values: np.ndarray, rng: PhysicalRange, moving: np.ndarray | None) -> str:
    """The check written as NumPy array passes (its first form): the message, or ""."""
    x = np.asarray(values, dtype=np.float64)
    checked = np.isfinite(x)
    if rng.while_moving:
        if moving is None:
            return ""
        checked &= moving
    n = int(checked.sum())
    if n == 0:
        return ""
    share = 1.0 - (checked & (x >= rng.low) & (x <= rng.high)).sum() / n
    if share <= 0.01:
        return ""
    seen = x[checked]
    where = "of the samples while moving" if rng.while_moving else "of the samples"
    return (
        f"{rng.angle} outside the {rng.segment}'s physical range {rng.label} in "
        f"{100 * share:.1f} % {where} (values {seen.min():.0f}…{seen.max():.0f}°): not a "
        "possible posture there; do not interpret these values"
    )


@pytest.mark.parametrize("dtype", [np.float32, np.float64])
def test_check_range_gives_the_array_formulas_warning(dtype: type) -> None:
    """The one-pass kernel: same share, bounds (inclusive) and extremes as the NumPy form, on
    NaN, ±inf, values exactly at the bounds, with and without the moving mask."""
    gen = np.random.default_rng(5)
    for rng in RANGES:
        for trial in range(12):
            values = gen.normal(0.5 * (rng.low + rng.high), 40.0 * (trial % 4), 3000)
            values[gen.random(3000) < 0.05] = np.nan
            values[:3] = (np.inf, -np.inf, rng.low)
            values[3:6] = rng.high
            values = values.astype(dtype)
            moving = gen.random(3000) < 0.7
            for mask in (moving, None, np.zeros(3000, dtype=bool)):
                got = check_range(values, rng, mask)
                assert (got.message if got else "") == _reference_warning(values, rng, mask)


# -- processed recordings -------------------------------------------------------------------
@pytest.fixture(scope="module")
def gaitwatch() -> Recording:
    return simulate("gaitwatch", 40.0, seed=11).recording()


def test_normal_gait_has_no_implausible_warning(gaitwatch: Recording) -> None:
    """The simulator's walk is physically possible: no false alarm on the fused angles."""
    result = process(gaitwatch, cache=ResultCache())
    fused = [s for s in result.signals.values() if s.id.endswith(("/kf", "/ekf"))]
    assert len(fused) > 10
    assert [s.id for s in fused if "implausible" in _kinds(s)] == []
    assert "right_knee/flexion/kf" in result.signals


def test_drifting_gyroscope_pitch_is_flagged_implausible(gaitwatch: Recording) -> None:
    """A shank gyroscope offset of 20 °/s integrates past ±90° within seconds: the gyro pitch
    is flagged, the KF (corrected by the accelerometer) is not."""
    cal = gaitscope.calibration.load_set("gaitwatch-lab-2014").get("right_shank", "gyr")
    raw = np.asarray(gaitwatch.raw("right_shank", "gyr"), dtype=np.float64)
    offset = 20.0 * np.asarray(cal.k)  # counts of 20 °/s with the calibration's gain (and sign)
    rec = _replace(gaitwatch, "right_shank", "gyr", np.rint(raw + offset).astype(np.int64))
    result = process(rec, cache=ResultCache())
    gyro = result.signal("right_shank/pitch/gyro")
    assert np.nanmax(np.abs(gyro.values)) > 300
    (warning,) = [w for w in gyro.warnings if w.kind == "implausible"]
    assert "shank's physical range −90…+90°" in warning.message
    # the unit named by its label (gaitwatch.yaml), as the CLI and the report list it
    assert warning.message.startswith("Right Shank: pitch outside the shank's"), warning.message
    assert "implausible" not in _kinds(result.signal("right_shank/pitch/kf"))


def test_gaitwatch_lab_set_is_not_flagged_nominal(gaitwatch: Recording) -> None:
    result = process(gaitwatch, cache=ResultCache())
    assert not any("calibration" in _kinds(s) for s in result.signals.values())


@pytest.fixture(scope="module")
def insoles_random() -> tuple[Recording, gaitscope.simulate.Simulation]:
    """ECnsole walk whose sensors have their own (random) calibration: the shipped nominal
    set's gyroscope biases are then wrong by up to ~1.5 °/s, as on another subject's insoles."""
    sim = simulate("ecnsole", 60.0, seed=21, randomize_calibration=True, gyro_drift_dps=0.0)
    return sim.recording(), sim


def test_nominal_set_warns_on_every_signal_it_calibrates(insoles_random) -> None:
    rec, _ = insoles_random
    result = process(rec, cache=ResultCache())
    for s in result.signals.values():
        sensor = s.id.split("/")[1]
        if s.group == "Raw data" or sensor in ("pressure", "load"):
            assert "calibration" not in _kinds(s), s.id
        else:
            assert "calibration" in _kinds(s), s.id
    msg = result.signal("right_foot/pitch/kf").warnings
    assert any("nominal calibration set 'ecnsole-default'" in w.message for w in msg)
    said = [w.message for w in result.signal("right_foot/gyr/y/cal").warnings]
    named = "Right Foot gyroscope calibrated with the nominal calibration set"
    assert any(m.startswith(named) for m in said), said


def test_gyroscope_bias_is_read_on_the_standing_rests(insoles_random) -> None:
    """The bias left by the nominal set is (b_true − b_set)/k_set; processing reads it on the
    standing rests at the start and end, subtracts it and says so."""
    rec, sim = insoles_random
    result = process(rec, cache=ResultCache())
    cal_set = gaitscope.calibration.load_set("ecnsole-default")
    for unit in ("right_foot", "left_foot"):
        true_params = sim.truth.calibration[unit]["gyr"]["parameters"]
        nominal = cal_set.get(unit, "gyr")
        b_true = np.array([true_params[a]["b"] for a in nominal.axes])
        expected = (b_true - np.asarray(nominal.b)) / np.asarray(nominal.k)
        assert np.max(np.abs(expected)) > 0.3  # a bias worth estimating
        bias = result.units[unit].gyro_bias
        assert bias is not None and len(bias.rests) == 2
        assert bias.rests[0].t0 < 5.0 and bias.rests[-1].t1 > rec.time[-1] - 3.0
        np.testing.assert_allclose(bias.rests[0].bias, expected, atol=0.1)
        gyr = result.signal(f"{unit}/gyr/y/cal")
        assert "bias_estimated" in _kinds(gyr)
        # the unit named by its label (ecnsole.yaml: "Right Foot"), not its id
        (said,) = [w.message for w in gyr.warnings if w.kind == "bias_estimated"]
        label = {"right_foot": "Right Foot", "left_foot": "Left Foot"}[unit]
        assert said.startswith(f"{label} gyroscope bias read on the standing rests at "), said
        # at rest the corrected rate is zero
        still = rec.time < 3.0
        assert abs(np.mean(gyr.values[still])) < 0.1
    # exports carry the provenance: where the bias was read, and each signal's warnings
    meta = result.table(["right_foot/gyr/y/cal", "right_foot/pressure/heel/cal"]).metadata
    rests = meta["gyro_bias_from_rests"]["right_foot"]["rests"]
    assert rests[0]["t0_s"] == result.units["right_foot"].gyro_bias.rests[0].t0
    assert [w["kind"] for w in meta["signal_warnings"]["right_foot/gyr/y/cal"]] == [
        "calibration", "bias_estimated",
    ]  # fmt: skip
    assert "right_foot/pressure/heel/cal" not in meta["signal_warnings"]
    # gyro_bias: calibration keeps the set's bias (the drift comes back)
    kept = process(rec, {"gyro_bias": "calibration"}, cache=ResultCache())
    assert kept.units["right_foot"].gyro_bias is None
    assert "bias_estimated" not in _kinds(kept.signal("right_foot/gyr/y/cal"))


# -- dead inputs ----------------------------------------------------------------------------
def test_dead_imu_offers_pressure_and_says_why_nothing_else(tmp_path: Path) -> None:
    path = tmp_path / "dead.csv"
    simulate("ecnsole", 20.0, seed=2, dead_imu="both").write(path)
    rec = gaitscope.read(path)
    result = process(rec, cache=ResultCache())
    ids = set(result.signals)
    for unit, side in (("right_foot", "D"), ("left_foot", "I")):
        pressure = {f"{unit}/pressure/heel/raw", f"{unit}/pressure/heel/cal", f"{unit}/load/total"}
        assert pressure <= ids
        assert not [i for i in ids if i.startswith(f"{unit}/") and i.endswith(("/kf", "/ekf"))]
        assert f"{unit}/acc/x/cal" not in ids and f"{unit}/gyr/y/cal" not in ids
        skipped = result.units[unit].skipped
        assert set(skipped) == {"acc", "gyro", "kf", "ekf"}
        assert skipped["ekf"] == "EKF not run: its accelerometer and gyroscope are dead"
        assert skipped["gyro"] == "Gyro not run: its gyroscope is dead"
        raw = result.signal(f"{unit}/gyr/x/raw")
        (dead,) = raw.warnings
        stuck = rec.raw(unit, "gyr")["x"][0]
        assert dead.kind == "dead_input" and f"x (G{side}Y) = {stuck:g}" in dead.message
        assert dead.message.endswith("not run on this unit (dead inputs): Acc, Gyro, KF, EKF")


def test_dead_imu_real_insoles_offer_pressure(data_dir: Path) -> None:
    """The real file whose two IMUs are dead: pressure is offered, each stuck value named."""
    rec = gaitscope.read(require(data_dir / "ecnsole" / "insoles_subj11_01.csv"))
    result = process(rec, cache=ResultCache())
    assert "right_foot/pressure/heel/cal" in result.signals
    assert "left_foot/load/total" in result.signals
    assert not [s for s in result.signals.values() if s.group == "Orientation"]
    (gyr,) = [f for f in rec.flags("dead_channel") if (f.unit, f.sensor) == ("right_foot", "gyr")]
    assert "x (GDY) = 0, y (GDX) = 10, z (GDZ) = 0 counts" in gyr.message
    (mag,) = [f for f in rec.flags("dead_channel") if (f.unit, f.sensor) == ("right_foot", "mag")]
    assert "y (HDX) = -1792" in mag.message
    assert result.units["left_foot"].skipped["kf"] == (
        "KF not run: its accelerometer and gyroscope are dead"
    )


def test_all_nan_magnetometer_axis_is_dead_input(gaitwatch: Recording) -> None:
    """Issue 12 C11: an all-NaN magnetometer axis gave an all-NaN trunk/yaw/mag without a word.
    The axis is now a dead channel; algorithms needing the magnetometer are not run (and say
    why), those for which it is optional run without it and say so."""
    raw = np.array(gaitwatch.raw("trunk", "mag"), dtype=np.float64)
    raw[:, 1] = np.nan
    rec = _replace(gaitwatch, "trunk", "mag", raw)
    (flag,) = [f for f in rec.flags("dead_channel") if f.sensor == "mag"]
    assert flag.axes == ("y",) and "= NaN" in flag.message
    result = process(rec, {"units": ["trunk"], "orientation": {"trunk": {"mag": {}, "kf": {},
                      "ekf": {}}}}, cache=ResultCache())  # fmt: skip
    assert "trunk/yaw/mag" not in result.signals
    assert result.units["trunk"].skipped["mag"].startswith("Mag not run: its magnetometer is dead")
    ekf = result.signal("trunk/pitch/ekf")
    assert np.isfinite(ekf.values).all()
    assert any(w.kind == "dead_input" and "magnetometer" in w.message for w in ekf.warnings)
    assert "trunk/yaw/kf" not in result.signals  # its heading needs the magnetometer
    assert "trunk/pitch/kf" in result.signals
    assert "trunk/mag/y/cal" not in result.signals

"""Damaged inputs in combination (issue 14 §6): each stride value is measured, and right
against an independent reference, or absent with its reason; never a wrong number.

A gap inside a walking bout beside a dead foot IMU (gaitmap vs its motion capture); a
saturating gyroscope on a shank whose accelerometer is in the wrong unit (UNISS-UNIGE S001 vs
the GAITRite walkway); a lone shank whose orientation failed (the simulator's truth)."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np
import pytest

import gaitscope
from gaitscope import process
from gaitscope.devices import load_device
from gaitscope.gait import analyse
from gaitscope.gait._table import Table
from gaitscope.recording import Recording, SensorArray
from gaitscope.simulate import simulate
from tests.conftest import require
from tests.gait.datasets import UNISS_DEVICE_FILE, uniss_dir, uniss_passes
from tests.gait.foot_datasets import gaitmap_dir, gaitmap_strides, read_gaitmap, score_foot
from tests.gait.recordings import subset
from tests.gait.walkway import Comparison, compare_pass


def _every_row_measured_or_said(st: Table) -> None:
    """Each stride is measured (its stride time finite) or excluded with its reason."""
    excluded = st["excluded"]
    assert all(r for r in st["reason"][excluded])
    assert not any(r for r in st["reason"][~excluded])
    assert np.isfinite(st["stride_time"][~excluded]).all()
    assert np.isnan(st["stride_time"][excluded]).all()


@pytest.mark.realdata
def test_a_gap_in_a_bout_beside_a_dead_foot_imu() -> None:
    """gaitmap's walk with 0.3 s of samples dropped inside a straight left stride and the
    right foot's IMU dead (every channel held at its first value): one line says the right
    IMU is dead and the right side has no stride at all; the left stride over the gap is not
    measured, with its reason; the other left strides keep their lengths against motion
    capture (1.1 cm mean error; the whole walk: under 2.5 cm)."""
    require(gaitmap_dir() / "imu_sample.csv")
    rec = read_gaitmap()
    left = [r for r in gaitmap_strides() if r.side == "left"]
    straight = [r for r in left if not r.turning]
    middle = straight[len(straight) // 2]
    gap = (rec.time > middle.start_s + 0.2) & (rec.time < middle.start_s + 0.5)
    keep = np.flatnonzero(~gap)
    sensors = {}
    for u in rec.units:
        for s in rec.sensors(u):
            raw = rec.raw(u, s)
            v = np.asarray(raw.values)[keep]
            if u == "right_foot":  # a dead IMU: every channel constant
                v = np.repeat(v[:1], v.shape[0], axis=0)
            sensors[(u, s)] = SensorArray(u, s, raw.axes, v, raw.raw_unit)
    meta = dataclasses.replace(rec.metadata, sha256=f"{rec.metadata.sha256}-gap-dead-right")
    damaged = Recording(rec.device, rec.time[keep], sensors, meta, rec.fs)
    gait = analyse(process(damaged), {"disabled": ["pressure_insole"]})
    assert gait.sources == {"left": "foot_imu@left_foot"}
    (dead,) = [w for w in gait.warnings if w.startswith("Right Foot:")]
    assert "the IMU is dead" in dead
    st = gait.strides
    assert set(st["side"]) == {"left"}
    _every_row_measured_or_said(st)
    t0, t1 = rec.time[gap][0], rec.time[gap][-1]
    over = (st["ic_s"] < t1) & (st["next_ic_s"] > t0)
    assert over.sum() == 1 and st["excluded"][over].all()
    assert st["reason"][over][0].startswith("gap or unusable samples in Left Foot")
    assert np.isnan(st["stride_length"][over]).all()
    m = score_foot(st, left)
    assert m["found"] >= m["n"] - 1  # every mocap stride but the one over the gap
    assert m["n_len"] >= len(straight) - 2
    assert m["len_mae"] <= 2.5 and m["len_sd"] <= 3.5  # cm


#: The walkway's contacts lead the IMU clock by about this much (VALIDATION.md).
CLOCK_OFFSET_S = 0.065
#: The clipped gyroscope's range (°/s): S001's right shank swings peak near 430 °/s.
CLIP_DPS = 420.0


@pytest.mark.realdata
def test_a_saturating_gyroscope_on_a_shank_whose_accelerometer_is_in_the_wrong_unit(
    tmp_path: Path,
) -> None:
    """UNISS S001 with the right shank's gyroscope clipped at ±420 °/s (its description's
    range) and its accelerometer's g declared m/s²: the reader flags both; the right strides
    whose swing holds a clipped sample are not measured, with that reason; the others keep
    their stride times against the walkway (less precise without the accelerometer, which
    the one line about it says, with the stride length it costs); the left is untouched."""
    import scipy.io

    mat = scipy.io.loadmat(require(uniss_dir() / "S001-dataMIMU.mat"))
    gyr = mat["MIMU"]["RightShank"][0, 0]["gyr"][0, 0]
    clipped = np.clip(gyr, -CLIP_DPS, CLIP_DPS)
    mat["MIMU"]["RightShank"][0, 0]["gyr"][0, 0] = clipped
    file = tmp_path / "S001-dataMIMU.mat"
    scipy.io.savemat(file, {"MIMU": mat["MIMU"]})
    good = load_device(UNISS_DEVICE_FILE)
    units = []
    for unit in good.units:
        if unit.id == "right_shank":
            sensors = dict(unit.sensors)
            sensors["acc"] = sensors["acc"].model_copy(update={"raw_unit": "m/s^2"})
            sensors["gyr"] = sensors["gyr"].model_copy(update={"adc_range": (-CLIP_DPS, CLIP_DPS)})
            unit = unit.model_copy(update={"sensors": sensors})
        units.append(unit)
    rec = gaitscope.read(file, good.model_copy(update={"units": units}))
    flags = {(f.kind, f.unit, f.sensor) for f in rec.flags()}
    assert {("wrong_unit", "right_shank", "acc"), ("saturation", "right_shank", "gyr")} <= flags
    gait = analyse(process(rec))
    (about,) = [w for w in gait.warnings if w.startswith("Right Shank:")]
    assert "the accelerometer is not used" in about and "no stride length (shank)" in about
    assert "its steps are still timed from its gyroscope, less precisely" in about
    # its shank angle curve goes (no thigh unit: no knee to lose), and the note says so
    assert "shank angles" in about and "knee" not in about
    assert {c.side for c in gait.cycles.values() if c.name == "shank_pitch"} == {"left"}
    st = gait.strides
    _every_row_measured_or_said(st)
    right = st["side"] == "right"
    saturated = st["reason"] == "saturated gyroscope (Right Shank) during swing"
    assert saturated.sum() >= 5 and (right & st["excluded"])[saturated].all()
    # a measured right stride has no clipped sample (from the file itself) in its swing
    time = rec.time
    hit = time[(np.abs(clipped) >= CLIP_DPS).any(axis=1)]
    measured_right = np.flatnonzero(right & ~st["excluded"])
    assert measured_right.shape[0] >= 10
    for i in measured_right:
        assert not ((hit > st["fc_s"][i]) & (hit < st["next_ic_s"][i])).any()
    assert not np.isfinite(st["stride_length"][right]).any()
    # what is given is right: stride times on both sides, stride lengths on the left
    measured = ~st["excluded"]
    contacts = np.unique(np.concatenate([st["ic_s"][measured], st["next_ic_s"][measured]]))
    for side, length_pct in (("right", None), ("left", 5.0)):
        strides = [(st["ic_s"][i], st["next_ic_s"][i], side, st["stride_length"][i])
                   for i in np.flatnonzero(measured & (st["side"] == side))]  # fmt: skip
        out = Comparison()
        for p in uniss_passes("S001"):
            out.add(compare_pass(p, contacts, strides, CLOCK_OFFSET_S))
        m = out.metrics()
        assert len(out.duration) >= 5, side
        # (right: the contacts without the accelerometer's heel-strike impact, 17 ms; 5 ms
        # with it, as the left's 7 ms)
        assert m["duration_mae_ms"] < (25.0 if side == "right" else 10.0), (side, m)
        if length_pct is not None:
            assert m["length_mae_pct"] < length_pct, m


def test_a_lone_shank_whose_orientation_failed() -> None:
    """The simulated walk's right shank alone, every orientation's angles NaN, the leg angles
    asked from the orientation: one line says the orientation failed and which angles are not
    measured (not a second one from the leg angles); no angle is given; the strides' times
    match the simulator's truth within 30 ms, and their lengths (from the gyroscope and the
    accelerometer, not the orientation) are those of the intact unit (the simulated default
    walker's shank stride length is 29 % off its truth: VALIDATION.md, not compared here)."""
    sim = simulate("gaitwatch", 50.0, seed=3)
    result = process(subset(sim.recording(), units=("right_shank",)))
    shank = result.units["right_shank"]
    broken = {
        name: dataclasses.replace(o, angles={a: np.full_like(v, np.nan)
                                             for a, v in o.angles.items()})
        for name, o in shank.orientation.items()
    }  # fmt: skip
    failed_result = dataclasses.replace(
        result, units={"right_shank": dataclasses.replace(shank, orientation=broken)}
    )
    config = {"parameters": {"leg_angles": {"angle_source": "orientation"}}}
    gait = analyse(failed_result, config)
    # the stride-length notes (a pause, the turns) are the intact unit's too: not the failure's
    intact_notes = set(analyse(result, config).warnings)
    (failed,) = [w for w in gait.warnings if w.startswith("Right Shank:") and w not in intact_notes]
    assert failed.startswith("Right Shank: orientation (kf) failed on 100 % of the samples")
    assert "are not measured for it" in failed
    st = gait.strides
    _every_row_measured_or_said(st)
    for name, unit in st.units.items():
        if unit == "deg" and st[name].dtype.kind == "f":
            assert not np.isfinite(st[name]).any(), name
    intact = analyse(result, config).strides
    np.testing.assert_array_equal(st["stride_length"], intact["stride_length"])
    truth = sim.truth.strides["right"]
    starts = np.array([s["start_s"] for s in truth])
    matched = 0
    for i in np.flatnonzero(~st["excluded"]):
        j = int(np.argmin(np.abs(starts - st["ic_s"][i])))
        if abs(starts[j] - st["ic_s"][i]) > 0.1:
            continue
        matched += 1
        assert abs(st["stride_time"][i] - (truth[j]["stop_s"] - truth[j]["start_s"])) < 0.03
    assert matched >= 0.9 * (~st["excluded"]).sum() > 20

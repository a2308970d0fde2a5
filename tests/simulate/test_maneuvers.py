"""Calibration maneuvers: static poses read ±1 g where the truth says, known turns integrate
to their angle about their axis, random rotations cover the sphere, and the sessions' raw
counts give back the true parameters with the textbook estimates."""

from __future__ import annotations

import numpy as np
import pytest

from gaitscope.exceptions import DeviceError, ParameterError
from gaitscope.simulate import MANEUVER_KINDS, Simulation, simulate_calibration_session


def _intervals(sim: Simulation, kind: str, moving: bool | None = None) -> list[dict]:
    return [
        m
        for m in sim.truth.maneuvers
        if m["kind"] == kind and (moving is None or m["moving"] == moving)
    ]


def test_static_poses_read_gravity_along_their_up_direction(calibrated_walk: Simulation) -> None:
    truth = calibrated_walk.truth
    poses = [
        m
        for m in _intervals(calibrated_walk, "static", moving=False)
        if m["label"].startswith("static pose")
    ]
    assert len(poses) >= 12
    ups = np.array([p["up_body"] for p in poses])
    for p in poses:
        sl = slice(p["start"], p["stop"])
        assert np.allclose(truth.signals["trunk"]["acc"][sl], p["up_body"], atol=1e-12)
        assert np.allclose(
            truth.signals["right_shank"]["acc"][sl], np.array(p["up_body"])[[0, 2]], atol=1e-12
        )
        assert np.allclose(truth.signals["trunk"]["gyr"][sl], 0.0)
    # Every face of the cube: ±1 g on x, y and z (the two-point poses of the leg axes).
    for axis in range(3):
        for sign in (1.0, -1.0):
            assert np.any(np.isclose(ups[:, axis], sign))
    # Well spread: the poses' directions are not confined to a cone or a plane.
    assert np.linalg.svd(ups - ups.mean(axis=0), compute_uv=False).min() > 1.0


def test_known_turns_integrate_to_their_angle(calibrated_walk: Simulation) -> None:
    truth = calibrated_walk.truth
    turns = _intervals(calibrated_walk, "rotation", moving=True)
    assert sorted(t["label"][-1] for t in turns) == ["x", "x", "y", "y", "z", "z"]
    dt = 1.0 / truth.fs
    for t in turns:
        sl = slice(t["start"] - 1, t["stop"] + 1)
        rate = truth.signals["trunk"]["gyr"][sl]
        angle = np.sum(0.5 * (rate[1:] + rate[:-1]), axis=0) * dt
        assert np.allclose(angle, np.array(t["axis"]) * t["angle_deg"], atol=1e-3)
        assert t["angle_deg"] == pytest.approx(180.0)
    # Rests surround every turn.
    for t in turns:
        before = truth.signals["trunk"]["gyr"][t["start"] - 50 : t["start"]]
        assert np.allclose(before, 0.0)


def test_random_rotations_cover_the_sphere(calibrated_walk: Simulation) -> None:
    truth = calibrated_walk.truth
    moving = _intervals(calibrated_walk, "random")
    sl = slice(moving[0]["start"], moving[-1]["stop"])
    m = truth.signals["trunk"]["mag"][sl]
    octants = {tuple(v) for v in (m > 0).astype(int)}
    assert len(octants) == 8
    u = m / np.linalg.norm(m, axis=1, keepdims=True)
    assert np.linalg.eigvalsh(u.T @ u / u.shape[0]).min() > 0.15


def test_the_mount_joins_the_jig_to_the_body_smoothly(calibrated_walk: Simulation) -> None:
    truth = calibrated_walk.truth
    mount = next(a for a in truth.activities if a["kind"] == "mount")
    i = mount["stop"]
    for unit in ("trunk", "left_arm", "right_thigh"):
        for sensor, values in truth.signals[unit].items():
            steps = np.abs(np.diff(values[i - 40 : i + 2], axis=0)).max(axis=1)
            assert steps[-1] <= steps[:-2].max() + 1e-12, (unit, sensor)
        for name in ("yaw", "pitch", "roll"):
            a = truth.angles[unit][name]
            assert abs(a[i] - a[i - 1]) < 1e-6
    # The walk starts after the mount and the standing period.
    walk = next(a for a in truth.activities if a["kind"] == "walk")
    assert walk["start_s"] == pytest.approx(mount["stop_s"] + truth.parameters["stand_start_s"])


@pytest.mark.parametrize("kind", ["acc1d", "acc3d", "gyro", "mag", "imu"])
def test_sessions_hold_their_truth(kind: str) -> None:
    unit, sensor = (
        ("right_shank", "acc")
        if kind == "acc1d"
        else ("trunk", {"acc3d": "acc", "gyro": "gyr", "mag": "mag", "imu": "acc"}[kind])
    )
    sim = simulate_calibration_session("gaitwatch", unit, sensor, kind, seed=1)
    truth = sim.truth
    assert truth.focus == {"unit": unit, "sensor": sensor, "kind": kind}
    assert truth.calibration[unit][sensor]["model"] in ("two_point", "ellipsoid", "gyro_bias_scale")
    assert truth.parameters["calibration_source"] == "random"
    assert truth.maneuvers and truth.maneuvers[0]["start"] == 0
    assert truth.maneuvers[-1]["stop"] <= sim.n_samples
    rec = sim.recording()
    assert rec.n_samples == sim.n_samples


def test_two_point_session_gives_back_k_and_b() -> None:
    sim = simulate_calibration_session("gaitwatch", "left_thigh", "acc", "acc1d", seed=3)
    raw = np.asarray(sim.recording().raw("left_thigh", "acc"))
    params = sim.truth.calibration["left_thigh"]["acc"]["parameters"]
    poses = _intervals(sim, "static", moving=False)
    for i, axis in enumerate(("x", "z")):
        up = [p for p in poses if np.isclose(p["up_body"][{"x": 0, "z": 2}[axis]], 1.0)]
        down = [p for p in poses if np.isclose(p["up_body"][{"x": 0, "z": 2}[axis]], -1.0)]
        r_up = np.mean(np.concatenate([raw[p["start"] : p["stop"], i] for p in up]))
        r_down = np.mean(np.concatenate([raw[p["start"] : p["stop"], i] for p in down]))
        k = 2.0 / (r_up - r_down)  # k·r₊ + b = 1, k·r₋ + b = −1
        b = 1.0 - k * r_up
        assert k == pytest.approx(params[axis]["k"], rel=1e-3)
        assert b == pytest.approx(params[axis]["b"], abs=2e-3)


def test_gyro_session_gives_back_scale_and_bias() -> None:
    sim = simulate_calibration_session(
        "gaitwatch", "trunk", "gyr", "gyro", seed=4, gyro_drift_dps=0.0
    )
    raw = np.asarray(sim.recording().raw("trunk", "gyr"), dtype=float)
    params = sim.truth.calibration["trunk"]["gyr"]["parameters"]
    rests = _intervals(sim, "static", moving=False)
    bias = np.mean(np.concatenate([raw[p["start"] : p["stop"]] for p in rests]), axis=0)
    dt = 1.0 / sim.fs
    for t in _intervals(sim, "rotation", moving=True):
        axis = "xyz".index(t["label"][-1])
        counts = np.sum(raw[t["start"] : t["stop"], axis] - bias[axis]) * dt  # counts·s
        k = counts / t["angle_deg"]
        assert k == pytest.approx(params["xyz"[axis]]["k"], rel=2e-3)
        assert bias[axis] == pytest.approx(params["xyz"[axis]]["b"], abs=0.2)


def test_insole_ferraris_session() -> None:
    sim = simulate_calibration_session(
        "ecnsole", "left_foot", "acc", "imu", seed=2, rotation_deg=360.0
    )
    turns = _intervals(sim, "rotation", moving=True)
    assert [t["angle_deg"] for t in turns] == [360.0] * 6
    faces = [
        p for p in _intervals(sim, "static", moving=False) if p["label"].startswith("static pose")
    ]
    assert len(faces) == 7  # six faces and level again
    assert np.all(np.asarray(sim.recording().raw("left_foot", "pressure")) < 20)  # not worn


def test_bad_sessions_are_refused() -> None:
    assert set(MANEUVER_KINDS) >= {"acc1d", "acc3d", "gyro", "mag", "imu"}
    with pytest.raises(ParameterError, match="unknown calibration kind"):
        simulate_calibration_session("gaitwatch", "trunk", "acc", "spin")
    with pytest.raises(ParameterError, match="calibrates gyr, not 'acc'"):
        simulate_calibration_session("gaitwatch", "trunk", "acc", "gyro")
    with pytest.raises(ParameterError, match="no 'mag' sensor"):
        simulate_calibration_session("gaitwatch", "left_arm", "mag", "mag")
    with pytest.raises(DeviceError, match="no unit 'head'"):
        simulate_calibration_session("gaitwatch", "head", "acc", "acc3d")

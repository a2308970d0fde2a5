"""Frame and axis conventions (docs/conventions.md), checked against analytic poses.

These catch the classic mix-ups between libraries: a 90° yaw offset (ENU vs NED), a 180° roll
(z up vs down) and a flipped accelerometer sign.
"""

from __future__ import annotations

import math

import imufusion
import numpy as np
import pytest
from ahrs.filters import Madgwick as AhrsMadgwick

from gaitscope.orientation import (
    SegmentSignals,
    apply,
    change_frame,
    estimate,
    estimate_angle,
    euler_to_quat,
    leg_pitch,
    list_algorithms,
    quat_from_acc_mag,
    quat_multiply,
    quat_rotate,
    quat_to_euler,
    tilt_compensated_heading,
    tilt_from_acc,
)
from gaitscope.validation import orientation_errors
from tests.orientation.motion import FIELD_NED, G, static

THREE_D = [a.name for a in list_algorithms(kind="orientation") if a.source == "gaitscope"]
POSES = [(0.0, 0.0, 0.0), (30.0, 20.0, -10.0), (-120.0, -35.0, 150.0), (170.0, 60.0, 80.0)]
R_ENU_FROM_NED = np.array([[0.0, 1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, -1.0]])


def _matrix(yaw: float, pitch: float, roll: float) -> np.ndarray:
    """R = Rz(ψ)·Ry(θ)·Rx(φ), written out independently of the quaternion code."""
    y, p, r = np.radians([yaw, pitch, roll])
    rz = np.array([[math.cos(y), -math.sin(y), 0], [math.sin(y), math.cos(y), 0], [0, 0, 1]])
    ry = np.array([[math.cos(p), 0, math.sin(p)], [0, 1, 0], [-math.sin(p), 0, math.cos(p)]])
    rx = np.array([[1, 0, 0], [0, math.cos(r), -math.sin(r)], [0, math.sin(r), math.cos(r)]])
    return rz @ ry @ rx


@pytest.mark.parametrize("pose", POSES)
def test_euler_quaternion_and_rotation_agree_with_the_matrix(
    pose: tuple[float, float, float],
) -> None:
    q = euler_to_quat(*np.radians(pose))
    v = np.array([0.3, -1.2, 2.0])
    np.testing.assert_allclose(quat_rotate(q, v), _matrix(*pose) @ v, atol=1e-12)
    np.testing.assert_allclose(np.degrees(quat_to_euler(q)), pose, atol=1e-9)


def test_enu_equivalent_of_a_level_north_facing_sensor() -> None:
    q_enu = change_frame(np.array([1.0, 0.0, 0.0, 0.0]), "NED", "ENU")
    np.testing.assert_allclose(quat_rotate(q_enu, np.eye(3)).T, R_ENU_FROM_NED.T, atol=1e-12)
    np.testing.assert_allclose(np.degrees(quat_to_euler(q_enu)), [90.0, 0.0, 180.0], atol=1e-9)


@pytest.mark.parametrize("pose", POSES)
def test_accelerometer_and_magnetometer_give_the_pose(pose: tuple[float, float, float]) -> None:
    r = _matrix(*pose)
    f = r.T @ np.array([0.0, 0.0, -1.0])  # specific force in g: up reads +1
    m = r.T @ FIELD_NED
    pitch, roll = tilt_from_acc(f[0], f[1], f[2])
    assert float(pitch) == pytest.approx(pose[1], abs=1e-9)
    assert float(roll) == pytest.approx(pose[2], abs=1e-9)
    heading = tilt_compensated_heading(m[0], m[1], m[2], pitch, roll)
    assert float(heading) == pytest.approx(pose[0], abs=1e-9)
    q = quat_from_acc_mag(f, m)
    assert orientation_errors(q[None], euler_to_quat(*np.radians(pose))[None]).total[0] < 1e-6


@pytest.mark.parametrize("theta", [-170.0, -95.0, -30.0, 0.0, 45.0, 120.0])
def test_leg_pitch_of_a_segment_pitched_by_theta(theta: float) -> None:
    # docs/conventions.md: at rest a segment pitched by θ reads f_x = sin θ, f_z = −cos θ.
    t = math.radians(theta)
    assert float(leg_pitch(math.sin(t), -math.cos(t))) == pytest.approx(theta, abs=1e-9)


@pytest.mark.parametrize("name", THREE_D)
@pytest.mark.parametrize("pose", POSES[:3])
def test_static_pose_in_both_frames(name: str, pose: tuple[float, float, float]) -> None:
    m = static(*pose, n=3000)
    truth = euler_to_quat(*np.radians(pose))
    for frame in ("NED", "ENU"):
        out = estimate(name, fs=m.fs, gyr=m.gyr, acc=m.acc, mag=m.mag, frame=frame)
        assert out.frame == frame
        ref = change_frame(truth, "NED", frame)
        err = orientation_errors(out.quat[-100:], np.tile(ref, (100, 1))).total
        assert np.max(err) < 0.2, f"{name} {frame}: {np.max(err):.3f}°"
    ned = estimate(name, fs=m.fs, gyr=m.gyr, acc=m.acc, mag=m.mag)
    np.testing.assert_allclose(ned.euler_deg[-1], pose, atol=0.2)
    enu = estimate(name, fs=m.fs, gyr=m.gyr, acc=m.acc, mag=m.mag, frame="ENU")
    # The same physical pose in ENU is R_ENU←NED·R: compare matrices, not angle triplets.
    r_enu = quat_rotate(enu.quat[-1], np.eye(3)).T
    np.testing.assert_allclose(r_enu, R_ENU_FROM_NED @ _matrix(*pose), atol=5e-3)


def test_level_north_facing_unit_reads_zero_angles() -> None:
    m = static(0.0, 0.0, 0.0, n=1000)
    unit = SegmentSignals.from_arrays(
        m.fs, "trunk", acc=m.acc_g, gyr=m.gyr_dps, mag=m.mag / 100.0, unit="trunk"
    )
    for name in ("acc", "gyro", "kf", "mag", "double_kf", "ekf", "madgwick", "vqf"):
        result = apply(name, unit)
        for angle, values in result.angles.items():
            assert abs(values[-1]) < 0.05, f"{name} {angle} = {values[-1]}"


def test_same_pose_as_imufusion_and_ahrs() -> None:
    """The reference libraries agree once their conventions are set right.

    imufusion ignores ``AhrsSettings(convention=...)``: the attribute must be set after
    construction; the ``ahrs`` filters expect the accelerometer sign flipped (gravity, not
    specific force) to work in NED.
    """
    pose = (30.0, 20.0, -10.0)
    m = static(*pose, n=4000)
    ours = estimate("madgwick", fs=m.fs, gyr=m.gyr, acc=m.acc, mag=m.mag).quat[-1]

    ahrs = AhrsMadgwick(gyr=m.gyr, acc=-m.acc, mag=m.mag, frequency=m.fs).Q[-1]
    settings = imufusion.AhrsSettings()
    settings.convention = imufusion.CONVENTION_NED
    fusion = imufusion.Ahrs()
    fusion.set_settings(settings)
    fusion.set_sample_period(1.0 / m.fs)
    for i in range(m.quat.shape[0]):
        fusion.update(m.gyr_dps[i], m.acc_g[i], m.mag[i])
    for other in (ahrs, fusion.get_quaternion()):
        angle = orientation_errors(ours[None], np.asarray(other)[None]).total[0]
        assert angle < 0.2
    np.testing.assert_allclose(np.degrees(quat_to_euler(ours)), pose, atol=0.1)


def test_positive_rates_increase_the_angles() -> None:
    """Right-hand rule: +ω_y raises pitch, +ω_x raises roll, +ω_z turns east (yaw up)."""
    n, fs = 200, 100.0
    for axis, angle in (("y", "pitch"), ("x", "roll"), ("z", "yaw")):
        unit = SegmentSignals(fs=fs, segment="arm", gyr={axis: np.full(n, 10.0)})
        result = apply("int", unit)
        assert result.angles[angle][-1] == pytest.approx(10.0 * (n - 1) / fs)
    rate = np.full(n, 10.0)
    assert estimate_angle("gyro", fs=fs, rate=rate, angle=np.zeros(n))[-1] > 0


def test_estimate_quaternion_rotates_body_vectors_into_the_earth_frame() -> None:
    m = static(30.0, 20.0, -10.0, n=2000)
    q = estimate("vqf", fs=m.fs, gyr=m.gyr, acc=m.acc, mag=m.mag).quat[-1]
    # The measured specific force, rotated into NED, points up (−z) with magnitude g.
    np.testing.assert_allclose(quat_rotate(q, m.acc[-1]), [0.0, 0.0, -G], atol=0.02)
    north = quat_rotate(q, m.mag[-1])
    assert abs(math.degrees(math.atan2(north[1], north[0]))) < 0.2
    np.testing.assert_allclose(quat_multiply(q, [1, 0, 0, 0]), q)

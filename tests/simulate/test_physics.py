"""Physical consistency: gyroscopes integrate to the true angles, static accelerometers read
1 g in the documented direction, the magnetometer sees Munich's field, accelerations are the
second derivative of the sensors' trajectories."""

from __future__ import annotations

import numpy as np
import pytest

from gaitscope.constants import MUNICH_FIELD_GAUSS
from gaitscope.devices import load_device
from gaitscope.simulate import Simulation
from gaitscope.simulate.body.impacts import _wavelet
from gaitscope.simulate.body.jets import Jet
from gaitscope.simulate.body.motions import _evaluate as evaluate_walk
from gaitscope.simulate.body.rotations import specific_force_g
from gaitscope.simulate.body.units import BodySettings, body_kinematics
from gaitscope.simulate.body.walk_plan import GaitSettings, plan_walk


def _rotate(q: np.ndarray, v: np.ndarray) -> np.ndarray:
    """v_earth = q ⊗ v ⊗ q* for arrays of unit quaternions (scalar first)."""
    w, x, y, z = q.T
    R = np.empty((q.shape[0], 3, 3))
    R[:, 0] = np.stack([1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)], 1)
    R[:, 1] = np.stack([2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)], 1)
    R[:, 2] = np.stack([2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)], 1)
    return np.einsum("nij,nj->ni", R, v)


def _integrate_quaternion(q0: np.ndarray, omega_dps: np.ndarray, dt: float) -> np.ndarray:
    """Integrate body rates with the exact rotation of the mean rate over each step."""
    w = np.deg2rad(0.5 * (omega_dps[1:] + omega_dps[:-1])) * dt
    angle = np.linalg.norm(w, axis=1)
    axis = w / np.where(angle > 0, angle, 1.0)[:, None]
    dq = np.column_stack([np.cos(angle / 2), np.sin(angle / 2)[:, None] * axis])
    q = np.empty((omega_dps.shape[0], 4))
    q[0] = q0
    for i in range(dq.shape[0]):
        a, b = q[i], dq[i]
        q[i + 1] = [
            a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3],
            a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
            a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1],
            a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0],
        ]
    return q


def _angle_between_deg(q1: np.ndarray, q2: np.ndarray) -> np.ndarray:
    return np.rad2deg(2 * np.arccos(np.clip(np.abs(np.einsum("ij,ij->i", q1, q2)), 0, 1)))


@pytest.mark.parametrize("unit", ["right_shank", "right_thigh", "left_shank", "left_thigh"])
def test_integrated_leg_gyro_gives_the_true_pitch(clean_walk: Simulation, unit: str) -> None:
    truth = clean_walk.truth
    rate = truth.signals[unit]["gyr"][:, 0]
    pitch = truth.angles[unit]["pitch"]
    dt = 1.0 / truth.fs
    integrated = pitch[0] + np.concatenate(([0.0], np.cumsum(0.5 * (rate[1:] + rate[:-1]) * dt)))
    assert np.abs(integrated - pitch).max() < 0.05


def test_integrated_trunk_gyro_gives_the_true_orientation(clean_walk: Simulation) -> None:
    truth = clean_walk.truth
    q_true = truth.quaternions["trunk"]
    q = _integrate_quaternion(q_true[0], truth.signals["trunk"]["gyr"], 1.0 / truth.fs)
    assert _angle_between_deg(q, q_true).max() < 0.1


def test_foot_gyro_integrates_to_the_true_orientation_on_a_fine_grid() -> None:
    # The insoles record at 20 Hz; check the foot model itself at 1 kHz.
    gait_settings = GaitSettings()
    plan = plan_walk(gait_settings, 2.0, 28.0, (0.0, 30.0), np.random.default_rng(0))
    time = np.arange(0.0, 30.0, 0.001)
    gait = evaluate_walk(plan, time)
    device = load_device("ecnsole")
    kin = body_kinematics(device.unit("left_foot"), gait, BodySettings())
    from gaitscope.simulate.body.rotations import quaternion_from_matrix

    q_true = quaternion_from_matrix(kin.motion.R)
    q = _integrate_quaternion(q_true[0], np.rad2deg(kin.motion.omega), 0.001)
    assert _angle_between_deg(q, q_true).max() < 0.05


def _standing(sim: Simulation) -> np.ndarray:
    mask = np.zeros(sim.n_samples, dtype=bool)
    for a in sim.truth.activities:
        if a["kind"] == "stand":
            mask[a["start"] : a["stop"]] = True
    return mask


def test_standing_legs_read_one_g_along_their_pitch(clean_walk: Simulation) -> None:
    truth = clean_walk.truth
    still = _standing(clean_walk)
    # The envelope is exactly zero only before the walk starts (and after it stops).
    still &= (truth.time < truth.parameters["stand_start_s"]) | (truth.time > 57.0)
    for unit in ("right_shank", "left_thigh"):
        f = truth.signals[unit]["acc"][still]  # axes x, z
        theta = np.deg2rad(truth.angles[unit]["pitch"][still])
        assert np.allclose(f[:, 0], np.sin(theta), atol=1e-12)
        assert np.allclose(f[:, 1], -np.cos(theta), atol=1e-12)


def test_standing_trunk_reads_gravity_in_its_own_axes(clean_walk: Simulation) -> None:
    truth = clean_walk.truth
    still = _standing(clean_walk) & (truth.time < truth.parameters["stand_start_s"])
    f = truth.signals["trunk"]["acc"][still]
    assert np.allclose(np.linalg.norm(f, axis=1), 1.0, atol=1e-12)
    up_earth = _rotate(truth.quaternions["trunk"][still], f)
    assert np.allclose(up_earth, [0.0, 0.0, -1.0], atol=1e-9)
    # Forward lean of 5° is a pitch of −5°: the trunk's X axis tips down, f_x = sin(−5°).
    assert np.allclose(f[:, 0], np.sin(np.deg2rad(-5.0)), atol=1e-9)


def test_magnetometer_sees_the_local_field(clean_walk: Simulation, insole_walk: Simulation) -> None:
    inc = np.deg2rad(64.0)
    expected = MUNICH_FIELD_GAUSS * np.array([np.cos(inc), 0.0, np.sin(inc)])
    for sim, unit in ((clean_walk, "trunk"), (insole_walk, "left_foot")):
        m = sim.truth.signals[unit]["mag"]
        assert np.allclose(np.linalg.norm(m, axis=1), MUNICH_FIELD_GAUSS, atol=1e-12)
        assert np.allclose(_rotate(sim.truth.quaternions[unit], m), expected, atol=1e-9)


@pytest.mark.parametrize("unit", ["right_shank", "left_thigh", "right_arm", "trunk"])
def test_walking_acceleration_is_the_trajectory_second_derivative(unit: str) -> None:
    # fine enough for the 15 Hz heel-strike shocks, and for the O(h) error of the finite
    # differences at the planted legs' C² joins (their jerk jumps)
    h = 0.000125
    plan = plan_walk(GaitSettings(), 2.0, 38.0, (0.0, 40.0), np.random.default_rng(1))
    time = np.arange(4.0, 16.0, h)  # walking start, straight walking and the first turn
    gait = evaluate_walk(plan, time)
    kin = body_kinematics(load_device("gaitwatch").unit(unit), gait, BodySettings(impact_g=2.0))
    p = kin.position
    fd = np.gradient(np.gradient(p.v, h, axis=0), h, axis=0)
    inner = slice(10, -10)
    err = np.abs(fd - p.d2)[inner]
    assert err.max() < 0.01 * np.abs(p.d2).max()
    # ... and the accelerometer is its specific force: f·g0 rotated to NED, minus g, is p̈.
    f = specific_force_g(kin.motion, p.d2)
    a = np.einsum("nij,nj->ni", kin.motion.R, f) * 9.80665 + np.array([0.0, 0.0, 9.80665])
    assert np.allclose(a, p.d2, atol=1e-9)


def test_foot_acceleration_is_its_trajectory_second_derivative() -> None:
    h = 0.00025
    plan = plan_walk(GaitSettings(), 2.0, 18.0, (0.0, 20.0), np.random.default_rng(2))
    time = np.arange(1.0, 11.0, h)
    gait = evaluate_walk(plan, time)
    kin = body_kinematics(
        load_device("ecnsole").unit("right_foot"), gait, BodySettings(impact_g=2.0)
    )
    p = kin.position
    fd = np.gradient(np.gradient(p.v, h, axis=0), h, axis=0)
    err = np.abs(fd - p.d2)[10:-10]
    # Quintic joins are C² (jerk jumps), so finite differences err by O(h) right at them.
    assert err.max() < 0.01 * np.abs(p.d2).max()
    assert np.median(err) < 1e-4


def test_heel_strike_shock_derivatives_are_exact() -> None:
    # Check the shock's jet on a 1 µs grid.
    h = 1e-6
    tau = np.arange(-0.002, 0.05, h)
    w = _wavelet(Jet.time(tau))
    inner = slice(5, -5)
    assert np.abs(np.gradient(w.v, h) - w.d1)[inner].max() < 1e-6 * np.abs(w.d1).max()
    assert np.abs(np.gradient(w.d1, h) - w.d2)[inner].max() < 1e-3 * np.abs(w.d2).max()
    assert np.all(w.v[tau <= 0] == 0.0) and np.all(w.d2[tau <= 0] == 0.0)


def test_heel_strike_shock_has_the_requested_peak() -> None:
    h = 0.0005
    plan = plan_walk(GaitSettings(), 2.0, 28.0, (0.0, 30.0), np.random.default_rng(3))
    gait = evaluate_walk(plan, np.arange(0.0, 30.0, h))
    shank = load_device("gaitwatch").unit("left_shank")
    smooth = body_kinematics(shank, gait, BodySettings(impact_g=0.0)).position.d2
    shaken = body_kinematics(shank, gait, BodySettings(impact_g=3.0)).position.d2
    shock = np.linalg.norm(shaken - smooth, axis=1) / 9.80665
    contacts = plan.event_times("left", "initial_contact")
    steady = contacts[(contacts > 5.0) & (contacts < 25.0)]
    for t0, amplitude in zip(steady, plan.amplitude(steady).v, strict=True):
        window = (gait.time >= t0) & (gait.time < t0 + 0.1)
        assert shock[window].max() == pytest.approx(3.0 * amplitude, rel=0.02)
        assert np.all(shock[(gait.time > t0 - 0.3) & (gait.time < t0 - 0.01)] < 1e-6)

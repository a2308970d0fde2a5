"""The rest-referenced heading of ``vqf_magref`` on a synthetic magnetic disturbance."""

from __future__ import annotations

import numpy as np
from vqf import VQF

from gaitscope.orientation import estimate, quat_rotate
from gaitscope.validation import orientation_errors
from tests.orientation.motion import FIELD_NED, Motion, from_euler_deg, noisy

FS = 100.0


def disturbed_walk(shift_from: float = 40.0, shift_to: float = 70.0) -> tuple[Motion, np.ndarray]:
    """20 s rest, 80 s of turning, 20 s rest; between ``shift_from`` and ``shift_to`` s the
    field is rotated 25° in azimuth and 8° in dip, and 7 % stronger (a nearby iron structure)."""
    n = int(120 * FS)
    t = np.arange(n) / FS
    moving = (t > 20) & (t < 100)
    yaw = np.where(moving, 90.0 * np.sin(2 * np.pi * (t - 20) / 20.0), 0.0)
    pitch = np.where(moving, 10.0 * np.sin(2 * np.pi * (t - 20) / 3.0), 0.0)
    m = noisy(from_euler_deg(yaw, pitch, np.zeros(n), FS), seed=9, gyr_bias_dps=(0.1, -0.1, 0.3))
    inside = (t >= shift_from) & (t < shift_to)
    az, dip = np.radians(25.0), np.radians(8.0)
    rz = np.array([[np.cos(az), -np.sin(az), 0], [np.sin(az), np.cos(az), 0], [0, 0, 1]])
    ry = np.array([[np.cos(dip), 0, np.sin(dip)], [0, 1, 0], [-np.sin(dip), 0, np.cos(dip)]])
    disturbed_ned = 1.07 * rz @ ry @ FIELD_NED
    conj = m.quat * np.array([1, -1, -1, -1])
    mag = m.mag.copy()
    mag[inside] = quat_rotate(conj[inside], disturbed_ned) + (
        m.mag[inside] - quat_rotate(conj[inside], FIELD_NED)
    )
    return Motion(m.fs, m.quat, m.gyr, m.acc, mag), inside


def test_rejects_a_field_that_differs_from_the_rest_reference() -> None:
    m, inside = disturbed_walk()
    ours = estimate("vqf_magref", fs=FS, gyr=m.gyr, acc=m.acc, mag=m.mag)
    vqf = estimate("vqf", fs=FS, gyr=m.gyr, acc=m.acc, mag=m.mag)
    accepted = ours.extra["mag_accepted"]
    assert accepted[~inside].mean() > 0.95 and accepted[inside].mean() < 0.05
    err_ours = orientation_errors(ours.quat, m.quat).heading
    err_vqf = orientation_errors(vqf.quat, m.quat).heading
    late = np.arange(m.quat.shape[0]) / FS
    window = (late > 50) & (late < 70)
    assert np.sqrt(np.mean(err_ours[window] ** 2)) < 2.0
    assert np.sqrt(np.mean(err_vqf[window] ** 2)) > 2 * np.sqrt(np.mean(err_ours[window] ** 2))


def test_a_changed_field_is_adopted_after_a_long_rest() -> None:
    # Disturbed from 40 s to the end: the last 20 s of rest in the new field exceed a 10 s
    # max_rejection, so the field seen at rest becomes the reference and is accepted again.
    m, _ = disturbed_walk(40.0, 120.0)
    out = estimate("vqf_magref", fs=FS, gyr=m.gyr, acc=m.acc, mag=m.mag, max_rejection=10.0)
    t = np.arange(m.quat.shape[0]) / FS
    accepted = out.extra["mag_accepted"]
    assert accepted[(t > 45) & (t < 100)].mean() < 0.05
    assert accepted[t > 115].mean() > 0.9


def test_without_magnetometer_it_is_vqf_six_d() -> None:
    m, _ = disturbed_walk()
    six = estimate("vqf_magref", fs=FS, gyr=m.gyr, acc=m.acc, frame="ENU").quat
    ref = VQF(1.0 / FS).updateBatch(np.ascontiguousarray(m.gyr), np.ascontiguousarray(m.acc))
    np.testing.assert_allclose(six, ref["quat6D"], atol=1e-12)

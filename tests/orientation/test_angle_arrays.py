"""The angle arrays the algorithms return: each its own contiguous (N,) array, made without
stacked or converted copies (the angles of a 1-hour recording are 5.8 MB each)."""

from __future__ import annotations

import numpy as np

from gaitscope.orientation.core.quaternion import euler_angles, quat_normalize, quat_to_euler
from gaitscope.orientation.core.signals import Orientation
from gaitscope.orientation.core.tilt import leg_pitch, tilt_from_acc

N = 200_000


def _quats() -> np.ndarray:
    q = np.random.default_rng(8).normal(size=(N, 4))
    q[5] = np.nan
    return quat_normalize(q)


def test_body_angles_are_contiguous_arrays_of_the_stacked_euler_angles_in_degrees() -> None:
    q = _quats()
    angles = Orientation(quat=q, frame="NED").body_angles_deg
    expected = np.degrees(quat_to_euler(q))
    for i, name in enumerate(("yaw", "pitch", "roll")):
        assert angles[name].flags.c_contiguous and angles[name].flags.owndata, name
        np.testing.assert_array_equal(angles[name], expected[:, i])  # to the bit
    assert not any(np.shares_memory(angles["yaw"], angles[k]) for k in ("pitch", "roll"))


def test_euler_angles_in_radians_and_degrees() -> None:
    q = _quats()
    radians = euler_angles(q)
    degrees = euler_angles(q, degrees=True)
    stacked = quat_to_euler(q)
    for i in range(3):
        np.testing.assert_array_equal(radians[i], stacked[:, i])
        np.testing.assert_array_equal(degrees[i], np.degrees(stacked[:, i]))


def test_accelerometer_angles_are_the_degrees_of_the_arctangents() -> None:
    gen = np.random.default_rng(9)
    fx, fy, fz = gen.normal(size=(3, N))
    fx[3] = np.nan
    np.testing.assert_array_equal(leg_pitch(fx, fz), np.degrees(np.arctan2(fx, -fz)))
    p, r = tilt_from_acc(fx, fy, fz)
    np.testing.assert_array_equal(p, np.degrees(np.arctan2(fx, np.hypot(fy, fz))))
    np.testing.assert_array_equal(r, np.degrees(np.arctan2(-fy, -fz)))


def test_columns_view_a_column_major_sensor_and_copy_any_other() -> None:
    from gaitscope.orientation import SegmentSignals

    buffer = np.random.default_rng(4).normal(size=(3, 50))
    buffer.setflags(write=False)  # a frozen column-major sensor, as calibration leaves it
    gyr = dict(zip(("x", "y", "z"), buffer, strict=True))
    signals = SegmentSignals(fs=100.0, gyr=gyr, mag=dict(zip("xyz", buffer[::-1], strict=True)))
    view = signals.columns("gyr")
    assert np.shares_memory(view, buffer) and not view.flags.writeable
    np.testing.assert_array_equal(view, signals.vector("gyr"))
    assert all(view[:, i].flags.c_contiguous for i in range(3))
    other = signals.columns("mag")  # the rows in another order: stacked, read-only
    assert not np.shares_memory(other, buffer) and not other.flags.writeable
    np.testing.assert_array_equal(other, signals.vector("mag"))

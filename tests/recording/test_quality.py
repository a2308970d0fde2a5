"""Dead channels and saturation flags."""

from __future__ import annotations

import numpy as np

from gaitscope.devices import SensorSpec
from gaitscope.recording._quality import check_sensor, saturation_mask

SPEC = SensorSpec(
    axes={"x": {"channel": 1}, "y": {"channel": 2}}, unit="g", adc_range=(-32768, 32767)
)


def test_clipped_swing_is_saturated_but_a_still_pose_is_not() -> None:
    t = np.arange(4000) / 200
    swing = (8000 * np.sin(2 * np.pi * 1.0 * t)).astype(np.int32)
    clipped = np.minimum(swing, 6000)  # clipped at 6000 counts near every peak
    pose = np.where(t < 10, 0, 300).astype(np.int32)  # a long still pose at the maximum
    pose = pose + (np.arange(t.size) % 2)
    values = np.column_stack([clipped, pose])
    mask = saturation_mask(values, SPEC)
    np.testing.assert_array_equal(mask[:, 0], clipped == 6000)
    assert not mask[:, 1].any()


def test_converter_limits() -> None:
    values = np.column_stack([np.array([0, 5, 32767, 7, -32768] * 20), np.arange(100)])
    mask = saturation_mask(values, SPEC)
    assert mask[:, 0].sum() == 40 and not mask[:, 1].any()


def test_dead_channel_flag() -> None:
    values = np.column_stack([np.full(50, 7), np.arange(50)])
    (flag,) = check_sensor("left_foot", "acc", ("x", "y"), values, SPEC)
    assert flag.kind == "dead_channel" and flag.axes == ("x",)
    assert "constant over the whole recording (value 7)" in flag.message

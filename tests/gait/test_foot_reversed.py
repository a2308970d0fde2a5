"""A foot unit mounted the other way round (turned 180° about the vertical) gives no events,
with one note saying what to check (issue 14 §6): before, gaitmap's left foot so turned had
all 37 strides excluded ("both legs swing at once" ×30), no warning, and 7 turns (truly 2)."""

from __future__ import annotations

import numpy as np
import pytest

import gaitscope
from gaitscope import process
from gaitscope.devices import DeviceSpec, load_device
from gaitscope.gait import analyse
from tests.conftest import require
from tests.gait.datasets import data_root
from tests.gait.foot_datasets import DEVICES, gaitmap_dir

pytestmark = pytest.mark.realdata

NOTE = "turns the wrong way for walking (the foot rises toes-up off the floor"


def _turned(device: DeviceSpec, unit_id: str) -> DeviceSpec:
    """``device`` with ``unit_id``'s accelerometer and gyroscope X and Y negated (the unit
    turned 180° about its vertical axis)."""
    units = []
    for unit in device.units:
        if unit.id == unit_id:
            sensors = dict(unit.sensors)
            for name in ("acc", "gyr"):
                spec = sensors[name]
                axes = {
                    a: src.model_copy(update={"sign": -src.sign}) if a in "xy" else src
                    for a, src in (spec.axes or {}).items()
                }
                sensors[name] = spec.model_copy(update={"axes": axes})
            unit = unit.model_copy(update={"sensors": sensors})
        units.append(unit)
    return device.model_copy(update={"units": units})


def test_a_foot_turned_round_gives_no_events_and_says_so() -> None:
    path = require(gaitmap_dir() / "imu_sample.csv")
    device = _turned(load_device(DEVICES / "gaitmap-imu.yaml"), "left_foot")
    gait = analyse(process(gaitscope.read(path, device)))
    notes = [w for w in gait.warnings if NOTE in w]
    assert len(notes) == 1 and notes[0].startswith("Left Foot: ")
    assert "looks mounted the other way round" in notes[0]
    st = gait.strides
    assert not (st["side"] == "left").any()
    right = (st["side"] == "right") & ~st["excluded"]
    assert right.sum() >= 25  # the right foot is measured as without the left
    assert np.isfinite(st["stride_length"][right]).sum() >= 25
    assert gait.value("n_turns") == 2  # the walk's two turns (gaitmap's sample)


@pytest.mark.parametrize(
    ("folder", "name", "device"),
    [
        ("gait/gaitmap/example_data", "imu_sample.csv", DEVICES / "gaitmap-imu.yaml"),
        ("ecnsole", "gw02.csv", None),
    ],
)
def test_real_feet_are_not_reversed(folder: str, name: str, device: object) -> None:
    path = require(data_root() / folder / name)
    rec = gaitscope.read(path, device) if device is not None else gaitscope.read(path)
    gait = analyse(process(rec))
    assert not [w for w in gait.warnings if NOTE in w]
    assert {"left", "right"} <= set(gait.strides["side"])

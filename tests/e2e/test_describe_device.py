"""Preferences → "Describe a new device…" (issue 17 B): descriptions of three public formats
GaitScope has no built-in description for, made through the editor from a sample of
``$GAITSCOPE_DATA`` — the Wagyromag CSV (compared with the shipped description), gaitmap's
foot-IMU CSV and PhysioNet gaitpdb's force insoles — each read to the same numbers as the
hand-written description (benchmarks/devices/*.yaml, the shipped wagyromag.yaml)."""

from __future__ import annotations

import os
import re
from collections.abc import Iterator
from pathlib import Path

import numpy as np
import pytest
from playwright.sync_api import Page, expect

import gaitscope
from gaitscope.devices import DeviceSpec, load_device, parse_device
from tests.conftest import ROOT, data_root
from tests.devices.test_propose import assert_same_numbers
from tests.e2e.flows import menu

pytestmark = [pytest.mark.browser, pytest.mark.realdata]

REFERENCES = ROOT / "benchmarks" / "devices"
FORMATS = {
    # name: (sample under $GAITSCOPE_DATA, the hand-written description, the rate to type)
    "wagyromag": ("wagyromag_pitch/pitch_fast_slow_01.CSV", "wagyromag", "40"),
    "gaitmap": (
        "gait/gaitmap/example_data/imu_sample.csv",
        str(REFERENCES / "gaitmap-imu.yaml"),
        "204.8",
    ),
    "gaitpdb": (
        "gait/physionet_gaitpdb/GaCo01_01.txt",
        str(REFERENCES / "physionet-gaitpdb.yaml"),
        None,  # the time column gives it
    ),
}


def _roles(spec: DeviceSpec) -> dict[int | str, dict[str, object]]:
    """Each channel of the hand-written description: what the editor is told it holds."""
    roles: dict[int | str, dict[str, object]] = {}
    time = spec.format.time  # type: ignore[union-attr]
    if time is not None:
        roles[time.columns[0]] = {"role": "time", "unit": time.unit, "wrap": time.wrap}
    for unit in spec.units:
        for sensor, s in unit.sensors.items():
            for axis, src in (s.axes or {}).items():
                roles[src.channel] = {
                    "role": "sensor",
                    "unit": unit.label,
                    "sensor": sensor,
                    "axis": axis,
                    "sign": src.sign,
                    "raw_unit": s.raw_unit,
                    "position": src.position,
                }
    return roles


def _describe_units(dialog, spec: DeviceSpec) -> None:
    units = dialog.get_by_role("table", name="Units")
    while units.get_by_role("row").count() - 1 < len(spec.units):
        dialog.get_by_role("button", name="Add unit").click()
    while units.get_by_role("row").count() - 1 > len(spec.units):
        dialog.get_by_role("button", name=f"Remove unit {len(spec.units) + 1}").click()
    for i, u in enumerate(spec.units, start=1):
        dialog.get_by_label(f"Side of unit {i}", exact=True).select_option(u.side)
        dialog.get_by_label(f"Segment of unit {i}", exact=True).select_option(u.segment)
        dialog.get_by_label(f"Id of unit {i}", exact=True).fill(u.id)
        dialog.get_by_label(f"Label of unit {i}", exact=True).fill(u.label)


def _describe_columns(dialog, spec: DeviceSpec) -> None:
    roles = _roles(spec)

    def field(label: str, n: int):
        return dialog.get_by_label(f"{label} of column {n}", exact=True)

    rows = dialog.get_by_role("region", name="Columns").locator("tbody tr")
    for k in range(rows.count()):
        n = k + 1
        name = rows.nth(k).locator("td").nth(1).inner_text().strip()
        role = roles.get(name, roles.get(n))
        if role is None:
            field("Role", n).select_option("unused")
            continue
        field("Role", n).select_option(str(role["role"]))
        if role["role"] == "time":
            field("Time unit", n).select_option(str(role["unit"]))
            wrap = role["wrap"]
            field("Wrap", n).fill(str(wrap) if wrap else "")
            continue
        field("Unit", n).select_option(label=str(role["unit"]))
        field("Sensor", n).select_option(str(role["sensor"]))
        field("Axis", n).fill(str(role["axis"]))
        field("Sign", n).select_option(str(role["sign"]))
        field("Raw unit", n).select_option(str(role["raw_unit"]))
        if role["position"] is not None:
            x, y = role["position"]  # type: ignore[misc]
            field("Cell x", n).fill(str(x))
            field("Cell y", n).fill(str(y))


def save_description(dialog, device_id: str) -> DeviceSpec:
    """Save to my devices; the description as written to the user's device folder."""
    dialog.get_by_role("button", name="Save to my devices").click()
    expect(dialog.get_by_role("status").filter(has_text="Saved as")).to_contain_text(
        f"{device_id}.yaml"
    )
    saved = Path(os.environ["GAITSCOPE_DEVICE_DIR"]) / f"{device_id}.yaml"
    return parse_device(saved.read_text(), str(saved))


@pytest.fixture(autouse=True)
def _forget_the_saved_descriptions() -> Iterator[None]:
    """The descriptions a test saves leave with it (the device folder is the whole session's:
    later tests list the devices)."""
    yield
    for path in Path(os.environ["GAITSCOPE_DEVICE_DIR"]).glob("editor-*.yaml"):
        path.unlink()


@pytest.mark.parametrize("name", list(FORMATS))
def test_a_description_made_in_the_editor_reads_as_the_hand_written_one(
    page: Page, name: str
) -> None:
    sample_name, reference, rate = FORMATS[name]
    sample = data_root() / sample_name
    if not sample.is_file():
        pytest.skip(f"real data file missing: {sample} (set GAITSCOPE_DATA)")
    spec = load_device(reference)
    device_id = f"editor-{name}"

    menu(page, "Preferences", "Describe a new device…")
    dialog = page.get_by_role("dialog", name="Describe a new device")
    dialog.get_by_label("Sample file").set_input_files(str(sample))
    expect(dialog.get_by_label("Sniffed layout")).to_be_visible()
    page.shots("sniffed")

    dialog.get_by_label("Device id").fill(device_id)
    dialog.get_by_label("Device name").fill(f"{spec.name} (editor)")
    if rate is not None:
        dialog.get_by_label("Sampling rate").fill(rate)
    _describe_units(dialog, spec)
    _describe_columns(dialog, spec)
    # the description of the last change (reading a long sample takes seconds when loaded)
    expect(dialog.get_by_role("button", name="Save to my devices")).to_be_enabled(timeout=60_000)
    expect(dialog.get_by_label("Reading")).to_contain_text("samples at")
    expect(dialog.get_by_role("alert")).to_have_count(0)
    page.shots("described")
    dialog.get_by_role("region", name="Device and units").scroll_into_view_if_needed()
    page.shots("units")
    dialog.get_by_role("table", name="Sensors read").scroll_into_view_if_needed()
    page.shots("reads")

    written = save_description(dialog, device_id)
    assert_same_numbers(sample, spec, written)
    for unit in spec.units:  # the same units, sides and segments, and pressure cells
        mine = written.unit(unit.id)
        assert (mine.side, mine.segment) == (unit.side, unit.segment)
        for sensor, s in unit.sensors.items():
            positions = {a: src.position for a, src in (s.axes or {}).items()}
            ours = {a: src.position for a, src in (mine.sensors[sensor].axes or {}).items()}
            assert ours == positions

    # the sample opens with it, in the normal flow, and Select device offers it
    dialog.get_by_role("button", name="Open the sample with it").click()
    expect(dialog).to_be_hidden()
    expect(page.get_by_role("banner")).to_contain_text(sample.name)
    page.shots("opened")
    menu(page, "Preferences", "Select device")
    chooser = page.get_by_role("dialog", name="Select device")
    expect(chooser).to_contain_text(re.compile(re.escape(f"{spec.name} (editor)")))
    page.shots("select-device")


def test_units_stated_in_the_headers_come_proposed(page: Page) -> None:
    """x-io Fusion's example CSV (``Gyroscope X (deg/s)`` … ``Magnetometer Z (uT)``): the
    editor opens with every column's sensor, axis and raw unit proposed from its header, and
    the description saved unchanged reads the file's numbers."""
    sample = data_root() / "orientation" / "xio_fusion" / "Examples" / "Python" / "sensor_data.csv"
    if not sample.is_file():
        pytest.skip(f"real data file missing: {sample} (set GAITSCOPE_DATA)")
    menu(page, "Preferences", "Describe a new device…")
    dialog = page.get_by_role("dialog", name="Describe a new device")
    dialog.get_by_label("Sample file").set_input_files(str(sample))
    expect(dialog.get_by_label("Sniffed layout")).to_be_visible()

    def field(label: str, n: int):
        return dialog.get_by_label(f"{label} of column {n}", exact=True)

    expect(field("Role", 1)).to_have_value("time")
    expect(field("Time unit", 1)).to_have_value("s")
    for first, sensor, raw_unit in ((2, "gyr", "deg/s"), (5, "acc", "g"), (8, "mag", "uT")):
        for n, axis in zip(range(first, first + 3), "xyz", strict=True):
            expect(field("Sensor", n)).to_have_value(sensor)
            expect(field("Axis", n)).to_have_value(axis)
            expect(field("Raw unit", n)).to_have_value(raw_unit)
    dialog.get_by_label("Device id").fill("editor-xio")
    expect(dialog.get_by_role("button", name="Save to my devices")).to_be_enabled(timeout=60_000)
    expect(dialog.get_by_label("Reading")).to_contain_text("samples at")
    expect(dialog).not_to_contain_text("saturated")  # its held magnetometer is not clipping
    page.shots("proposed")
    dialog.get_by_role("table", name="Sensors read").scroll_into_view_if_needed()
    page.shots("reads")

    written = save_description(dialog, "editor-xio")
    table = np.loadtxt(sample, delimiter=",", skiprows=1)  # the file read independently
    rec = gaitscope.read(sample, written)
    (unit,) = rec.units
    assert np.array_equal(rec.raw(unit, "gyr").values, table[:, 1:4])
    assert np.array_equal(rec.raw(unit, "acc").values, table[:, 4:7])
    assert np.array_equal(rec.raw(unit, "mag").values, table[:, 7:10])

"""The real insole file whose two IMUs are dead (issue 11 B10): the app lists its pressure
signals, offers nothing computed from the dead IMUs, and says why next to the plot legend.

Before the fix every list said "No signals", pressure included: the signal preview ran the EKF
on the dead feet's all-zero accelerations ("zero norm") and failed."""

from __future__ import annotations

import re

import pytest
from playwright.sync_api import expect

from tests.conftest import require
from tests.e2e.flows import (
    body_part,
    check_signal,
    gait_screen,
    load_from_data_root,
    put_signals,
    wait_painted,
)

pytestmark = [pytest.mark.browser, pytest.mark.realdata]


def test_dead_imu_insoles_list_pressure(page, data_dir) -> None:
    require(data_dir / "ecnsole" / "insoles_subj11_01.csv")
    load_from_data_root(page, data_dir.name, ["ecnsole", "insoles_subj11_01.csv"])
    expect(page.get_by_role("heading", name="ECnsole", exact=True)).to_be_visible()
    body_part(page, "Right Foot").click()
    body_part(page, "Left Foot").click()
    page.get_by_role("button", name="Next").click()
    raw = page.get_by_role("group", name="Raw data signals")
    expect(
        raw.get_by_role("checkbox", name=re.compile(r"^Pressure\([Hh]eel\)-Right Foot"))
    ).to_be_visible()
    calibrated = page.get_by_role("group", name="Calibrated signals")
    expect(
        calibrated.get_by_role("checkbox", name=re.compile(r"^Total load-Left Foot"))
    ).to_be_visible()
    expect(calibrated.get_by_role("checkbox", name=re.compile(r"^Acceleration"))).to_have_count(0)
    orientation = page.get_by_role("group", name="Orientation signals")
    expect(orientation.get_by_role("checkbox")).to_have_count(0)
    page.shots("signal-lists")
    check_signal(page, "Raw data", re.compile(r"^Pressure\([Hh]eel\)-Right Foot"))
    check_signal(page, "Calibrated", re.compile(r"^Total load-Right Foot"))
    check_signal(page, "Raw data", re.compile(r"^Ang\.Rate\(Y axis\)-Right Foot"))
    page.get_by_role("button", name="Next").click()
    expect(page.get_by_role("heading", name="Set structure of figures")).to_be_visible(
        timeout=60_000
    )
    options = page.get_by_label("Selected signals").locator("option").all_inner_texts()
    put_signals(page, [1], options)
    page.get_by_role("button", name="Next").click()
    wait_painted(page, "Figure 1", 1)
    banner = page.get_by_role("status").get_by_role("button", name="Dismiss")
    if banner.count():  # the reader's warnings (the app's banner), out of the legend's way
        banner.first.click()
    cell = page.get_by_role("figure", name="Figure 1, cell 1")
    expect(cell).to_contain_text("⚠")
    warnings = cell.get_by_role("group", name="Signal warnings")
    warnings.locator("summary").click(position={"x": 8, "y": 6})
    expect(warnings).to_contain_text("y (GDX) = 10, z (GDZ) = 0 counts")
    expect(warnings).to_contain_text("not run on this unit (dead inputs): Acc, Gyro, KF, EKF")
    page.shots("results")

    # the Gait screen's notes are the gait analysis's own, each once: not the processing's
    # (its dead sensors and algorithms not run are in the results' banner and legend), which
    # made 19 bullets named two ways ("Right_foot: KF not run" beside "Right Foot: …")
    screen = gait_screen(page)
    notes = screen.get_by_role("region", name="Gait notes").get_by_role("listitem")
    expect(notes.first).to_be_visible(timeout=60_000)
    texts = notes.all_inner_texts()
    assert len(texts) == len(set(texts)) and len(texts) < 10, texts
    assert not [t for t in texts if "not run" in t or "set to NaN" in t or "_foot" in t], texts
    assert any("no events from its IMU" in t for t in texts), texts
    page.shots("gait-notes")

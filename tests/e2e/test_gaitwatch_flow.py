"""The whole flow in a real browser on a simulated GaitWatch recording."""

from __future__ import annotations

import csv
import re
import zipfile

import pyarrow.parquet as pq
import pytest
from playwright.sync_api import expect

from tests.e2e.conftest import SIM_NAME
from tests.e2e.flows import (
    body_part,
    check_signal,
    dismiss_error,
    download,
    listed_unit,
    load_from_data_root,
    menu,
    put_signals,
    set_figure_dimensions,
    wait_painted,
)

pytestmark = pytest.mark.browser

#: The app's muted text and alarm colours (web/src/styles.css --muted, --danger).
MUTED, DANGER = "rgb(91, 104, 119)", "rgb(179, 38, 30)"


def _load_and_review(page, sim_folder) -> None:
    expect(page.get_by_role("heading", name="GaitWatch Manager")).to_be_visible()
    expect(page.get_by_role("heading", name="No recording loaded")).to_be_visible()
    page.shots("start")
    load_from_data_root(page, sim_folder.name, [SIM_NAME])
    expect(page.get_by_role("heading", name="Magnetometer review")).to_be_visible()
    count = page.get_by_label("X flagged samples")
    before = int(count.inner_text().split()[0])
    # the count in the alarm colour only when samples are flagged ("0 flagged" was red)
    expect(count).to_have_css("color", MUTED if before == 0 else DANGER)
    plot = page.get_by_role("figure", name="Magnetometer X")
    expect(plot).to_have_attribute("data-state", "ready")
    plot.locator(".u-over").click(position={"x": 300, "y": 50})
    expect(count).to_have_text(f"{before + 1} flagged")
    expect(count).to_have_css("color", DANGER)
    page.shots("mag-review-flagged")
    plot.locator(".u-over").click(position={"x": 300, "y": 50})  # the same sample: unflag
    expect(count).to_have_text(f"{before} flagged")
    plot.locator(".u-over").click(position={"x": 420, "y": 50})
    expect(count).to_have_text(f"{before + 1} flagged")
    page.get_by_role("button", name="Apply").click()


def _select_units(page) -> None:
    expect(page.get_by_role("heading", name="Select the unit")).to_be_visible()
    page.get_by_role("button", name="Next").click()
    dismiss_error(page, "You haven't selected any body part")
    body_part(page, "Right Shank").click()
    expect(listed_unit(page, "Right Shank")).to_be_checked()
    expect(body_part(page, "Right Shank")).to_have_attribute("aria-checked", "true")
    page.get_by_role("button", name="Select all").click()
    for label in ("Left Arm", "Center Trunk", "Left Thigh"):
        expect(body_part(page, label)).to_have_attribute("aria-checked", "true")
    page.get_by_role("button", name="Unselect all").click()
    expect(body_part(page, "Right Shank")).to_have_attribute("aria-checked", "false")
    body_part(page, "Right Shank").click()
    listed_unit(page, "Right Thigh").check()
    expect(body_part(page, "Right Thigh")).to_have_attribute("aria-checked", "true")
    page.shots("units")
    page.get_by_role("button", name="Back").click()  # asks; the default answer is No
    question = page.get_by_role("alertdialog", name="Back")
    expect(question).to_contain_text("Do you want to return to the previous window?")
    expect(question.get_by_role("button", name="No")).to_be_focused()
    page.keyboard.press("Enter")
    expect(question).to_be_hidden()
    expect(page.get_by_role("heading", name="Select the unit")).to_be_visible()
    page.get_by_role("button", name="Next").click()


def test_screens_before_processing(page, sim_folder) -> None:
    """Load, magnetometer review, units (and their errors), the signal lists, switching device."""
    _load_and_review(page, sim_folder)
    _select_units(page)
    expect(
        page.get_by_role("heading", name="Select the data you wish to be displayed")
    ).to_be_visible()
    raw = page.get_by_role("group", name="Raw data signals")
    expect(
        raw.get_by_role("checkbox", name=re.compile(r"^Acceleration\(X axis\)-Right Shank"))
    ).to_be_visible()
    expect(raw.get_by_role("checkbox", name=re.compile("Left Shank"))).to_have_count(0)
    page.get_by_role("group", name="Raw data").get_by_role("button", name="Select all").click()
    expect(page.get_by_role("status").filter(has_text="selected")).not_to_have_text(
        "0 signals selected"
    )
    page.shots("signal-lists")
    page.get_by_role("button", name="Back").click()
    page.get_by_role("alertdialog", name="Back").get_by_role("button", name="Yes").click()
    expect(page.get_by_role("heading", name="Select the unit")).to_be_visible()
    expect(listed_unit(page, "Right Thigh")).to_be_checked()  # state kept going back
    menu(page, "Calibration", "Calibrate magnetometer")
    expect(page.get_by_role("dialog", name="Calibrate magnetometer")).to_contain_text(
        "Calibration recording"
    )
    page.get_by_role("dialog", name="Calibrate magnetometer").get_by_role(
        "button", name="Close"
    ).click()
    _switch_device(page, "ECnsole")


def _switch_device(page, name: str) -> None:
    menu(page, "Preferences", "Select device")
    dialog = page.get_by_role("dialog", name="Select device")
    expect(dialog.get_by_role("radio", checked=True)).to_have_count(1)
    dialog.get_by_role("radio", name=re.compile(name)).check()
    expect(dialog.get_by_role("radio", checked=True)).to_have_count(1)
    dialog.get_by_role("button", name="Accept").click()
    warn = page.get_by_role("alertdialog", name="Switch device")
    expect(warn).to_contain_text("loaded data and figures will be lost")
    warn.get_by_role("button", name="Yes").click()
    expect(page.get_by_role("heading", name=name, exact=True)).to_be_visible()
    expect(page.get_by_role("heading", name="No recording loaded")).to_be_visible()
    page.shots("device-switched")


def test_whole_flow(page, sim_folder, tmp_path) -> None:
    """Process with a changed KF parameter, two figures (2×2, 1×3), results, zoom, save, export."""
    _load_and_review(page, sim_folder)
    _select_units(page)
    orientation = page.get_by_role("group", name="Orientation signals")
    expect(
        orientation.get_by_role("checkbox", name=re.compile("^Pitch-KF-Right Shank"))
    ).to_be_visible()
    page.get_by_role("group", name="Orientation").get_by_role("button", name="Options").click()
    dialog = page.get_by_role("dialog", name="Select orientation estimation algorithm")
    expect(dialog.get_by_role("tab", name="Right Shank")).to_have_attribute("aria-selected", "true")
    alpha = dialog.get_by_label("KF Alpha", exact=True)
    expect(alpha).to_have_value("1000")
    alpha.fill("-5")
    expect(dialog.get_by_role("alert").first).to_contain_text("below the minimum")
    alpha.fill("500")
    page.shots("orientation-options")
    dialog.get_by_role("button", name="OK").click()
    page.get_by_role("group", name="Calibrated").get_by_role("button", name="Options").click()
    cal = page.get_by_role("dialog", name="Select calibration parameters")
    expect(cal.get_by_role("tab", name="Accelerometer")).to_be_visible()
    expect(cal.get_by_role("button", name="Browse Right Shank")).to_be_visible()
    expect(cal).to_contain_text("two_point")
    cal.get_by_role("button", name="OK").click()
    check_signal(page, "Raw data", re.compile(r"^Acceleration\(X axis\)-Right Shank \["))
    check_signal(page, "Calibrated", re.compile(r"^Acceleration\(X axis\)-Right Shank-C"))
    check_signal(page, "Orientation", re.compile("^Pitch-KF-Right Shank"))
    check_signal(page, "Orientation", re.compile("^Pitch-KF-Right Thigh"))
    check_signal(page, "Orientation", re.compile("^Pitch-Acc-Right Shank"))
    page.get_by_role("button", name="Next").click()
    expect(page.get_by_role("heading", name="Set structure of figures")).to_be_visible(
        timeout=60_000
    )
    page.shots("figure-structure")

    set_figure_dimensions(page, "", "2")
    expect(page.get_by_role("dialog", name="Figure options").get_by_role("alert")).to_have_text(
        "You must enter values for all required fields"
    )
    page.get_by_role("dialog", name="Figure options").get_by_role("button", name="Cancel").click()
    set_figure_dimensions(page, "4", "1")
    expect(page.get_by_role("dialog", name="Figure options").get_by_role("alert")).to_have_text(
        "Figure's dimensions are invalid"
    )
    page.get_by_role("dialog", name="Figure options").get_by_role("button", name="Cancel").click()
    set_figure_dimensions(page, "2", "2")
    expect(page.get_by_role("button", name=re.compile(r"^Cell \d$"))).to_have_count(4)
    put_signals(page, [1], ["Pitch-KF-Right Shank", "Pitch-Acc-Right Shank"])
    put_signals(page, [2], ["Pitch-KF-Right Thigh"])
    put_signals(page, [3], ["Acceleration(X axis)-Right Shank"])
    put_signals(page, [4], ["Acceleration(X axis)-Right Shank-C"])
    page.get_by_role("button", name="Add figure").click()
    page.get_by_role("button", name="Add figure").click()
    tabs = page.get_by_role("tablist", name="Figures").get_by_role("tab")
    expect(tabs).to_have_text(["Figure 1", "Figure 2", "Figure 3"])
    page.get_by_role("tab", name="Figure 2").click()
    page.get_by_role("button", name="Delete figure").click()
    expect(tabs).to_have_text(["Figure 1", "Figure 3"])  # numbers kept
    page.get_by_role("tab", name="Figure 3").click()
    set_figure_dimensions(page, "1", "3")
    put_signals(page, [1, 2], ["Pitch-KF-Right Shank"])
    put_signals(page, [3], ["Pitch-KF-Right Thigh"])
    page.shots("figure-3")
    page.get_by_role("button", name="Next").click()

    results = page.get_by_role("region", name="Results")
    expect(results.get_by_role("tab", name="Figure 1")).to_have_attribute("aria-selected", "true")
    wait_painted(page, "Figure 1", 4)
    page.shots("results-figure-1")
    legend = page.get_by_role("figure", name="Figure 1, cell 1")
    expect(legend).to_contain_text("Pitch-KF-Right Shank [deg]")
    expect(legend).to_contain_text("Time (s)")
    range_text = page.get_by_label("Visible time range")
    full = range_text.inner_text()
    page.get_by_role("button", name="Zoom in").click()
    expect(range_text).not_to_have_text(full)
    views = {
        page.get_by_role("figure", name=f"Figure 1, cell {k}").get_attribute("data-view")
        for k in range(1, 5)
    }
    assert len(views) == 1 and not views & {None, ""}  # the x axes of the tab move together
    cell = page.get_by_role("figure", name="Figure 1, cell 2")
    before = cell.get_attribute("data-view") or ""
    cell.locator(".u-over").hover(position={"x": 200, "y": 60})
    page.mouse.wheel(0, -300)
    expect(cell).not_to_have_attribute("data-view", before)  # the wheel zoomed in
    expect(cell).to_have_attribute("data-state", "ready")
    page.shots("zoomed")
    page.get_by_role("button", name="Reset zoom").click()
    expect(range_text).to_have_text(full)
    page.get_by_role("tab", name="Figure 3").click()
    wait_painted(page, "Figure 3", 3)

    menu(page, "File", "Save figure as")
    dialog = page.get_by_role("dialog", name="Save figure as")
    dialog.get_by_label("Format").select_option("png")
    png = download(page, lambda: dialog.get_by_role("button", name="Save").click())
    assert png.suffix == ".png" and png.read_bytes()[:4] == b"\x89PNG" and png.stat().st_size > 5000
    menu(page, "File", "Save figure as")
    dialog.get_by_label("Format").select_option("pdf")
    dialog.get_by_label("All figures").check()
    pdf = download(page, lambda: dialog.get_by_role("button", name="Save").click())
    content = pdf.read_bytes()
    assert content[:4] == b"%PDF" and len(re.findall(rb"/Type\s*/Page\b(?!s)", content)) == 2

    menu(page, "File", "Export data")
    dialog = page.get_by_role("dialog", name="Export data")
    dialog.get_by_label("Format").select_option("csv")
    exported = download(page, lambda: dialog.get_by_role("button", name="Export").click())
    archive = zipfile.ZipFile(exported)  # the CSV and its metadata sidecar
    csv_name = next(n for n in archive.namelist() if n.endswith(".csv"))
    lines = archive.read(csv_name).decode().splitlines()
    header = next(csv.reader([lines[0]]))
    assert header[0] == "Time [s]" and "Pitch-KF-Right Shank [deg]" in header and len(header) == 6
    assert len(lines) - 1 == 60 * 200
    menu(page, "File", "Export data")
    dialog.get_by_label("Format").select_option("parquet")
    dialog.get_by_label("Numbers").select_option("float64")
    parquet = download(page, lambda: dialog.get_by_role("button", name="Export").click())
    table = pq.read_table(parquet)
    assert table.schema.field("right_shank/pitch/kf").type == "double" and table.num_rows == 12000
    _switch_device(page, "ECnsole")

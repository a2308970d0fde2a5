"""Plots, figure and data exports and the orientation options, in a real browser on the
simulated GaitWatch recording (issue 11 A7–A9, B11, B14, B18, B20)."""

from __future__ import annotations

import json
import re
import time
import zipfile
from urllib.parse import parse_qs, urlsplit

import numpy as np
import pytest
from PIL import Image
from playwright.sync_api import Page, expect

from tests.e2e.conftest import SIM_NAME
from tests.e2e.flows import (
    answer_back,
    check_signal,
    download,
    menu,
    put_signals,
    set_figure_dimensions,
    to_signal_lists,
    wait_painted,
)

pytestmark = pytest.mark.browser


def _algorithms(dialog) -> list[str]:
    return [t.strip() for t in dialog.locator("fieldset legend").all_inner_texts()]


def test_orientation_options_offer_only_what_each_unit_can_run(page: Page, sim_folder) -> None:
    """B11: no EKF, KF 3-D or Madgwick on the 2-axis shanks, no Acc on the gyroscope-only arms,
    no Yaw KF parameters on the shanks; what is left out is said, with display names."""
    to_signal_lists(page, sim_folder.name, SIM_NAME, ["Right Shank", "Left Arm", "Center Trunk"])
    page.get_by_role("group", name="Orientation").get_by_role("button", name="Options").click()
    dialog = page.get_by_role("dialog", name="Select orientation estimation algorithm")
    expect(dialog.get_by_role("tab", name="Right Shank")).to_have_attribute("aria-selected", "true")
    expect(dialog.locator("fieldset legend").first).to_have_text("Acc")
    assert _algorithms(dialog) == ["Acc", "Gyro", "A.Int", "KF", "Gated KF"]
    expect(dialog.get_by_label("KF Alpha", exact=True)).to_be_visible()  # KF is a default
    expect(dialog.get_by_label("Yaw KF Alpha")).to_have_count(0)
    note = dialog.get_by_label("Not available on this unit")
    expect(note).to_contain_text("Not available on Right Shank")
    expect(note).to_contain_text(
        "EKF, KF 3-D, Madgwick, Mahony, Compl., VQF, Offline VQF, VQF MagRef, Offline VQF MagRef"
        " — needs a 3-axis accelerometer and gyroscope; the unit has acc x, z; gyr y."
    )
    expect(dialog).not_to_contain_text("'ekf'")
    page.shots("orientation-right-shank")

    dialog.get_by_role("tab", name="Left Arm").click()
    expect(dialog.locator("fieldset legend").first).to_have_text("Gyro")
    assert _algorithms(dialog) == ["Gyro", "A.Int", "HPF"]
    expect(note).to_contain_text("Acc, KF, Gated KF, EKF")
    expect(note).to_contain_text("needs an accelerometer; the unit has gyr x, y.")
    page.shots("orientation-left-arm")

    dialog.get_by_role("tab", name="Center Trunk").click()
    expect(dialog.locator("fieldset legend").last).to_have_text("Offline VQF MagRef")
    assert {"Acc", "Mag", "Double KF", "EKF", "KF 3-D", "Madgwick"} <= set(_algorithms(dialog))
    expect(
        dialog.get_by_role("group", name="KF", exact=True).get_by_label("Yaw KF Alpha")
    ).to_be_visible()
    expect(note).to_have_count(0)
    page.shots("orientation-trunk")
    dialog.get_by_role("button", name="OK").click()
    expect(dialog).to_be_hidden()


#: The tab the results tests build, a 2×2 figure: two angles; a rate and an acceleration (two
#: units); the trunk heading (wraps at ±180° as stored); three units (refused).
CELLS = [
    ["Pitch-KF-Right Shank", "Pitch-Acc-Right Shank"],
    ["Ang.Rate(Y axis)-Right Shank-C", "Acceleration(X axis)-Right Shank-C"],
    ["Yaw-EKF-Center Trunk"],
    [
        "Ang.Rate(Y axis)-Right Shank-C",
        "Acceleration(X axis)-Right Shank-C",
        "Pitch-KF-Right Shank",
    ],
]
SIGNALS = [
    ("Orientation", r"^Pitch-KF-Right Shank"),
    ("Orientation", r"^Pitch-Acc-Right Shank"),
    ("Calibrated", r"^Ang\.Rate\(Y axis\)-Right Shank-C"),
    ("Calibrated", r"^Acceleration\(X axis\)-Right Shank-C"),
    ("Orientation", r"^Yaw-EKF-Center Trunk"),
]


def _to_results(page: Page, sim_folder) -> None:
    """The recording processed, one 1×3 figure (CELLS) shown."""
    to_signal_lists(page, sim_folder.name, SIM_NAME, ["Right Shank", "Center Trunk"])
    for group, name in SIGNALS:
        check_signal(page, group, re.compile(name))
    page.get_by_role("button", name="Next").click()
    expect(page.get_by_role("heading", name="Set structure of figures")).to_be_visible(
        timeout=60_000
    )
    set_figure_dimensions(page, "2", "2")
    for k, names in enumerate(CELLS, start=1):
        put_signals(page, [k], names)
    page.get_by_role("button", name="Next").click()
    wait_painted(page, "Figure 1", 3)  # the fourth cell is refused: no chart


def test_csv_export_opens_as_a_table_with_a_sidecar(page: Page, sim_folder) -> None:
    """B18: display names as headers and the metadata in a .json by default; embedding the
    metadata and id headers on request."""
    _to_results(page, sim_folder)
    menu(page, "File", "Export data")
    dialog = page.get_by_role("dialog", name="Export data")
    expect(dialog.get_by_label("Metadata")).to_have_value("sidecar")
    expect(dialog.get_by_label("Column headers")).to_have_value("names")
    page.shots("export-dialog")
    archive = zipfile.ZipFile(
        download(page, lambda: dialog.get_by_role("button", name="Export").click())
    )
    names = sorted(archive.namelist())
    assert [n.rsplit(".", 1)[1] for n in names] == ["csv", "json"]
    lines = archive.read(names[0]).decode().splitlines()
    header = lines[0].split(",")
    assert header[0] == "Time [s]" and "Pitch-KF-Right Shank [deg]" in header
    assert "Acceleration(X axis)-Right Shank-C [g]" in header and len(lines) == 60 * 200 + 1
    meta = json.loads(archive.read(names[1]))
    column = meta["columns"][header.index("Pitch-KF-Right Shank [deg]")]
    assert column["id"] == "right_shank/pitch/kf" and meta["device"] == "gaitwatch"

    menu(page, "File", "Export data")
    dialog.get_by_label("Metadata").select_option("embed")
    dialog.get_by_label("Column headers").select_option("ids")
    csv_file = download(page, lambda: dialog.get_by_role("button", name="Export").click())
    assert csv_file.suffix == ".csv"
    lines = csv_file.read_text().splitlines()
    assert lines[0].startswith("# gaitscope-metadata: {")
    assert lines[1].startswith("time [s],") and "right_shank/pitch/kf [deg]" in lines[1].split(",")
    menu(page, "File", "Export data")
    dialog.get_by_label("Format").select_option("mat")
    expect(dialog.get_by_label("Metadata")).to_have_count(0)  # CSV options only for CSV


def _cell(page: Page, k: int):
    return page.get_by_role("figure", name=f"Figure 1, cell {k}")


def _legend(page: Page, k: int) -> list[str]:
    """The legend values of cell ``k``: the time, then each signal's value."""
    return [v.strip() for v in _cell(page, k).locator(".u-legend .u-value").all_inner_texts()]


def _series(server, session_id: str, sid: str, wrap: bool = False, t0=None, t1=None):
    """Every sample of ``sid`` (between ``t0`` and ``t1``) straight from the data route."""
    import httpx

    from gaitscope.server._binary import decode_series

    params: dict[str, object] = {"ids": sid, "n": 20_000, "wrap": str(wrap).lower()}
    if t0 is not None:
        params.update(t0=t0, t1=t1)
    r = httpx.get(f"{server.url}api/sessions/{session_id}/data", params=params, timeout=10)
    header, time, (values,) = decode_series(r.content)
    assert header["downsampled"] is False
    return time, values.astype(np.float64)


def _hover_at(page: Page, k: int, t: float, full: tuple[float, float], dy: float = 30) -> None:
    over = _cell(page, k).locator(".u-over")
    box = over.bounding_box()
    assert box is not None
    over.hover(position={"x": (t - full[0]) / (full[1] - full[0]) * box["width"], "y": dy})


def _readout_settled(page: Page) -> None:
    """Wait until every cell's legend shows the same readout time (not "—")."""
    page.wait_for_function(
        "() => { const v = [...document.querySelectorAll("
        "'.plot-grid .timeplot .u-legend tr:first-child .u-value')].map(e => e.textContent);"
        " return v.length > 0 && !v.includes('—') && new Set(v).size === 1; }"
    )


#: Display name → signal id of the tab's signals.
IDS = {
    "Pitch-KF-Right Shank [deg]": "right_shank/pitch/kf",
    "Pitch-Acc-Right Shank [deg]": "right_shank/pitch/acc",
    "Ang.Rate(Y axis)-Right Shank-C [deg/s]": "right_shank/gyr/y/cal",
    "Acceleration(X axis)-Right Shank-C [g]": "right_shank/acc/x/cal",
    "Yaw-EKF-Center Trunk [deg]": "trunk/yaw/ekf",
}
FULL = (0.0, 60.0 - 1 / 200)


def test_results_plot_what_each_cell_holds_and_read_one_time(
    page: Page, sim_folder, server
) -> None:
    """A8: every cell's readout at one time, interpolated from the full-resolution samples;
    B14: one y axis per unit (three units refused with a message), headings continuous
    unless wrapped, several ticks on every axis."""
    requests: list[str] = []
    page.on("request", lambda r: requests.append(r.url))
    _to_results(page, sim_folder)
    warnings = page.get_by_role("region", name="Warnings")  # the reader's, above the plots
    warnings.get_by_role("button", name="Hide warnings").click()
    data_url = next(u for u in requests if u.split("?")[0].endswith("/data"))  # GET or POST
    session_id = data_url.split("/api/sessions/")[1].split("/")[0]
    page.shots("results")
    # one y axis per unit: cell 2 has a "deg/s" and a "g" axis, never "g, deg/s"
    assert sorted(json.loads(_cell(page, 2).get_attribute("data-y-axes") or "[]")) == ["deg/s", "g"]
    expect(_cell(page, 4).get_by_role("alert")).to_contain_text(
        "This cell mixes 3 units (g, deg/s, deg); a plot has one y axis per unit"
    )
    for k in (1, 2, 3):
        drawn = json.loads(_cell(page, k).get_attribute("data-y-ticks") or "[]")
        assert drawn and all(len(ticks) >= 3 for ticks in drawn), (k, drawn)

    # The cursor over cell 2: every cell reads the same time, from the full-resolution data.
    _hover_at(page, 2, 23.4567, FULL)
    _readout_settled(page)
    page.shots("readout")
    asked = [u for u in requests if "/readout?" in u]
    t = float(parse_qs(urlsplit(asked[-1]).query)["t"][0])  # the exact time the legend shows
    assert f"{t:.3f}" == _legend(page, 1)[0] and abs(t - 23.4567) < 0.1
    for k in (1, 2, 3):
        names = _cell(page, k).locator(".u-legend .u-label").all_inner_texts()[1:]
        for name, shown in zip(names, _legend(page, k)[1:], strict=True):
            time, values = _series(
                server,
                session_id,
                IDS[name.rstrip(":").removesuffix(" ⚠")],
                t0=t - 0.05,
                t1=t + 0.05,
            )
            expected = np.interp(t, time, values)
            assert float(shown) == pytest.approx(expected, rel=1e-3, abs=1e-3), name

    # The heading: stored wrapped at ±180°, drawn (and read) continuous unless "Wrap angles".
    time, stored = _series(server, session_id, "trunk/yaw/ekf", wrap=True)
    assert np.abs(np.diff(stored)).max() > 300
    continuous = np.degrees(np.unwrap(np.radians(stored)))
    at = int(np.flatnonzero(np.abs(continuous - stored) > 300)[0]) + 40  # past a wrap
    t_wrap = float(time[at])
    _hover_at(page, 3, t_wrap, FULL)
    _readout_settled(page)
    yaw_time = float(parse_qs(urlsplit(requests[-1]).query)["t"][0])
    yaw = float(_legend(page, 3)[1])
    assert yaw == pytest.approx(np.interp(yaw_time, time, continuous), abs=0.05)
    assert abs(yaw) > 180
    page.shots("heading-continuous")
    page.get_by_label("Wrap angles to ±180°").check()
    _hover_at(page, 3, t_wrap, FULL, dy=40)
    _readout_settled(page)
    wrapped_time = float(parse_qs(urlsplit(requests[-1]).query)["t"][0])
    wrapped = float(_legend(page, 3)[1])
    assert "wrap=true" in requests[-1]
    assert wrapped == pytest.approx(np.interp(wrapped_time, time, stored), abs=0.05)
    assert abs(wrapped) <= 180
    page.shots("heading-wrapped")


def _css_hex(color: str) -> str:
    r, g, b = (int(x) for x in re.findall(r"\d+", color)[:3])
    return f"#{r:02x}{g:02x}{b:02x}"


def test_saved_figures_are_what_is_on_screen(page: Page, sim_folder) -> None:
    """A7: the zoomed range (or, on request, the whole recording), the screen's colours and
    legends outside the plots; B20: saved within 2 s with the status shown."""
    _to_results(page, sim_folder)
    page.get_by_role("button", name="Zoom in").click()
    shown = page.get_by_label("Visible time range").inner_text()
    assert shown == "15.00–45.00 s"
    wait_painted(page, "Figure 1", 3)
    page.shots("zoomed")
    menu(page, "File", "Save figure as")
    dialog = page.get_by_role("dialog", name="Save figure as")
    expect(dialog.get_by_label("As on screen (15.00–45.00 s)")).to_be_checked()
    page.shots("save-dialog")
    started = time.perf_counter()
    png = download(page, lambda: dialog.get_by_role("button", name="Save").click())
    elapsed = time.perf_counter() - started
    with Image.open(png) as im:
        assert "15.00–45.00 s" in im.text["Description"] and "whole" not in im.text["Description"]
    assert elapsed < 6.0  # the 2 s target is measured in benchmarks/bench_figures.py

    menu(page, "File", "Save figure as")
    dialog.get_by_label("Format").select_option("svg")
    dialog.get_by_label("Whole recording").check()
    svg = download(page, lambda: dialog.get_by_role("button", name="Save").click()).read_text()
    assert re.search(r"0\.00–59\.99 s \(whole recording\)", svg)
    screen = [
        _css_hex(c)
        for c in _cell(page, 1)
        .locator(".u-legend .u-marker")
        .evaluate_all("ms => ms.slice(1).map(m => getComputedStyle(m).borderColor)")
    ]
    strokes = [
        c
        for c in re.findall(r"stroke: (#[0-9a-f]{6})", svg)
        if c not in ("#000000", "#b0b0b0", "#ffffff")
    ]
    assert screen == ["#1f77b4", "#d62728"] and strokes[:2] == screen


def test_the_tab_view_and_wrap_survive_back_and_a_reload(page: Page, sim_folder) -> None:
    """The view and the wrapping belong to the analysis: Back to the figures and Next, or a
    page reload, show the same range and wrapping, and Save figure still saves that range."""
    _to_results(page, sim_folder)
    page.get_by_role("button", name="Zoom in").click()
    shown = page.get_by_label("Visible time range")
    expect(shown).to_have_text("15.00–45.00 s")
    wrap = page.get_by_label("Wrap angles to ±180°")
    wrap.check()
    answer_back(page)
    expect(page.get_by_role("heading", name="Set structure of figures")).to_be_visible()
    page.get_by_role("button", name="Next").click()
    wait_painted(page, "Figure 1", 3)
    expect(shown).to_have_text("15.00–45.00 s")
    expect(wrap).to_be_checked()
    expect(_cell(page, 1)).to_have_attribute("data-view", re.compile(r"^14\.99\d*,44\.99\d*$"))
    page.reload()
    wait_painted(page, "Figure 1", 3)
    expect(shown).to_have_text("15.00–45.00 s")
    expect(wrap).to_be_checked()
    page.shots("reloaded-zoomed-wrapped")
    menu(page, "File", "Save figure as")
    dialog = page.get_by_role("dialog", name="Save figure as")
    expect(dialog.get_by_label("As on screen (15.00–45.00 s)")).to_be_checked()
    png = download(page, lambda: dialog.get_by_role("button", name="Save").click())
    with Image.open(png) as im:
        assert "15.00–45.00 s" in im.text["Description"]

"""Steps of the user's flow, shared by the end-to-end tests (Playwright locators by role and
accessible name, as a screen reader would find the controls)."""

from __future__ import annotations

import re
from pathlib import Path

from playwright.sync_api import Page, expect


def menu(page: Page, title: str, item: str) -> None:
    page.get_by_role("menuitem", name=title, exact=True).click()
    page.get_by_role("menu", name=title).get_by_role("menuitem", name=item).click()


def load_from_data_root(page: Page, root_name: str, parts: list[str]) -> None:
    menu(page, "File", "Load data")
    dialog = page.get_by_role("dialog", name="Load data")
    dialog.get_by_label("Data root").select_option(label=root_name)
    for folder in parts[:-1]:
        dialog.get_by_role("option", name=re.compile(rf"^{re.escape(folder)}\/")).click()
    dialog.get_by_role("option", name=re.compile(rf"^{re.escape(parts[-1])}")).click()
    dialog.get_by_role("button", name="Load", exact=True).click()
    expect(dialog).to_be_hidden()


def dismiss_error(page: Page, text: str) -> None:
    alert = page.get_by_role("alertdialog", name="Error")
    expect(alert).to_contain_text(text)
    alert.get_by_role("button", name="OK").click()
    expect(alert).to_be_hidden()


def body_part(page: Page, label: str):
    return page.get_by_role("group", name="Body diagram").get_by_role("checkbox", name=label)


def listed_unit(page: Page, label: str):
    return page.get_by_role("group", name="Selected units").get_by_role("checkbox", name=label)


def check_signal(page: Page, group: str, name: str) -> None:
    box = page.get_by_role("group", name=f"{group} signals").get_by_role("checkbox", name=name)
    box.check()


def set_figure_dimensions(page: Page, rows: str, cols: str) -> None:
    page.get_by_role("button", name="Figure options").click()
    dialog = page.get_by_role("dialog", name="Figure options")
    dialog.get_by_label("Rows").fill(rows)
    dialog.get_by_label("Columns").fill(cols)
    dialog.get_by_role("button", name="OK").click()


def select_cells(page: Page, cells: list[int]) -> None:
    """Make exactly ``cells`` (1-based) the selected cells of the current figure."""
    grid = page.get_by_role("group", name=re.compile(r"^Figure \d+ cells$"))
    for button in grid.get_by_role("button").all():
        k = int((button.get_attribute("aria-label") or "0").split()[-1])
        if (button.get_attribute("aria-pressed") == "true") != (k in cells):
            button.click()
    for k in cells:
        expect(grid.get_by_role("button", name=f"Cell {k}", exact=True)).to_have_attribute(
            "aria-pressed", "true"
        )


def put_signals(page: Page, cells: list[int], names: list[str]) -> None:
    page.get_by_label("Selected signals").select_option(label=names)
    select_cells(page, cells)
    page.get_by_role("button", name="Add signals").click()


def to_results(page: Page, signals: list[str]) -> None:
    """From the signal lists (the signals checked) to Results with ``signals`` in a 1×1
    figure, painted."""
    page.get_by_role("button", name="Next").click()
    expect(page.get_by_role("heading", name="Set structure of figures")).to_be_visible(
        timeout=60_000
    )
    put_signals(page, [1], signals)
    page.get_by_role("button", name="Next").click()
    wait_painted(page, "Figure 1", 1)


def gait_screen(page: Page):
    """Results → the Gait screen (its region)."""
    page.get_by_role("group", name="Gait").get_by_role("button", name="Gait analysis").click()
    screen = page.get_by_role("region", name="Gait analysis")
    expect(screen.get_by_role("heading", name="Gait analysis")).to_be_visible()
    return screen


def wait_painted(page: Page, figure: str, n_cells: int) -> None:
    for k in range(1, n_cells + 1):
        plot = page.get_by_role("figure", name=f"{figure}, cell {k}")
        expect(plot).to_have_attribute("data-state", re.compile("ready|loading"))
    script = (
        "n => [...document.querySelectorAll('.plot-grid .timeplot')]"
        ".filter(e => e.querySelector('canvas')).length >= n"
    )
    page.wait_for_function(script, arg=n_cells)


#: Milliseconds a download may take to start: a PDF report is rendered first (the real
#: ECnsole insoles' took over Playwright's default 20 s at load ~16, 2026-12-25).
DOWNLOAD_TIMEOUT_MS = 60_000


def download(page: Page, action) -> Path:
    with page.expect_download(timeout=DOWNLOAD_TIMEOUT_MS) as info:
        action()
    d = info.value
    path = Path(d.path())
    return path.rename(path.with_name(d.suggested_filename))


def to_signal_lists(page: Page, folder_name: str, file_name: str, units: list[str]) -> None:
    """Load a simulated GaitWatch recording, accept the spike review, choose ``units``."""
    load_from_data_root(page, folder_name, [file_name])
    expect(page.get_by_role("heading", name="Magnetometer review")).to_be_visible()
    page.get_by_role("button", name="Apply").click()
    expect(page.get_by_role("heading", name="Select the unit")).to_be_visible()
    for label in units:
        listed_unit(page, label).check()
    page.get_by_role("button", name="Next").click()
    expect(
        page.get_by_role("heading", name="Select the data you wish to be displayed")
    ).to_be_visible()


def to_figures(page: Page, folder_name: str, file_name: str, signals: list[str]) -> None:
    """From start-up to "Set structure of figures" with the Right Shank's ``signals``
    (orientation signal names) selected and processed."""
    to_signal_lists(page, folder_name, file_name, ["Right Shank"])
    for name in signals:
        check_signal(page, "Orientation", re.compile(rf"^{re.escape(name)}"))
    page.get_by_role("button", name="Next").click()
    expect(page.get_by_role("heading", name="Set structure of figures")).to_be_visible(
        timeout=60_000
    )


def answer_back(page: Page, answer: str = "Yes") -> None:
    """Press Back and answer the 2014 GUI's question."""
    page.get_by_role("button", name="Back", exact=True).click()
    page.get_by_role("alertdialog", name="Back").get_by_role("button", name=answer).click()

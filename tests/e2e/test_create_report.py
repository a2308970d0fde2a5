"""File → Create report… in a real browser: the header fields, the normative set, the preview
(the HTML report in the page) and the PDF and HTML downloads, for a simulated GaitWatch walk
and the real ECnsole insoles (``$GAITSCOPE_DATA/ecnsole/gw02.csv``)."""

from __future__ import annotations

import re
import time
from pathlib import Path

import pypdf
import pytest
from playwright.sync_api import Locator, Page, expect

from tests.conftest import require
from tests.e2e.conftest import SIM_NAME, load_over_api
from tests.e2e.flows import (
    check_signal,
    download,
    gait_screen,
    menu,
    to_results,
    to_signal_lists,
)
from tests.e2e.test_gait_screen import gw02_feet_to_results

pytestmark = pytest.mark.browser

EXTERNAL = re.compile(r"""(?:src|href)\s*=\s*["']?\s*(?:https?:)?//""", re.IGNORECASE)


def _app_cadence(page: Page) -> float:
    """The Gait summary's cadence over both sides (steps/min), as the app shows it."""
    summary = gait_screen(page).get_by_role("table", name="Summary per side")
    row = summary.get_by_role("row", name=re.compile(r"^Cadence"))
    return float(row.locator("td").nth(6).inner_text().split(" ± ")[0])


def _simulated_walk_to_results(page: Page, sim_folder: Path) -> None:
    """The simulated GaitWatch walk's shanks processed (their Kalman pitch) up to the Gait
    screen."""
    to_signal_lists(page, sim_folder.name, SIM_NAME, ["Right Shank", "Left Shank"])
    check_signal(page, "Orientation", re.compile(r"^Pitch-KF-Right Shank"))
    to_results(page, ["Pitch-KF-Right Shank"])


def _open_report_dialog(page: Page) -> Locator:
    """File → Create report…: the dialog."""
    menu(page, "File", "Create report…")
    return page.get_by_role("dialog", name="Create report")


def _create_report(page: Page, patient_id: str, condition: str, shot: str) -> tuple[Path, Path]:
    """Fill the dialog, preview, download the PDF and the HTML; return both files."""
    dialog = _open_report_dialog(page)
    normative = dialog.get_by_label("Normative set")
    expect(normative).to_contain_text("Healthy adults")
    expect(dialog.get_by_label("Compare with")).to_have_value("")
    dialog.get_by_label("Patient id").fill(patient_id)
    dialog.get_by_label("Name", exact=True).fill("Jane Doe")
    dialog.get_by_label("Condition").fill(condition)
    dialog.get_by_label("Notes").fill("first visit")
    page.shots(f"{shot}-dialog")
    dialog.get_by_role("button", name="Preview").click()
    preview = dialog.frame_locator("iframe[title='Report preview']")
    expect(preview.get_by_text(patient_id).first).to_be_visible(timeout=60_000)
    expect(preview.get_by_text(condition).first).to_be_visible()
    page.shots(f"{shot}-preview")
    # scroll the report inside its frame only (the dialog stays where it is)
    preview.get_by_role("heading", name="The recording").evaluate(
        "e => { e.ownerDocument.scrollingElement.scrollTop = e.offsetTop - 8; }"
    )
    page.shots(f"{shot}-preview-summary")
    pdf = download(page, lambda: dialog.get_by_role("button", name="Download PDF").click())
    html = download(page, lambda: dialog.get_by_role("button", name="Download HTML").click())
    dialog.get_by_role("button", name="Close").click()
    expect(dialog).to_be_hidden()
    return pdf, html


def _check_files(pdf: Path, html: Path, cadence: float, patient_id: str) -> None:
    assert pdf.suffix == ".pdf" and html.suffix == ".html"
    reader = pypdf.PdfReader(pdf)
    assert len(reader.pages) >= 1
    text = "".join(page.extract_text() for page in reader.pages)
    assert patient_id in text and "Jane Doe" in text
    # the report writes the cadence as the app does, to one decimal (gait._display)
    shown = {f"{cadence:.1f}"}
    # the summary's cadence row: left, right, both mean ± SD (typst wraps the unit)
    row = re.search(r"Cadence steps/\s*min\s*\S+ ± \S+ \S+ ± \S+ (\S+) ±", text)
    assert row is not None and row.group(1) in shown, (shown, row)
    page = html.read_text(encoding="utf-8")
    assert patient_id in page and not EXTERNAL.search(page)
    assert any(f"{s} ±" in page for s in shown)


def _processed_over_api(server) -> dict:
    """Another client loads and processes the same walk (a second session to compare with)."""
    import httpx

    session = load_over_api(server)
    config = {"units": ["right_shank", "left_shank"]}
    r = httpx.post(f"{server.url}api/sessions/{session['id']}/jobs", json={"config": config},
                   headers=server.headers, timeout=30)  # fmt: skip
    assert r.status_code in (200, 201, 202), r.text[:300]
    job = r.json()
    deadline = time.monotonic() + 120
    while job["state"] not in ("done", "error", "cancelled") and time.monotonic() < deadline:
        time.sleep(0.5)
        job = httpx.get(f"{server.url}api/jobs/{job['id']}", timeout=10).json()
    assert job["state"] == "done", job
    return session


def test_create_report_for_a_simulated_walk(page: Page, sim_folder, server) -> None:
    _simulated_walk_to_results(page, sim_folder)
    cadence = _app_cadence(page)
    assert 80 < cadence < 140, cadence
    pdf, html = _create_report(page, "P-017", "OFF medication", "gaitwatch")
    _check_files(pdf, html, cadence, "P-017")

    # a second processed session is offered and put beside the first
    other = _processed_over_api(server)
    dialog = _open_report_dialog(page)
    choice = dialog.get_by_label("Compare with")
    expect(choice.locator("option")).to_have_count(2)
    choice.select_option(other["id"])
    dialog.get_by_role("button", name="Preview").click()
    preview = dialog.frame_locator("iframe[title='Report preview']")
    comparison = preview.get_by_role("heading", name="Comparison with a second session")
    expect(comparison).to_be_visible(timeout=60_000)
    comparison.evaluate("e => { e.ownerDocument.scrollingElement.scrollTop = e.offsetTop - 8; }")
    page.shots("gaitwatch-comparison")

    # the comparison's patient-id warning shows in the dialog, and the second id resolves it
    dialog.get_by_label("Patient id", exact=True).fill("P-017")
    dialog.get_by_role("button", name="Preview").click()
    warnings = dialog.get_by_role("alert", name="Report warnings")
    expect(warnings).to_contain_text("Only one session has a patient id", timeout=60_000)
    dialog.get_by_label("Second session's patient id").fill("P-018")
    dialog.get_by_role("button", name="Preview").click()
    expect(warnings).to_contain_text("different patient ids (P-017 and P-018)", timeout=60_000)
    expect(preview.get_by_role("heading", name="Clinical gait report")).to_be_visible()
    page.shots("gaitwatch-compare-warnings")
    dialog.get_by_label("Second session's patient id").fill("P-017")
    dialog.get_by_role("button", name="Preview").click()
    expect(preview.get_by_role("heading", name="Comparison with a second session")).to_be_visible(
        timeout=60_000
    )
    expect(warnings).not_to_contain_text("patient id")
    dialog.get_by_role("button", name="Close").click()


BAD_NORMS = """name: Ours
sources: {lab: Our lab}
bands:
  - parameter: cadence
    unit: steps/min
    mean: 200
    sd: -5
    source: lab
"""
OWN_NORMS = BAD_NORMS.replace("sd: -5", "sd: 5")


def test_create_report_with_your_own_normative_file(page: Page, sim_folder, tmp_path) -> None:
    page.set_viewport_size({"width": 1366, "height": 768})  # a common clinic laptop
    _simulated_walk_to_results(page, sim_folder)
    dialog = _open_report_dialog(page)
    expect(dialog.get_by_label("Normative set")).to_contain_text("UNISS-UNIGE elderly walkers")
    bad, own = tmp_path / "ours-bad.yaml", tmp_path / "ours.yaml"
    bad.write_text(BAD_NORMS)
    own.write_text(OWN_NORMS)
    dialog.get_by_label("Normative file (YAML)").set_input_files(bad)
    error = page.get_by_role("alertdialog")
    expect(error).to_contain_text(
        "ours-bad.yaml: line 7, bands.0.sd: Input should be greater than 0"
    )
    page.shots("own-normative-error")
    error.get_by_role("button").first.click()
    dialog.get_by_label("Normative file (YAML)").set_input_files(own)
    choice = dialog.get_by_label("Normative set")
    expect(choice).to_have_value("upload:ours")
    expect(dialog.get_by_text("your file, offered until GaitScope is closed")).to_be_visible()
    dialog.get_by_role("button", name="Preview").click()
    preview = dialog.frame_locator("iframe[title='Report preview']")
    expect(
        preview.get_by_text("is below the band 190–210 steps/min (all adults; lab).")
    ).to_be_visible(timeout=60_000)
    expect(dialog.get_by_text("1 normative band used (listed in the report).")).to_be_visible()
    page.shots("own-normative-preview")


@pytest.mark.realdata
def test_create_report_for_the_real_ecnsole_insoles(page: Page, data_dir) -> None:
    require(data_dir / "ecnsole" / "gw02.csv")
    gw02_feet_to_results(page, data_dir)
    cadence = _app_cadence(page)
    pdf, html = _create_report(page, "GW02", "insoles, comfortable speed", "ecnsole")
    _check_files(pdf, html, cadence, "GW02")


def test_create_report_patient_fields_age_and_refusal(page: Page, sim_folder) -> None:
    """Every patient field of the library is offered; without an age the dialog says the
    age-stratified bands will not be applied; a birth date after the session is refused beside
    the field (the dialog keeps what was typed); with the age the age band is used."""
    _simulated_walk_to_results(page, sim_folder)
    dialog = _open_report_dialog(page)
    expect(dialog.get_by_label("Normative set")).to_contain_text("Healthy adults")
    for label in ("Birth date", "Age (years)", "Session date", "Clinician"):
        expect(dialog.get_by_label(label, exact=True)).to_be_visible()
    sex = dialog.get_by_role("combobox", name=re.compile("^Sex"))
    expect(sex.locator("option")).to_have_text(["not given", "Female", "Male", "Other"])
    note = dialog.get_by_role("note")
    expect(note).to_contain_text(
        "Age not known: the set's bands for an age range will not be applied"
    )
    page.shots("patient-age-unknown")

    dialog.get_by_label("Birth date").fill("2030-01-02")
    dialog.get_by_label("Session date").fill("2026-11-30")
    expect(note).to_be_hidden()  # an age from the dates (the server checks them)
    dialog.get_by_role("button", name="Preview").click()
    refusal = dialog.locator(".report-field", has_text="Session date").get_by_role("alert")
    expect(refusal).to_have_text(
        "the session (2026-11-30) is before the birth date (2030-01-02)", timeout=30_000
    )
    expect(dialog.get_by_label("Session date")).to_have_attribute("aria-invalid", "true")
    expect(page.get_by_role("alertdialog")).to_have_count(0)  # said in the dialog, not over it
    expect(dialog.get_by_label("Birth date")).to_have_value("2030-01-02")
    page.shots("patient-birth-after-session")

    dialog.get_by_label("Birth date").fill("")
    expect(refusal).to_have_count(0)
    dialog.get_by_label("Session date").fill("")
    dialog.get_by_label("Age (years)").fill("72")
    sex.select_option("female")
    expect(note).to_be_hidden()
    dialog.get_by_role("button", name="Preview").click()
    preview = dialog.frame_locator("iframe[title='Report preview']")
    expect(preview.get_by_text("age 70–79 y").first).to_be_attached(timeout=60_000)
    page.shots("patient-age-72-preview")

"""The report routes: the shipped normative sets and a processed session's report (HTML, PDF,
a second session beside it), with the gait layer's numbers, and the user errors as one
message each."""

from __future__ import annotations

import io
import re

import pypdf

from gaitscope import report
from tests.server import test_gait
from tests.server.conftest import TestClient
from tests.server.test_jobs import _events

# the simulated walk processed over the API, and the library's own analysis of it
walk_file, walked, expected = test_gait.walk_file, test_gait.walked, test_gait.expected
GAIT_OPTIONS = test_gait.GAIT_OPTIONS

CONFIG = {"units": ["right_shank", "left_shank", "right_thigh"], "gait": GAIT_OPTIONS}


def test_the_shipped_normative_sets_are_listed_default_first(client: TestClient) -> None:
    sets = client.get("/api/report/normative").json()
    assert sets[0]["id"] == report.DEFAULT_NORMATIVE.stem
    assert sets[0]["name"] == report.default_normative().name
    assert sets[0]["bands"] == len(report.default_normative().bands) > 0
    # healthy_adults.yaml has gait-speed bands for age ranges, none for one sex
    assert sets[0]["stratified_by"] == ["age"]


def test_the_html_and_pdf_reports_hold_the_gait_layers_cadence(client, walked, expected) -> None:
    sid = walked["id"]
    body = {
        "format": "html",
        "patient": {"id": "P-017", "name": "Jane Doe", "condition": "OFF medication"},
        "normative": report.DEFAULT_NORMATIVE.stem,
    }
    r = client.post(f"/api/sessions/{sid}/report", json=body)
    assert r.status_code == 200, r.text
    assert r.headers["content-type"].startswith("text/html")
    assert 'filename="sim_report.html"' in r.headers["content-disposition"]
    html = r.text
    assert "P-017" in html and "Jane Doe" in html and "OFF medication" in html
    assert not re.search(r"""(src|href)\s*=\s*["']?https?://""", html)
    model = report.build(expected)
    value = model.row("cadence").both.mean
    assert value is not None
    assert f"{value:.1f} ±" in html
    # made in the app: no command line holds its settings (device, units, options, patient),
    # so the methods say so rather than print a command that makes another report
    assert "Reproduce this report with" not in html and "gaitscope report" not in html
    assert "This report was made in the app: no command reproduces its settings" in html

    r = client.post(
        f"/api/sessions/{sid}/report", json={**body, "format": "pdf", "anonymise": True}
    )
    assert r.status_code == 200 and r.headers["content-type"] == "application/pdf"
    # anonymised: the download's name and the report hold neither the file's name (a GaitWatch
    # file's name holds the recording's date and time) nor its digest
    assert 'filename="anonymised_report.pdf"' in r.headers["content-disposition"]
    pdf = pypdf.PdfReader(io.BytesIO(r.content))
    text = "".join(page.extract_text() for page in pdf.pages)
    assert len(pdf.pages) >= 1 and "P-017" in text and "Jane Doe" not in text
    assert "sim.mat" not in text and "recording.mat" in text
    assert "This report was made in the app" in " ".join(text.split())
    r = client.post(f"/api/sessions/{sid}/report", json={**body, "anonymise": True})
    assert "sim.mat" not in r.text and "sim_report" not in r.text
    assert "(removed: it would identify the file)" in r.text
    # the summary's cadence row: left, right, both mean ± SD (typst wraps the unit), to a tenth
    assert re.search(rf"Cadence steps/\s*min\s*\S+ ± \S+ \S+ ± \S+ {value:.1f} ±", text)


def test_a_second_session_is_put_beside_the_first(client, walked) -> None:
    other = client.post("/api/sessions", json={"root": 0, "path": "walk/sim.mat"}).json()
    sid = walked["id"]
    r = client.post(f"/api/sessions/{sid}/report", json={"compare_session": other["id"]})
    assert r.status_code == 400 and "is not processed" in r.json()["detail"], r.text
    r = client.post(f"/api/sessions/{sid}/report", json={"compare_session": sid})
    assert r.status_code == 400 and "another session" in r.json()["detail"]
    job = client.post(f"/api/sessions/{other['id']}/jobs", json={"config": CONFIG}).json()
    assert _events(client, job["id"])[-1]["state"] == "done"
    body = {
        "compare_session": other["id"],
        "patient": {"id": "P-1"},
        "compare_patient": {"id": "P-2"},
    }
    r = client.post(f"/api/sessions/{sid}/report", json=body)
    assert r.status_code == 200, r.text
    assert 'id="comparison"' in r.text and "P-2" in r.text


def test_bad_requests_are_one_message(client, gaitwatch, walked) -> None:
    r = client.post(f"/api/sessions/{gaitwatch['id']}/report", json={})
    assert r.status_code == 400 and "process the recording first" in r.json()["detail"]
    sid = walked["id"]
    r = client.post(f"/api/sessions/{sid}/report", json={"normative": "nope"})
    assert r.status_code == 400 and "no set 'nope'" in r.json()["detail"]
    r = client.post(f"/api/sessions/{sid}/report", json={"patient": {"sex": "x"}})
    assert r.status_code == 422
    # a refused header field is named where it is, with the library's words (the dialog puts
    # them beside the field)
    patient = {"birth_date": "2030-01-02", "session_date": "2026-11-30"}
    r = client.post(f"/api/sessions/{sid}/report/preview", json={"patient": patient})
    assert r.status_code == 422
    assert r.json()["problems"] == [{
        "field": ["patient", "session_date"],
        "message": "the session (2026-11-30) is before the birth date (2030-01-02)",
    }]  # fmt: skip
    r = client.post(f"/api/sessions/{sid}/report", json={"format": "docx"})
    assert r.status_code == 422


def test_only_processed_sessions_are_offered_as_the_second(client, gaitwatch, walked) -> None:
    offered = {s["id"]: s for s in client.get("/api/report/sessions").json()}
    assert walked["id"] in offered and gaitwatch["id"] not in offered
    assert offered[walked["id"]]["file_name"] == "sim.mat"


LAB = """name: Our lab
sources:
  lab: Our lab, healthy controls, 2026.
bands:
  - parameter: cadence
    unit: steps/min
    mean: 200
    sd: 5
    source: lab
"""


def test_an_uploaded_normative_file_is_offered_and_used(client, walked) -> None:
    files = {"file": ("lab.yaml", LAB.encode(), "application/x-yaml")}
    r = client.post("/api/report/normative", files=files)
    assert r.status_code == 201, r.text
    assert r.json() == {"id": "upload:lab", "name": "Our lab", "description": "", "bands": 1,
                        "curves": 0, "uploaded": True, "stratified_by": []}  # fmt: skip
    listed = client.get("/api/report/normative").json()
    assert listed[0]["id"] == report.DEFAULT_NORMATIVE.stem and listed[-1]["id"] == "upload:lab"
    assert "uniss_unige_elderly" in {s["id"] for s in listed}
    r = client.post(f"/api/sessions/{walked['id']}/report/preview",
                    json={"normative": "upload:lab"})  # fmt: skip
    assert r.status_code == 200, r.text
    # 200 ± 2·5 steps/min, from the file written above: the walk's cadence is below it
    assert r.json()["bands_used"] == ["cadence (mean): 190–210 steps/min, all adults [lab]"]
    assert "(both sides) is below the band 190–210 steps/min (all adults; lab)." in r.json()["html"]


def test_a_bad_normative_upload_names_the_line_and_field(client) -> None:
    bad = LAB.replace("sd: 5", "sd: -5")
    r = client.post("/api/report/normative", files={"file": ("lab2.yaml", bad.encode(), "")})
    assert r.status_code == 400
    assert r.json()["detail"] == "lab2.yaml: line 8, bands.0.sd: Input should be greater than 0"
    assert "upload:lab2" not in {s["id"] for s in client.get("/api/report/normative").json()}
    r = client.post("/api/report/normative", files={"file": ("x.yaml", b"\xff\xfe", "")})
    assert (
        r.status_code == 400
        and r.json()["detail"] == "x.yaml: a normative file is UTF-8 text (YAML)"
    )


def test_the_preview_carries_the_comparisons_warnings(client, walked) -> None:
    other = client.post("/api/sessions", json={"root": 0, "path": "walk/sim.mat"}).json()
    job = client.post(f"/api/sessions/{other['id']}/jobs", json={"config": CONFIG}).json()
    assert _events(client, job["id"])[-1]["state"] == "done"
    body = {"compare_session": other["id"], "patient": {"id": "P-1"}}
    r = client.post(f"/api/sessions/{walked['id']}/report/preview", json=body)
    assert r.status_code == 200, r.text
    assert any("patient id" in w for w in r.json()["warnings"]), r.json()["warnings"]
    body["compare_patient"] = {"id": "P-1"}
    r = client.post(f"/api/sessions/{walked['id']}/report/preview", json=body)
    assert not any("patient id" in w for w in r.json()["warnings"]), r.json()["warnings"]

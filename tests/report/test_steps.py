"""A report on a lower-back accelerometer alone (steps whose sides are unknown): the walking
bouts, walking time and cadence from the steps are shown, nothing claims a stride."""

from __future__ import annotations

import dataclasses
import io
import re

import pypdf

from gaitscope import process
from gaitscope.gait import GaitConfig, analyse_units, units_from_result
from gaitscope.report import build, render_html, render_pdf
from tests.gait.recordings import subset
from tests.report.conftest import Session


def _trunk_only(walk: Session) -> Session:
    """The walk's trunk unit alone, its gyroscope and magnetometer dropped after reading."""
    processed = process(subset(walk.processed.recording, units=("trunk",)))
    units = {
        u: dataclasses.replace(g, gyr=None, mag=None)
        for u, g in units_from_result(processed).items()
    }
    return Session(None, processed, analyse_units(units, GaitConfig().resolve()))


def test_a_report_of_steps_whose_sides_are_unknown(walk: Session) -> None:
    steps = _trunk_only(walk)
    model = build(steps.gait, steps.processed)
    assert not model.has_gait and model.has_steps and model.summary == []
    cadence = steps.gait.value("step_cadence_spm")
    (finding,) = model.findings
    assert finding.startswith("Walking was found from steps whose sides are unknown")
    assert f"cadence {cadence:.1f} steps/min" in finding and "No stride parameter" in finding
    (bout,) = model.bouts  # one bout of the whole walk (no turn splits it without a gyroscope)
    assert bout.n_strides == 0 and bout.n_steps > 60
    html = render_html(model)
    recording = html[html.index("<h3>The recording</h3>") : html.index("Normative bands")]
    assert "Cadence (from steps, sides unknown)" in recording and "Walking time" in recording
    assert "Parameters per side" not in html
    row = re.search(r"<th>Distance \[m\]</th></tr>\s*<tr>(.*?)</tr>", html, re.S)
    assert row is not None
    cells = re.findall(r"<td[^>]*>(.*?)</td>", row.group(1))
    assert cells[3:7] == ["0", str(bout.n_steps), "—", "—"], cells  # strides, steps, L/R, turning
    text = "".join(p.extract_text() for p in pypdf.PdfReader(io.BytesIO(render_pdf(model))).pages)
    text = re.sub(r"\s+", " ", text)  # the table's headers wrap
    assert "Cadence (from steps, sides unknown)" in text and "Parameters per side" not in text
    assert f" 0 {bout.n_steps} — — " in text  # the bout's strides, steps, left/right, turning

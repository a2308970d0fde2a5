"""A report whose every unit lost the sensors its event detectors need (issue 14 §6): one
finding saying nothing could be assessed, turns and bouts "not assessed" (not "none found"),
and no count."""

from __future__ import annotations

import dataclasses
import io

import pypdf

from gaitscope import process
from gaitscope.gait import GaitConfig, analyse_units, units_from_result
from gaitscope.report import build, render_html, render_pdf
from tests.gait.recordings import subset
from tests.report.conftest import Session


def _all_dropped(walk: Session) -> Session:
    """Both shanks and the trunk with accelerometer and gyroscope left out by the checks."""
    processed = process(subset(walk.processed.recording, units=("right_shank", "left_shank",
                                                                 "trunk")))  # fmt: skip
    units = {
        u: dataclasses.replace(g, acc=None, gyr=None, angles={}, dropped={
            "acc": f"{g.label}: its accelerometer … is not used",
            "gyr": f"{g.label}: its gyroscope … is not used"})
        for u, g in units_from_result(processed).items()
    }  # fmt: skip
    return Session(None, processed, analyse_units(units, GaitConfig().resolve()))


def test_a_report_with_every_sensor_dropped_claims_nothing(walk: Session) -> None:
    gone = _all_dropped(walk)
    model = build(gone.gait, gone.processed)
    assert not model.has_gait and not model.has_steps
    assert not model.turns_assessed and not model.bouts_assessed
    (finding,) = model.findings
    assert finding.startswith("No gait could be assessed in this recording")
    assert model.overall == []  # no "0 strides", "0 turns", "walking time 0 s"
    assert not model.strides_assessed
    html = render_html(model)
    pdf = " ".join(p.extract_text() for p in pypdf.PdfReader(io.BytesIO(render_pdf(model))).pages)
    pdf = " ".join(pdf.split())  # (line breaks of the PDF's text as spaces)
    for text in (html, pdf):
        assert "Turns were not assessed" in text and "Walking bouts were not assessed" in text
        assert "Strides were not measured" in text and "nothing is measured" in text
        for claim in ("No turns found", "No walking bouts found", "No strides were detected",
                      "strides were measured", "Measured strides"):  # fmt: skip
            assert claim not in text, claim

"""Comparison mode: both sessions' values, their difference, the change that counts, and
warnings for another device or another patient (still allowed)."""

from __future__ import annotations

import pytest

from gaitscope.report import PatientInfo, Session, build
from tests.report.conftest import Session as Recorded


def test_two_sessions_side_by_side(walk: Recorded, insoles: Recorded, patient) -> None:
    other = Session(insoles.gait, insoles.processed, PatientInfo(id="P-018"))
    model = build(walk.gait, walk.processed, patient=patient, compare=other)
    c = model.comparison
    assert c is not None and c.header.device_id == "ecnsole"
    assert c.warnings == [
        "The sessions were recorded with different devices (GaitWatch and ECnsole): "
        "differences may come from the devices, not the patient.",
        "The sessions belong to different patient ids (P-017 and P-018).",
    ]
    rows = {(r.parameter, r.side): r for r in c.rows}
    cadence = rows[("cadence", "both")]
    a, b = walk.gait.mean("cadence"), insoles.gait.mean("cadence")
    assert cadence.this == a and cadence.other == b
    assert cadence.difference == pytest.approx(a - b, rel=1e-12)
    assert cadence.change is None and cadence.exceeds is None  # no change known for cadence
    speed = rows[("gait_speed", "both")]
    assert speed.change == 0.05 and speed.change_source == "perera2006"
    assert speed.change_kind == "meaningful change"
    # the 20 Hz insoles' foot trajectory is withheld (too slow a rate): no speed to compare
    assert speed.this == walk.gait.mean("gait_speed") and speed.other is None
    assert speed.difference is None and speed.exceeds is None
    assert "perera2006" in c.citations
    # parameters only one device measures have no other value (knee angles: GaitWatch only)
    knee = rows[("knee_rom", "both")]
    assert knee.this is not None and knee.other is None and knee.difference is None
    assert {cv.id for cv in c.curves} == {
        cv.id for cv in build(insoles.gait, insoles.processed).curves
    }


def test_same_patient_same_device_gives_no_warning(walk: Recorded, patient) -> None:
    other = Session(walk.gait, walk.processed, patient)
    c = build(walk.gait, walk.processed, patient=patient, compare=other).comparison
    assert c is not None
    assert c.warnings == ["Both sessions are the same recording file (identical SHA-256)."]
    assert all(r.difference in (0.0, None) for r in c.rows)


def test_a_missing_patient_id_is_warned(walk: Recorded, insoles: Recorded, patient) -> None:
    c = build(walk.gait, walk.processed, patient=patient,
              compare=Session(insoles.gait, insoles.processed)).comparison  # fmt: skip
    assert c is not None
    assert "Only one session has a patient id: check that both are the same patient." in (
        c.warnings
    )


def test_anonymising_shifts_both_sessions_alike(walk: Recorded, insoles: Recorded, patient) -> None:
    later = patient.model_copy(update={"session_date": patient.session_date.replace(day=28)})
    model = build(walk.gait, walk.processed, patient=later, anonymise=True, shift_days=10,
                  compare=Session(insoles.gait, insoles.processed, patient))  # fmt: skip
    assert model.comparison is not None
    a = model.header.patient.session_date
    b = model.comparison.header.patient.session_date
    assert a is not None and b is not None and (b - a).days == 2
    assert model.comparison.header.patient.name is None

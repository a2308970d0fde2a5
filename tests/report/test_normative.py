"""Normative files and patient sidecars: the shipped default, and every bad field named with
its file, line and field."""

from __future__ import annotations

from pathlib import Path

import pytest

from gaitscope.report import (
    NormativeError,
    PatientError,
    build,
    default_normative,
    load_normative,
    load_patient,
    parse_normative,
)
from tests.report.conftest import Session

GOOD = """\
name: lab norms
sources:
  lab: Our lab, 2026.
bands:
  - parameter: cadence
    unit: steps/min
    mean: 110
    sd: 8
    source: lab
"""


def test_the_default_set_cites_a_source_for_every_value() -> None:
    norms = default_normative()
    assert norms.bands and norms.changes
    for item in [*norms.bands, *norms.changes]:
        assert item.source in norms.sources and len(norms.sources[item.source]) > 40
        assert item.note  # how the value was derived, in the file
    speed = next(b for b in norms.bands if b.parameter == "gait_speed" and b.low is not None)
    assert speed.limits == (1.0, float("inf")) and speed.stratum() == "age 70–79 y"


def test_a_band_is_mean_plus_minus_k_sd() -> None:
    (band,) = parse_normative(GOOD, "n.yaml").bands
    assert band.limits == (94.0, 126.0) and not band.reference_only


@pytest.mark.parametrize(
    ("change", "message"),
    [
        (("    sd: 8", "    sd: -8"), "line 8, bands.0.sd: Input should be greater than 0"),
        (("    source: lab", "    source: perry"),
         "line 9, bands.0.source: source 'perry' is not among the file's sources (lab)"),
        (("    unit: steps/min", "    unit: steps/min\n    sex: woman"),
         "line 7, bands.0.sex: Input should be 'any', 'female' or 'male'"),
        (("    mean: 110", "    mean: fast"),
         "line 7, bands.0.mean: Input should be a valid number"),
        (("    sd: 8", "    sd: 8\n    low: 90"),
         "line 5, bands.0: give either mean and sd, or low/high limits, not both"),
        (("    mean: 110\n    sd: 8", "    lo: 90"), "line 7, bands.0.lo: Extra inputs"),
        (("name: lab norms\n", ""), "line 1, name: Field required"),
    ],
)  # fmt: skip
def test_bad_fields_are_named_with_their_line(change: tuple[str, str], message: str) -> None:
    text = GOOD.replace(*change, 1)
    assert text != GOOD
    with pytest.raises(NormativeError) as err:
        parse_normative(text, "norms.yaml")
    assert str(err.value).startswith("norms.yaml: ")
    assert message in str(err.value)


def test_not_yaml_and_missing_files(tmp_path: Path) -> None:
    with pytest.raises(NormativeError, match=r"n.yaml, line 2: not valid YAML \(mapping values"):
        parse_normative("name: x\n  bands: 1\n", "n.yaml")
    with pytest.raises(NormativeError, match="a normative file is a mapping"):
        parse_normative("- 1\n", "n.yaml")
    missing = tmp_path / "none.yaml"
    with pytest.raises(NormativeError, match=f"{missing}: normative file not found"):
        load_normative(missing)
    path = tmp_path / "good.yaml"
    path.write_text(GOOD)
    assert load_normative(path).path == str(path)
    # a shipped set is named, not located in the installation (the app's reports gave the
    # server's folder)
    from gaitscope.report._normative import DEFAULT_NORMATIVE

    shipped = load_normative(DEFAULT_NORMATIVE.parent / "uniss_unige_elderly.yaml")
    assert shipped.path == "uniss_unige_elderly.yaml (shipped with GaitScope)"


def test_a_band_in_another_unit_than_the_gait_layers_is_refused(walk: Session) -> None:
    norms = parse_normative(GOOD.replace("steps/min", "steps/s"), "norms.yaml")
    with pytest.raises(NormativeError, match=r"bands.0 \(cadence, mean\): unit 'steps/s' "
                       r"differs from the gait layer's 'steps/min'"):  # fmt: skip
        build(walk.gait, walk.processed, normative=norms)


def test_patient_files(tmp_path: Path) -> None:
    path = tmp_path / "p.yaml"
    path.write_text("id: P-1\nname: A B\nbirth_date: 1950-06-01\nsession_date: 2026-05-31\n")
    p = load_patient(path)
    assert p.id == "P-1" and p.age_years() == 75  # one day before the 76th birthday
    with pytest.raises(PatientError, match=f"{tmp_path / 'none.yaml'}: patient file not found"):
        load_patient(tmp_path / "none.yaml")
    path.write_text("id: P-1\nsex: f\nweight: 70\n")
    with pytest.raises(PatientError) as err:
        load_patient(path)
    assert "line 2, sex: Input should be 'female', 'male' or 'other'" in str(err.value)
    assert "line 3, weight: Extra inputs are not permitted" in str(err.value)
    path.write_text("session_date: 30.11.2026\n")
    with pytest.raises(PatientError, match="line 1, session_date: Input should be a valid date"):
        load_patient(path)


def test_a_patient_born_after_the_session_or_of_two_ages_is_refused(tmp_path: Path) -> None:
    """A birth date after the session gave "Age -4 y" in the report; an age that contradicts
    the dates was taken silently over them. Each names the line and field."""
    path = tmp_path / "p.yaml"
    path.write_text("birth_date: 2030-01-01\nsession_date: 2026-11-30\n")
    with pytest.raises(PatientError) as err:
        load_patient(path)
    assert "line 2, session_date: Value error, the session (2026-11-30) is before the birth " \
        "date (2030-01-01)" in str(err.value)  # fmt: skip
    path.write_text("age: 75\nbirth_date: 1990-01-01\nsession_date: 2026-11-30\n")
    with pytest.raises(PatientError) as err:
        load_patient(path)
    assert "session_date: Value error, the age given (75 y) is not the 36 y from birth_date to " \
        "session_date" in str(err.value)  # fmt: skip
    path.write_text("age: 36.5\nbirth_date: 1990-01-01\nsession_date: 2026-11-30\n")
    assert load_patient(path).age_years() == 36.5  # within a year of the dates: kept

"""The report model: its numbers are the gait layer's (checked against values computed here
from the stride table and the file), flags and findings follow the bands, anonymisation."""

from __future__ import annotations

import hashlib
import re
from datetime import date, datetime, timedelta

import numpy as np
import pytest

from gaitscope.report import PatientInfo, build, parse_normative
from tests.report.conftest import SLOW_SPEED_M_S, Session


def _measured(session: Session, column: str, side: str) -> np.ndarray:
    """Straight-walking measured strides of one side (or both) — the summary's rule."""
    t = session.gait.strides
    use = ~t["excluded"] & ~t["turning"] & np.isfinite(t[column])
    if side != "both":
        use &= t["side"] == side
    return np.asarray(t[column][use], dtype=float)


@pytest.mark.parametrize("parameter", ["stride_time", "cadence", "stride_length", "knee_rom"])
def test_summary_numbers_are_the_stride_tables(walk: Session, parameter: str) -> None:
    model = build(walk.gait, walk.processed)
    row = model.row(parameter)
    for side in ("left", "right", "both"):
        x = _measured(walk, parameter, side)
        got = getattr(row, side)
        assert got.n == x.shape[0] > 10
        assert got.mean == pytest.approx(np.mean(x), rel=1e-12)
        assert got.sd == pytest.approx(np.std(x, ddof=1), rel=1e-12)
        assert got.cv_pct == pytest.approx(100 * np.std(x, ddof=1) / abs(np.mean(x)), rel=1e-12)
        assert got.median == pytest.approx(np.median(x), rel=1e-12)
    r, le = (
        np.mean(_measured(walk, parameter, "right")),
        np.mean(_measured(walk, parameter, "left")),
    )
    si = 100 * (r - le) / (0.5 * (abs(r) + abs(le)))
    assert row.symmetry_index_pct == pytest.approx(si, rel=1e-9)
    assert row.symmetry_ratio == pytest.approx(r / le, rel=1e-12)
    assert row.unit == walk.gait.parameters[parameter].unit


def test_every_summary_row_equals_gait_results(walk: Session) -> None:
    model = build(walk.gait, walk.processed)
    assert {r.parameter for r in model.summary} <= set(walk.gait.parameters)
    for r in model.summary:
        for side in ("left", "right", "both"):
            expected = walk.gait.mean(r.parameter, side)
            got = getattr(r, side).mean
            assert (got is None and np.isnan(expected)) or got == expected
    overall = {o.name: o.value for o in model.overall}
    for row in walk.gait.overall.rows():
        assert overall[row["name"]] == row["value"]
    assert [r.parameter for r in model.summary if r.core][:4] == [
        "cadence", "gait_speed", "stride_length", "stride_time",
    ]  # fmt: skip


def test_curves_turns_bouts_are_the_gait_layers(walk: Session) -> None:
    model = build(walk.gait, walk.processed)
    knee = next(c for c in model.curves if c.id == "right/knee_flexion")
    cycle = walk.gait.cycles["right/knee_flexion"]
    # the band is over the straight-walking strides, as the summary (the stride table's rule)
    straight = ~np.asarray(walk.gait.strides["turning"], dtype=bool)[cycle.stride]
    assert 0 < straight.sum() < straight.shape[0]  # the walk turns: some strides are left out
    values = cycle.values[straight]
    assert cycle.values.shape[0] == straight.shape[0]  # every stride's curve is kept
    assert knee.n_strides == values.shape[0] and len(knee.mean) == 101
    np.testing.assert_allclose(np.array(knee.mean, float), values.mean(axis=0), rtol=1e-12)
    np.testing.assert_allclose(np.array(knee.sd, float), values.std(axis=0, ddof=1), rtol=1e-9)
    assert knee.unit == "deg"
    assert len(model.turns) == len(walk.gait.turns) == 3  # the 50 s walk turns three times
    assert [t.angle_deg for t in model.turns] == list(walk.gait.turns["angle_deg"])
    assert sum(b.n_strides for b in model.bouts) == int(np.sum(walk.gait.bouts["n_strides"]))
    series = {s.side: s for s in model.strides}
    t = walk.gait.strides
    assert series["left"].time_s == list(t["ic_s"][t["side"] == "left"])


def test_header_names_the_file_its_hash_device_and_duration(walk: Session, patient) -> None:
    model = build(walk.gait, walk.processed, patient=patient)
    h = model.header
    assert walk.path is not None
    assert h.sha256 == hashlib.sha256(walk.path.read_bytes()).hexdigest()
    assert h.file_name == walk.path.name and h.device_id == "gaitwatch"
    assert h.duration_s == pytest.approx(50.0, abs=0.01)
    assert h.patient.name == "Jane Doe" and not h.anonymised
    assert h.patient.age_years() == 75  # 2 March 1951 to 30 November 2026
    assert model.methods.command == f"gaitscope report {walk.path.name} -o report.pdf"
    assert model.methods.calibration_set == "gaitwatch-lab-2014"
    assert model.methods.orientation["right_shank"]["kf"]["alpha"] == 1000.0
    assert model.methods.sources == walk.gait.sources


def test_anonymise_drops_names_and_shifts_every_date_alike(walk: Session, patient) -> None:
    model = build(walk.gait, walk.processed, patient=patient, anonymise=True, shift_days=100)
    p = model.header.patient
    assert model.header.anonymised and p.name is None and p.clinician is None
    assert p.id == "P-017" and p.condition == "OFF medication"
    assert p.session_date == date(2026, 11, 30) - timedelta(days=100)
    assert p.birth_date == date(1951, 3, 2) - timedelta(days=100)
    assert p.age_years() == 75
    start = walk.processed.recording.start_time
    assert start is not None and model.header.start_time is not None
    shifted = datetime.fromisoformat(model.header.start_time)
    assert start - shifted == timedelta(days=100)
    random = build(walk.gait, walk.processed, patient=patient, anonymise=True)
    shifted_by = date(2026, 11, 30) - random.header.patient.session_date  # type: ignore[operator]
    assert 1 <= shifted_by.days <= 3650 and random.header.patient.name is None


NORMS = """
name: test norms
sources:
  lab: Our lab, 2026.
bands:
  - parameter: cadence
    unit: steps/min
    mean: 130
    sd: 5
    source: lab
  - parameter: stride_time
    statistic: cv_pct
    unit: "%"
    high: 0.5
    source: lab
  - parameter: gait_speed
    unit: m/s
    low: 0.5
    age: [18, 40]
    source: lab
  - parameter: swing_time
    statistic: symmetry_ratio
    unit: ""
    low: 0.999
    high: 1.001
    source: lab
"""


def test_flags_and_findings_follow_the_bands(walk: Session, patient) -> None:
    norms = parse_normative(NORMS, "norms.yaml")
    model = build(walk.gait, walk.processed, patient=patient, normative=norms)
    cadence = model.row("cadence")
    assert cadence.band is not None and cadence.band.low == 120 and cadence.band.high == 140
    both = cadence.both.mean
    assert both is not None and both < 120  # the simulated walker: about 105 steps/min
    assert cadence.left.flag == cadence.right.flag == cadence.both.flag == "low"
    assert f"Cadence {both:.1f} steps/min (both sides) is below the band 120–140" in " ".join(
        model.findings
    )
    stride = model.row("stride_time")
    assert stride.both.cv_pct is not None and stride.both.cv_pct > 0.5
    assert stride.both.cv_flag == "high" and stride.band is None
    assert any(f.startswith("Stride time variability (CV") for f in model.findings)
    swing = model.row("swing_time")
    ratio = swing.symmetry_ratio
    assert ratio is not None and (ratio < 0.999 or ratio > 1.001)
    assert swing.symmetry_flag is not None
    # the patient is 75: the 18-40 band is not applied, and the report says why
    speed = model.row("gait_speed")
    assert speed.band is None and speed.both.flag is None
    assert any("age (75 y) is outside it" in n for n in model.normative.not_applied)
    assert model.normative.citations == {"lab": "Our lab, 2026."}


def test_bands_with_an_age_need_the_patients_age(walk: Session) -> None:
    model = build(walk.gait, walk.processed, patient=PatientInfo(id="X"))
    assert model.row("gait_speed").band is None  # Perry's 20-80 y and Cesari's 70-79 y
    assert "gait_speed (mean), age 70–79 y [cesari2005]: the patient's age is not known" in (
        model.normative.not_applied
    )
    stance = model.row("stance_pct").band  # no stratum: applies to everyone, a reference
    assert stance is not None and stance.reference_only and stance.mean == 60
    assert model.row("stance_pct").both.flag is None


def test_default_bands_flag_the_slow_simulated_walker(slow_walk: Session, patient) -> None:
    older = patient.model_copy(update={"birth_date": date(1950, 1, 1)})  # 76: Cesari's 70-79
    model = build(slow_walk.gait, slow_walk.processed, patient=older)
    speed = model.row("gait_speed")
    assert speed.band is not None and speed.band.low == 1.0 and speed.band.source == "cesari2005"
    mean = speed.both.mean
    # the walker was simulated at 0.6 m/s (straight strides; stride length within a few %)
    assert mean == pytest.approx(SLOW_SPEED_M_S, rel=0.05) and speed.both.flag == "low"
    assert model.findings[0].startswith(f"Gait speed {mean:.2f} m/s (both sides) is below")


def test_default_bands_do_not_flag_the_normal_simulated_walker(walk: Session, patient) -> None:
    """The default simulated walker walks at 1.1 m/s, above Cesari's 1.0 m/s for 70-79 y: no
    flag (with the hanging legs the shank stride length was 29 % short, 0.79 m/s, "low")."""
    older = patient.model_copy(update={"birth_date": date(1950, 1, 1)})
    model = build(walk.gait, walk.processed, patient=older)
    speed = model.row("gait_speed")
    assert speed.band is not None and speed.band.source == "cesari2005"
    assert speed.both.mean == pytest.approx(1.1, rel=0.05) and speed.both.flag is None
    assert not any(f.startswith("Gait speed") for f in model.findings)


@pytest.mark.parametrize("age", [70.0, 79.5, 79.99])
def test_an_age_in_years_and_months_is_within_its_whole_year_band(walk: Session, age) -> None:
    """Cesari's band is for 70–79 y: at 79.5 y (79 whole years, as its birth date gives) the
    patient is in it; the fractional age had been compared with 79 and left the band out."""
    model = build(walk.gait, walk.processed, patient=PatientInfo(id="X", age=age))
    speed = model.row("gait_speed")
    assert speed.band is not None and speed.band.source == "cesari2005"
    assert not any("cesari2005" in n for n in model.normative.not_applied)


@pytest.mark.parametrize("age", [69.9, 80.0])
def test_an_age_outside_the_band_years_is_outside(walk: Session, age) -> None:
    model = build(walk.gait, walk.processed, patient=PatientInfo(id="X", age=age))
    assert any(
        f"age 70–79 y [cesari2005]: the patient's age ({age:g} y) is outside it" in n
        for n in model.normative.not_applied
    )


def test_a_recording_without_gait_says_so(standing: Session) -> None:
    model = build(standing.gait, standing.processed)
    assert not model.has_gait and model.summary == [] and model.curves == []
    (finding,) = model.findings
    assert finding.startswith("No walking was found in this recording (")
    assert "no walking bout of at least 3 strides found" in finding
    assert finding.endswith("no gait parameters.")
    assert model.quality.n_strides == 0


CURVES = """
name: curve norms
sources:
  lab: Our lab, 2026.
curves:
  - curve: knee_flexion
    unit: deg
    mean: [0, 60, 0]
    sd: [5, 5, 5]
    source: lab
  - curve: thigh_pitch
    unit: deg
    mean: [0, 0]
    sd: [1, 1]
    age: [20, 30]
    source: lab
"""


def test_curve_bands_are_drawn_behind_matching_curves(walk: Session, patient) -> None:
    from gaitscope.report._plots import curve_plots

    model = build(walk.gait, walk.processed, patient=patient,
                  normative=parse_normative(CURVES, "curves.yaml"))  # fmt: skip
    knee = [c for c in model.curves if c.name == "knee_flexion"]
    assert len(knee) == 2
    for c in knee:
        assert c.band is not None and len(c.band.low) == 101
        assert c.band.low[50] == pytest.approx(55.0) and c.band.high[50] == pytest.approx(65.0)
        assert c.band.low[25] == pytest.approx(25.0)  # halfway from 0 to 60, minus one SD
    assert all(c.band is None for c in model.curves if c.name == "thigh_pitch")
    assert model.normative.applied == ["knee_flexion (curve): mean ± 1 SD, all adults [lab]"]
    assert model.normative.not_applied == [
        "thigh_pitch (curve), age 20–30 y [lab]: the patient's age (75 y) is outside it"
    ]
    plot = next(p for p in curve_plots(model) if p.id == "curve_knee_flexion")
    assert "Grey: the normative band (all adults; lab)." in plot.caption


def test_format_never_shows_an_exponent_for_large_values() -> None:
    from gaitscope.report._format import sig

    assert sig(121.7, 2) == "122" and sig(1234.6) == "1235" and sig(0.0123) == "0.0123"
    assert sig(105.2) == "105" and sig(2.345, 2) == "2.3"


def test_freezing_episodes_are_stated_as_possible_with_what_else_raises_them() -> None:
    """The freeze index also rises at turns and in shuffling walkers who do not freeze (four
    "episodes" of a post-stroke walker at its turns and start, UNISS S022): the finding counts
    the episodes as possible ones and says to confirm them."""
    from gaitscope import gait, process
    from gaitscope.simulate import simulate

    sim = simulate("gaitwatch", 60.0, seed=2, preset="parkinson")
    processed = process(sim.recording())
    result = gait.analyse(processed)
    n = sum(1 for e in result.episodes.rows() if e["kind"] == "freezing")
    assert n >= 1
    found = [f for f in build(result, processed).findings if "freezing" in f]
    assert len(found) == 1
    words = "episode" if n == 1 else "episodes"
    assert found[0].startswith(f"{n} possible freezing-of-gait {words}, ")
    assert "turns and shuffling also raise: confirm on video or by examination" in found[0]
    assert "(from the legs' trembling frequency" in found[0]  # (the shanks were among them)


def _norms_near(walk: Session) -> str:
    """Bands set just beyond the simulated walk's own values: a cadence band starting 0.004
    steps/min above its mean (flagged low, and "x.x" would read as the limit) and a band on
    the swing time's signed symmetry index that excludes its SI."""
    both = next(
        r for r in walk.gait.summary.rows() if r["parameter"] == "cadence" and r["side"] == "both"
    )
    return f"""
name: near
sources:
  lab: Our lab, 2026.
bands:
  - parameter: cadence
    unit: steps/min
    low: {both["mean"] + 0.004!r}
    source: lab
  - parameter: swing_time
    statistic: symmetry_index_pct
    unit: "%"
    low: -0.0001
    high: 0.0001
    source: lab
"""


def test_a_flagged_value_never_reads_as_its_printed_limit(walk: Session) -> None:
    """S022's trunk roll sway read "1.07 ▼" beside the band "1.07–4.04": the limit was
    written to 3 significant digits, the value with just enough decimals for the exact one."""
    from gaitscope.report._view import view

    norms = parse_normative(_norms_near(walk), "near.yaml")
    model = build(walk.gait, walk.processed, normative=norms)
    cadence = model.row("cadence")
    assert cadence.both.flag == "low" and cadence.band is not None
    (row,) = [r for r in view(model)["summary_core"] if r["label"] == cadence.label]
    shown = float(row["cells"][2]["text"].split(" ")[0])
    limit = float(row["band"].split("≥ ")[1].split(" ")[0])
    assert shown < limit  # as printed, the value is below the limit it is flagged below
    sentence = next(f for f in model.findings if f.startswith("Cadence"))
    value = re.search(r"([\d.]+) steps/min (?:\(both sides\) is )?below", sentence)
    printed = re.search(r"the band ≥ ([\d.]+) steps/min", sentence)
    assert value is not None and printed is not None, sentence
    assert float(value[1]) < float(printed[1])


def test_a_band_on_the_symmetry_index_is_said_as_one(walk: Session) -> None:
    """A lab's band on the signed SI was labelled "R/L" and its finding quoted the ratio."""
    from gaitscope.report._view import view

    norms = parse_normative(_norms_near(walk), "near.yaml")
    model = build(walk.gait, walk.processed, normative=norms)
    swing = model.row("swing_time")
    assert swing.symmetry_flag is not None
    sentence = next(f for f in model.findings if f.startswith(f"{swing.label} is asymmetric"))
    assert sentence.startswith(f"{swing.label} is asymmetric: symmetry index ")
    assert "(right/left ratio " in sentence
    rows = view(model)["summary_core"] + view(model)["summary_other"]
    (row,) = [r for r in rows if r["label"] == swing.label]
    assert row["band"].startswith("SI ") and "R/L" not in row["band"]

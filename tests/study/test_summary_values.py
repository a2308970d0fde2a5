"""What the summary's value columns are, and why a recording lacks one: the statistic a
column holds, the labels of parameters the value catalogue does not name (carried by the
records into the table), and the recording's own warning naming a missing value."""

from __future__ import annotations

import math

from gaitscope.study import missing_value_reasons, value_statistic
from gaitscope.study._summary import summary_table

FOOT_NOTE = (
    "Left Foot: sampled at 20 Hz, below the 100 Hz the foot trajectory needs, so its stride "
    "length, gait speed, foot clearance and turning angle are not reported"
)
LABELS = {
    "stride_length_mean": "Stride length",
    "stride_length_cv_pct": "Stride length CV",
    "gait_speed_m_s": "Gait speed",
    "stride_time_mean": "Stride time",
    "distance_m": "Distance walked",
    "stance_pct_mean": "Stance",
    "stride_length_n": "Stride length: strides",
}


def test_a_missing_value_is_explained_by_the_warning_that_names_it() -> None:
    values = {
        "stride_length_mean": None,
        "stride_length_cv_pct": math.nan,
        "gait_speed_m_s": math.nan,
        "stride_time_mean": 1.1,  # has a value: nothing to explain
        "distance_m": None,  # no warning names it
        "stance_pct_mean": None,  # "mid-stances" is not the word "stance"
        "stride_length_n": 0.0,
    }
    warnings = ["the foot pitch from mid-stances to mid-stances", FOOT_NOTE]
    assert missing_value_reasons(values, LABELS, warnings) == {
        "stride_length_mean": FOOT_NOTE,
        "stride_length_cv_pct": FOOT_NOTE,
        "gait_speed_m_s": FOOT_NOTE,
    }
    assert missing_value_reasons(values, LABELS, []) == {}


def test_the_warning_saying_a_value_is_absent_comes_before_one_merely_naming_it() -> None:
    mention = "Right Shank: 2 strides beyond the walker's stride length limit are flagged"
    absent = "Right Shank: 5 turning strides have no stride length (not measured in a turn)"
    values = {"stride_length_mean": None}
    assert missing_value_reasons(values, LABELS, [mention, absent]) == {
        "stride_length_mean": absent
    }
    # with only a mention, the mention is still the best the recording says
    assert missing_value_reasons(values, LABELS, [mention]) == {"stride_length_mean": mention}


def test_the_statistic_a_column_holds() -> None:
    assert [
        value_statistic(n)
        for n in ("gait_speed_m_s", "n_strides", "duration_s", "stride_length_mean",
                  "stride_time_n", "peak_heel_cv_pct", "cadence_si_pct", "knee_rom_median")
    ] == ["value", "value", "value", "mean", "n", "cv_pct", "si_pct", "median"]  # fmt: skip


def test_labels_a_record_carries_reach_the_table_s_field_metadata() -> None:
    labelled = {
        "columns": ["side", "status", "error", "duration_s", "peak_heel_mean", "peak_heel_cv_pct"],
        "units": ["", "", "", "s", "counts", "%"],
        "labels": {"peak_heel": "Peak load, heel"},
        "rows": [["both", "done", "", 10.0, 512.0, 7.5]],
    }
    plain = {**labelled, "rows": [["both", "done", "", 12.0, 500.0, 8.0]]}
    del plain["labels"]
    table = summary_table([({"recording": "a"}, labelled), ({"recording": "b"}, plain)])
    meta = {f.name: dict(f.metadata or {}) for f in table.schema}
    assert meta["peak_heel_mean"] == {b"unit": b"counts", b"label": b"Peak load, heel"}
    assert meta["peak_heel_cv_pct"] == {b"unit": b"%", b"label": b"Peak load, heel CV"}
    assert meta["duration_s"] == {b"unit": b"s"}  # the catalogue's: no label carried

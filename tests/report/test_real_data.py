"""The real ECnsole recording gw02.csv ($GAITSCOPE_DATA): its report's numbers are the gait
layer's and the PDF carries them."""

from __future__ import annotations

import io
from pathlib import Path

import numpy as np
import pypdf
import pytest

import gaitscope
from gaitscope.gait import analyse
from gaitscope.report import build, render_html, render_pdf
from tests.conftest import require

pytestmark = pytest.mark.realdata


def test_gw02_report(data_dir: Path) -> None:
    path = require(data_dir / "ecnsole" / "gw02.csv")
    processed = gaitscope.process(gaitscope.read(path))
    gait = analyse(processed)
    model = build(gait, processed)
    assert model.has_gait and model.header.device_id == "ecnsole"
    for row in model.summary:
        for side in ("left", "right", "both"):
            got, expected = getattr(row, side).mean, gait.mean(row.parameter, side)
            assert got == expected or (got is None and expected != expected)
    kinds = {i.kind for i in model.quality.items}
    assert {"gap", "counter_wrap"} <= kinds  # the file's dropped samples and counter wrap
    assert {m.unit for m in model.quality.magnetic} == {"left_foot", "right_foot"}
    assert any(c.name.startswith("pressure_") for c in model.curves)
    text = " ".join(p.extract_text() for p in pypdf.PdfReader(io.BytesIO(render_pdf(model))).pages)
    cadence = model.row("cadence").both
    assert f"{cadence.mean:.3g} ± {cadence.sd:.2g}" in text and "gw02.csv" in text
    assert "gap" in render_html(model)


def test_turning_strides_counted_are_the_measured_ones(data_dir: Path) -> None:
    """insoles_subj11_01: of the strides flagged turning some are also excluded (not
    measured); the report's "N turning strides are measured but left out" counts the others."""
    path = require(data_dir / "ecnsole" / "insoles_subj11_01.csv")
    processed = gaitscope.process(gaitscope.read(path))
    gait = analyse(processed)
    strides = gait.strides
    turning = [bool(t) for t in strides["turning"]]
    excluded = [bool(x) for x in strides["excluded"]]
    measured_turning = sum(t and not x for t, x in zip(turning, excluded, strict=True))
    assert sum(t and x for t, x in zip(turning, excluded, strict=True)) > 0  # the case exists
    model = build(gait, processed)
    assert model.quality.n_turning == measured_turning
    assert f"{measured_turning} turning strides are measured" in render_html(model)


def test_a_dead_sensor_is_said_once_in_the_data_quality_section(data_dir: Path) -> None:
    """insoles_subj11_01's six dead sensors (both feet's acc, gyr, mag): each is a row of the
    quality table, and neither the processing's lines nor the gait analysis's restate it; each
    algorithm not run is said once (the report said each dead sensor four times)."""
    path = require(data_dir / "ecnsole" / "insoles_subj11_01.csv")
    processed = gaitscope.process(gaitscope.read(path))
    q = build(analyse(processed), processed).quality
    lines = [i.message for i in q.items] + q.signal_warnings + q.gait_warnings
    # the feet by their labels (ecnsole.yaml), the sensors in words
    for foot in ("Left Foot", "Right Foot"):
        for sensor in ("accelerometer", "gyroscope", "magnetometer"):
            said = [m for m in lines if f"{foot} {sensor}" in m]
            assert len(said) == 1, said
        for algorithm in ("Acc", "Gyro", "KF", "EKF"):
            said = [m for m in lines if m.startswith(f"{foot}: {algorithm} not run")]
            assert len(said) == 1, said
    assert len(lines) == len(set(lines))


def test_the_magnetometer_trace_covers_the_whole_recording(data_dir: Path) -> None:
    """gw02.csv (80.4 s, 1,607 samples at 20 Hz, drawn as 600 points): the field's traces
    stopped at 60.4 s, the first 1,200 samples, while the caption counted disturbances over
    all of it. Now the last point is the mean of the recording's last samples."""
    from gaitscope.report._quality import magnetic_trace

    path = require(data_dir / "ecnsole" / "gw02.csv")
    processed = gaitscope.process(gaitscope.read(path))
    time = processed.recording.time
    trace = magnetic_trace(processed, "right_foot")
    assert trace is not None and len(trace.time_s) == 600
    n = time.shape[0]
    last = time[(599 * n) // 600 :]  # the last block: the samples after 599/600 of them
    assert trace.time_s[-1] == pytest.approx(float(np.mean(last)), abs=1e-4)
    assert trace.time_s[-1] > time[-1] - 0.2
    assert trace.time_s[0] == pytest.approx(float(np.mean(time[: n // 600])), abs=1e-4)

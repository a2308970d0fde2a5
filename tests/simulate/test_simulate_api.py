"""The public entry point: determinism, parameter checking, the CLI."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

import gaitscope
from gaitscope.cli import run
from gaitscope.exceptions import GaitScopeError, ParameterError
from gaitscope.params import ParamSpec
from gaitscope.simulate import SIMULATION_PARAMS, GroundTruth, simulate
from tests.cli.runner import invoke


def test_same_seed_same_recording_other_seed_other_recording() -> None:
    a = simulate("gaitwatch", 12.0, seed=21, stand_start_s=2.0, stand_end_s=1.0)
    b = simulate("gaitwatch", 12.0, seed=21, stand_start_s=2.0, stand_end_s=1.0)
    c = simulate("gaitwatch", 12.0, seed=22, stand_start_s=2.0, stand_end_s=1.0)
    assert a.table is not None and b.table is not None and c.table is not None
    assert np.array_equal(a.table, b.table)
    assert a.truth.mag_spikes == b.truth.mag_spikes and a.truth.events == b.truth.events
    for unit in a.truth.angles:
        assert np.array_equal(a.truth.angles[unit]["pitch"], b.truth.angles[unit]["pitch"])
    assert not np.array_equal(a.table, c.table)
    assert a.truth.event_times != c.truth.event_times  # the gait rhythm varies with the seed


def test_sensor_options_do_not_reshuffle_the_motion() -> None:
    a = simulate("gaitwatch", 12.0, seed=5, stand_start_s=2.0, stand_end_s=1.0)
    b = simulate(
        "gaitwatch",
        12.0,
        seed=5,
        stand_start_s=2.0,
        stand_end_s=1.0,
        noise_scale=3.0,
        mag_spikes_per_min=30.0,
    )
    assert a.truth.event_times == b.truth.event_times
    assert np.array_equal(a.truth.signals["trunk"]["acc"], b.truth.signals["trunk"]["acc"])
    assert not np.array_equal(a.table, b.table)  # type: ignore[arg-type]


def test_every_parameter_is_declared_once() -> None:
    names = [s.name for s in SIMULATION_PARAMS]
    assert len(names) == len(set(names))
    assert all(isinstance(s, ParamSpec) and s.help for s in SIMULATION_PARAMS)


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        ({"cadence_spm": 500.0}, "'cadence_spm'"),
        ({"duration_s": 6.0}, "'duration_s' is 6 s"),
        ({"wobble": 1.0}, "unknown parameter wobble"),
        ({"fs_hz": 120.0}, "GaitWatch records at 50, 100, 200, 400 Hz"),
        ({"dropped_gaps": 2}, "apply to CSV devices only"),
        ({"randomize_calibration": True, "calibration": "gaitwatch-lab-2014"}, "not both"),
    ],
)
def test_bad_parameters_name_what_is_wrong(kwargs: dict, message: str) -> None:
    with pytest.raises(GaitScopeError, match=message.replace("(", r"\(").replace(")", r"\)")):
        simulate("gaitwatch", **kwargs)


def test_insole_rates_must_give_whole_millisecond_steps() -> None:
    with pytest.raises(ParameterError, match="whole number of them"):
        simulate("ecnsole", 20.0, fs_hz=30.0)
    sim = simulate("ecnsole", 20.0, fs_hz=25.0, stand_start_s=2.0, stand_end_s=1.0)
    assert np.allclose(sim.recording().time, sim.truth.time) and sim.recording().fs == 25.0


def test_units_without_a_model_are_refused() -> None:
    with pytest.raises(ParameterError, match="no model for segment 'rig'"):
        simulate("wagyromag", 20.0)


def test_other_sampling_rates(tmp_path: Path) -> None:
    sim = simulate("gaitwatch", 10.0, seed=1, fs_hz=100.0, stand_start_s=1.0, stand_end_s=1.0)
    assert sim.n_samples == 1000 and sim.header is not None and sim.header.samp_freq == 100
    rec = sim.recording()
    assert rec.fs == 100.0 and rec.n_samples == 1000


def test_cli_writes_a_recording_and_its_truth(tmp_path: Path) -> None:
    out = tmp_path / "demo" / "GaitWatch_demo.mat"
    result = invoke(
        "simulate", "--device", "gaitwatch", "--duration", "20", "--seed", "1", "--out", out
    )
    assert result.exit_code == 0, result.stderr
    assert f"wrote {out}" in result.stdout.splitlines()
    rec = gaitscope.read(out)
    truth = GroundTruth.load(out)
    assert rec.n_samples == truth.n_samples == 4000
    assert truth.parameters["seed"] == 1


def test_pauses_that_do_not_fit_are_said(tmp_path: Path) -> None:
    """Two 10-s pauses on a 10-m walkway (straights of ~9 s at 1.1 m/s) cannot be placed: the
    truth has none, and the command says so instead of printing its strides as if they had
    been; the Parkinsonian preset's pause and two freezes fit (120 s)."""
    out = tmp_path / "p.mat"
    result = invoke("simulate", "--duration", "120", "--pauses", "2", "--pause-s", "10",
                    "--seed", "5", "--out", out)  # fmt: skip
    assert result.exit_code == 0, result.stderr
    truth = GroundTruth.load(out)
    assert not [a for a in truth.activities if a["kind"] == "pause"]
    said = " ".join(result.stderr.split())
    assert "warning: 2 of 2 pauses (10 s) were not placed: no straight of the walkway is long " \
        "enough (lengthen walkway_m, or shorten pause_s)" in said  # fmt: skip
    fits = simulate("gaitwatch", 120.0, seed=5, preset="parkinson").truth
    assert sorted(a["kind"] for a in fits.activities if a["kind"] in ("pause", "freeze")) == [
        "freeze", "freeze", "pause"]  # fmt: skip
    assert fits.unplaced_stops() is None


def test_cli_options(tmp_path: Path) -> None:
    out = tmp_path / "card.img"
    args = ["--duration", "15", "--out", str(out), "--cadence", "90", "--speed", "0.8"]
    args += ["--walkway", "6", "--randomize-calibration", "--set", "arm_swing_deg=5", "--no-truth"]
    code = run(["simulate", *args])
    assert code == 0
    assert not out.with_suffix(".truth.npz").exists()
    assert gaitscope.read(out).metadata.format == "gaitwatch-sd"
    csv = tmp_path / "insoles.csv"
    args = ["--device", "ecnsole", "--duration", "30", "--out", str(csv), "--with-calibration"]
    args += ["--set", "dropped_gaps=1", "--set", "dead_imu=left"]
    code = run(["simulate", *args])
    assert code == 0
    truth = GroundTruth.load(csv)
    assert truth.maneuvers and truth.file_edits["dead_imus"] == ["left_foot"]
    assert truth.parameters["with_calibration"] is True


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["--device", "nosuch"], "unknown device 'nosuch'"),
        (["--device", "ecnsole"], "format 'mat' does not suit it"),
        (["--duration", "3"], "'duration_s'"),
        (["--set", "oops"], "expected NAME=VALUE"),
        (["--set", "noise_scale=loud"], "'noise_scale'"),
        (["--format", "tiff"], "unknown format 'tiff'"),
    ],
)
def test_cli_user_errors_exit_2(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], args: list[str], message: str
) -> None:
    assert run(["simulate", "--out", str(tmp_path / "x.mat"), *args]) == 2
    err = capsys.readouterr().err
    assert message in err.replace("\n", "") and "Traceback" not in err


def test_cli_refuses_to_overwrite_without_force(tmp_path: Path) -> None:
    out = tmp_path / "x.mat"
    assert run(["simulate", "--duration", "10", "--out", str(out), "--set", "stand_start_s=1"]) == 0
    assert run(["simulate", "--duration", "10", "--out", str(out), "--set", "stand_start_s=1"]) == 2
    assert (
        run(
            [
                "simulate",
                "--duration",
                "10",
                "--out",
                str(out),
                "--set",
                "stand_start_s=1",
                "--force",
            ]
        )
        == 0
    )


def test_every_simulation_parameter_is_an_option(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    """The options are generated from SIMULATION_PARAMS (the short names --duration, --cadence,
    --speed, --walkway stay); a value given reaches the simulation."""
    import re

    from gaitscope.cli._param_options import option_name

    monkeypatch.setenv("COLUMNS", "200")
    assert run(["simulate", "--help"]) == 0
    shown = set(re.findall(r"--[a-z][a-z0-9-]*", capsys.readouterr().out))
    assert {option_name(s) for s in SIMULATION_PARAMS} <= shown
    assert {"--duration", "--cadence", "--speed", "--walkway", "--set"} <= shown
    out = tmp_path / "walk.mat"
    args = ["--out", str(out), "--duration", "10", "--stand-start-s", "1", "--pauses", "0"]
    assert run(["simulate", *args, "--turn-s", "3.5", "--set", "turn_s=2"]) == 0
    used = GroundTruth.load(out).parameters
    assert (used["duration_s"], used["stand_start_s"], used["turn_s"]) == (10.0, 1.0, 3.5)

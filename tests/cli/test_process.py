"""``gaitscope process`` and ``gaitscope signals``."""

from __future__ import annotations

import json
from pathlib import Path

import h5py
import numpy as np
import pyarrow.parquet as pq
import pytest
import scipy.io

import gaitscope
from gaitscope.cli import run
from gaitscope.pipeline import ResultCache, process
from gaitscope.simulate import simulate
from tests.cli.runner import invoke


@pytest.fixture(scope="module")
def walk(tmp_path_factory: pytest.TempPathFactory) -> Path:
    path = tmp_path_factory.mktemp("walk") / "walk.mat"
    simulate("gaitwatch", 12.0, seed=7).write(path)
    return path


def test_signals_json(walk: Path) -> None:
    result = invoke("signals", walk, "--json", "--units", "right_shank")
    assert result.exit_code == 0, result.stderr
    listed = json.loads(result.stdout)["signals"]
    by_id = {s["id"]: s for s in listed}
    assert by_id["right_shank/pitch/kf"] == {
        "id": "right_shank/pitch/kf", "name": "Pitch-KF-Right Shank", "group": "Orientation",
        "unit": "deg", "unit_id": "right_shank", "n_samples": 2400, "warnings": [],
    }  # fmt: skip
    assert {s["unit_id"] for s in listed} == {"right_shank"}


def test_process_to_every_data_format(tmp_path: Path, walk: Path) -> None:
    ids = "right_shank/pitch/kf,trunk/yaw/ekf,right_shank/acc/x/cal"
    expected = process(gaitscope.read(walk), cache=ResultCache())
    for suffix in (".csv", ".parquet", ".h5", ".mat"):
        out = tmp_path / f"walk{suffix}"
        assert run(["process", str(walk), "--signals", ids, "--out", str(out)]) == 0
        kf = expected.signal("right_shank/pitch/kf").values
        if suffix == ".parquet":
            table = pq.read_table(out)
            assert table.column_names == ["time", *ids.split(",")]
            assert table.schema.field("trunk/yaw/ekf").metadata[b"unit"] == b"deg"
            meta = json.loads(table.schema.metadata[b"gaitscope"])
            assert meta["processing"]["orientation"]["right_shank"]["kf"]["alpha"] == 1000
            np.testing.assert_allclose(table.column("right_shank/pitch/kf").to_numpy(), kf)
        elif suffix == ".mat":
            mat = scipy.io.loadmat(out, squeeze_me=True)
            np.testing.assert_allclose(mat["pitch_KF_right_shank"], kf)
            assert "a_X_right_shank_1_C" in mat and "yaw_EKF_center_trunk" in mat
        elif suffix == ".h5":
            with h5py.File(out) as f:
                np.testing.assert_allclose(f["right_shank/pitch/kf"][()], kf)
        else:
            data = np.loadtxt(out, delimiter=",", skiprows=1)
            np.testing.assert_allclose(data[:, 1], kf, rtol=1e-9, atol=1e-7)


def test_precision_option(tmp_path: Path, walk: Path) -> None:
    ids = "right_shank/pitch/kf,right_shank/acc/x/raw"
    for precision, dtype in ((None, np.float32), ("float64", np.float64)):
        out = tmp_path / f"{precision}.parquet"
        extra = ["--precision", precision] if precision else []
        assert run(["process", str(walk), "--signals", ids, "--out", str(out), *extra]) == 0
        table = pq.read_table(out)
        assert table.column("right_shank/pitch/kf").to_numpy().dtype == dtype
        assert table.column("right_shank/acc/x/raw").to_numpy().dtype == np.int16


def test_process_with_layout_figures_and_workspace(tmp_path: Path, walk: Path) -> None:
    layout = tmp_path / "layout.json"
    first = [["right_shank/pitch/kf", "right_shank/pitch/acc"], ["right_knee/flexion/kf"]]
    figures = [{"rows": 2, "cols": 1, "cells": first}, {"cells": [["trunk/yaw/ekf"]]}]
    layout.write_text(json.dumps({"figures": figures}))
    figs = tmp_path / "figs"
    ws = tmp_path / "ws.json"
    args = [
        "process",
        str(walk),
        "--layout",
        str(layout),
        "--figures",
        str(figs),
        "--workspace",
        str(ws),
    ]
    assert run(args) == 0
    assert sorted(p.name for p in figs.iterdir()) == ["figure_1.png", "figure_2.png"]
    saved = json.loads(ws.read_text())
    assert saved["layout"]["figures"][1]["cells"] == [["trunk/yaw/ekf"]]
    pdf = tmp_path / "all.pdf"
    assert (
        run(
            [
                "process",
                str(walk),
                "--layout",
                str(layout),
                "--figures",
                str(pdf),
                "--format",
                "pdf",
            ]
        )
        == 0
    )
    assert pdf.read_bytes().startswith(b"%PDF")


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["--signals", "right_shank/pitch/kfx"], "unknown signal id 'right_shank/pitch/kfx'"),
        (["--units", "nose"], "has no unit 'nose'"),
        (["--figures", "figs"], "--figures needs --layout"),
        (["--format", "bmp", "--out", "x.csv"], "unknown figure format 'bmp'"),
        (["--out", "x.xlsx"], "cannot tell the format"),
        (["--calibration", "/nonexistent/set"], "no calibration set"),
        (["--out", "x.parquet", "--precision", "half"], "unknown precision 'half'"),
    ],
)
def test_user_errors_exit_2(tmp_path: Path, walk: Path, args: list[str], message: str) -> None:
    args = [a if not a.startswith(("x.", "figs")) else str(tmp_path / a) for a in args]
    result = invoke("process", walk, *args)
    assert result.exit_code == 2, result.stdout
    assert message in result.stderr and result.stderr.count("\n") == 1
    assert result.stderr.startswith("error: ")  # the message alone: no progress-bar residue
    assert list(tmp_path.iterdir()) == []  # nothing written


def test_invalid_layout_and_config(tmp_path: Path, walk: Path) -> None:
    layout = tmp_path / "layout.json"
    layout.write_text(json.dumps({"figures": [{"rows": 1, "cells": [["nope/pitch/kf"]]}]}))
    out = tmp_path / "figs"
    result = invoke("process", walk, "--layout", layout, "--figures", out)
    assert result.exit_code == 2 and "nope/pitch/kf" in result.stderr
    assert not out.exists()
    config = tmp_path / "cfg.yaml"
    config.write_text("orientation:\n  right_shank: {kf: {alpha: -1}}\n")
    result = invoke("process", walk, "--config", config)
    assert result.exit_code == 2 and "'alpha'" in result.stderr
    assert "below the minimum" in result.stderr


def test_process_prints_each_signal_warning_once(tmp_path: Path, capsys) -> None:
    """Issue 11 A2: `gaitscope process` says what the signals' warnings say, each once."""
    path = tmp_path / "insoles.csv"
    simulate("ecnsole", 20.0, seed=2, dead_imu="left").write(path)
    assert run(["process", str(path)]) == 0
    err = capsys.readouterr().err
    # the units named by their labels, the sensors in words (not "right_foot gyr")
    nominal = "Right Foot gyroscope calibrated with the nominal calibration set 'ecnsole-default'"
    assert err.count(nominal) == 1
    assert "Left Foot: EKF not run: its accelerometer and gyroscope are dead" in err
    assert "dead channel: Left Foot gyroscope x/y/z: constant over the whole recording" in err
    messages = [line.split(" [")[0] for line in err.splitlines()]  # without the signal ids
    assert messages and not [m for m in messages if "_foot" in m]


def test_orientation_parameters_are_options(
    tmp_path: Path, walk: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """``--ALGORITHM.PARAMETER`` (generated from the registry's ParamSpecs) sets the parameter
    on every unit that runs the algorithm; the segments' other defaults stay."""
    from gaitscope.orientation import get_algorithm
    from gaitscope.workspace import Workspace

    ws = tmp_path / "ws.json"
    args = ["process", str(walk), "--units", "right_shank,trunk", "--workspace", str(ws)]
    assert run([*args, "--kf.alpha", "500"]) == 0
    used = Workspace.load(ws).config.orientation
    assert used["right_shank"]["kf"] == {
        "alpha": 500, "beta": 0.001, "yaw_alpha": 1000, "yaw_beta": 0.001,
    }  # fmt: skip
    assert (used["trunk"]["kf"]["alpha"], used["trunk"]["kf"]["beta"]) == (500, 0.01)
    assert used["trunk"]["ekf"] == get_algorithm("ekf").defaults_for("trunk")
    capsys.readouterr()
    assert run([*args, "--force", "--madgwick.beta", "0.1"]) == 2
    assert "Madgwick (madgwick), which no selected unit runs" in capsys.readouterr().err
    assert run([*args, "--force", "--kf.alpha", "-1"]) == 2
    err = capsys.readouterr().err.replace("\n", "")
    assert "--kf.alpha" in err and "below the minimum" in err

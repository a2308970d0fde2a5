"""``$GAITSCOPE_DATA`` in a calibration file's ``parameters_from``: a relative folder is
relative to the working directory (as in a shell), whether it comes from the environment or
is given as the data folder — never to the calibration file's own folder."""

from __future__ import annotations

from pathlib import Path

import pytest

from gaitscope.calibration.storage.files import expand_path


def test_a_relative_data_folder_given_is_taken_from_the_working_directory(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.chdir(tmp_path)
    base = tmp_path / "sets" / "lab"
    got = expand_path("$GAITSCOPE_DATA/rig/calib.mat", base, Path("data"), "imu.acc.yaml")
    assert got == tmp_path / "data" / "rig" / "calib.mat"


def test_a_relative_data_folder_in_the_environment_is_taken_from_the_working_directory(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.chdir(tmp_path)
    monkeypatch.setenv("GAITSCOPE_DATA", "../shared")
    got = expand_path("${GAITSCOPE_DATA}/calib.mat", tmp_path / "sets", None, "imu.acc.yaml")
    assert got.is_absolute() and got.resolve() == tmp_path.parent / "shared" / "calib.mat"


def test_a_path_without_a_variable_is_relative_to_the_calibration_file(tmp_path: Path) -> None:
    got = expand_path("calib.mat", tmp_path / "sets", None, "imu.acc.yaml")
    assert got == tmp_path / "sets" / "calib.mat"

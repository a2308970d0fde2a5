"""Migration of the lab's MATLAB parameter files.

The files are written here with scipy exactly as the lab's scripts saved them (variable
names and file names from its gwLibrary and calibration scripts).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import scipy.io

from gaitscope.calibration import (
    EllipsoidCalibration,
    GyroCalibration,
    TwoPointCalibration,
    import_lab_folder,
    load_set,
    read_lab_matlab,
)
from gaitscope.exceptions import CalibrationError


def _save(folder: Path, name: str, **variables: object) -> Path:
    path = folder / name
    scipy.io.savemat(path, variables)
    return path


def test_one_axis_accelerometer_files(tmp_path: Path) -> None:
    # the 2-axis script saved k_x/b_x and k_z/b_z in two files; acc1DCal read k/bias
    px = _save(
        tmp_path, "left_shank_X_accCalParams.mat", k_x=4.45e-4, b_x=-5.59, cal_date="03/02/14"
    )
    pz = _save(tmp_path, "left_shank_Z_accCalParams.mat", k=4.49e-4, bias=-5.36)
    x, z = read_lab_matlab(px), read_lab_matlab(pz)
    assert isinstance(x, TwoPointCalibration) and isinstance(z, TwoPointCalibration)
    assert (x.info.unit, x.info.sensor, x.axes) == ("left_shank", "acc", ("x",))
    assert x.info.created == "03/02/14"
    raw = np.array([10000.0, 15000.0])
    np.testing.assert_allclose(x.apply(raw), raw * 4.45e-4 - 5.59)  # the lab: (raw * k) + bias
    np.testing.assert_allclose(z.apply(raw), raw * 4.49e-4 - 5.36)


def test_gyroscope_file(tmp_path: Path) -> None:
    cal = read_lab_matlab(
        _save(tmp_path, "right_arm_X_gyroCalParams.mat", k_av=-6.02, bias=11543.0)
    )
    assert isinstance(cal, GyroCalibration) and cal.info.unit == "right_arm"
    np.testing.assert_allclose(cal.apply(np.array([11000.0])), (11000.0 - 11543.0) / -6.02)


def test_three_axis_files_with_case_variants(tmp_path: Path) -> None:
    alpha = np.array([[1750.0, 3.0, -2.0], [3.0, 1970.0, 1.0], [-2.0, 1.0, 1830.0]])
    beta = np.array([[14.84, 102.43, -42.04]])
    mag = read_lab_matlab(_save(tmp_path, "trunk_XYZ_magCalParams.mat", alpha_h=alpha, beta_h=beta))
    acc = read_lab_matlab(
        _save(
            tmp_path,
            "trunk_XYZ_accCalPArams.mat",
            Alpha_acc=np.diag([256.68, 262.74, 263.04]),
            Beta_acc=[-23.69, -6.95, 22.85],
        )
    )
    assert isinstance(mag, EllipsoidCalibration) and isinstance(acc, EllipsoidCalibration)
    raw = np.array([[500.0, -300.0, 800.0]])
    np.testing.assert_allclose(mag.apply(raw), (np.linalg.inv(alpha) @ (raw[0] - beta[0]))[None, :])
    assert (acc.info.unit, acc.info.sensor) == ("trunk", "acc")


def test_import_folder_merges_axes(tmp_path: Path) -> None:
    lab = tmp_path / "Calibration Parameters"
    (lab / "accelerometer").mkdir(parents=True)
    (lab / "gyroscope").mkdir()
    _save(lab / "accelerometer", "left_thigh_X_accCalParams.mat", k_x=4.58e-4, b_x=-5.76)
    _save(lab / "accelerometer", "left_thigh_Z_accCalParams.mat", k_z=4.74e-4, b_z=-5.70)
    _save(lab / "gyroscope", "left_thigh_Y_gyroCalParams.mat", k_av=-6.36, bias=11720.0)
    written = import_lab_folder(lab, tmp_path / "gw-lab")
    assert [p.name for p in written] == ["left_thigh.acc.yaml", "left_thigh.gyr.yaml"]
    acc = load_set(tmp_path / "gw-lab").get("left_thigh", "acc")
    assert acc.axes == ("x", "z")
    np.testing.assert_allclose(acc.k, [4.58e-4, 4.74e-4])  # type: ignore[attr-defined]
    with pytest.raises(CalibrationError, match="already exists"):
        import_lab_folder(lab, tmp_path / "gw-lab")
    assert len(import_lab_folder(lab, tmp_path / "gw-lab", force=True)) == 2


def test_unknown_files_are_named(tmp_path: Path) -> None:
    with pytest.raises(CalibrationError, match="not a lab calibration file"):
        read_lab_matlab(_save(tmp_path, "whatever.mat", x=1.0))
    with pytest.raises(CalibrationError, match="expected a variable k_av or"):
        read_lab_matlab(_save(tmp_path, "left_arm_X_gyroCalParams.mat", scale=1.0))

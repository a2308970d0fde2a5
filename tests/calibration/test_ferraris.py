"""Ferraris full-IMU calibration: simulated truth, imucal's published result, refusals."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from gaitscope.calibration import fit_ferraris
from gaitscope.exceptions import CalibrationError
from tests.calibration.synthetic import FS, ferraris_session
from tests.conftest import require

# true parameters (raw = K·R·x + b [+ K_ga·a for the gyroscope]): an ECnsole-like board
K_A = np.diag([256.0, 249.0, 262.0])  # counts per g
R_A = np.array([[1.0, 0.01, -0.005], [-0.008, 1.0, 0.012], [0.004, -0.01, 1.0]])
B_A = np.array([-12.0, 7.0, 20.0])
K_G = np.diag([14.375, 14.1, 14.6])  # counts per °/s
R_G = np.array([[1.0, -0.006, 0.009], [0.007, 1.0, -0.004], [-0.01, 0.005, 1.0]])
B_G = np.array([-40.0, -33.0, -85.0])
K_GA = np.array([[0.5, -0.2, 0.1], [0.0, 0.3, -0.4], [0.2, 0.0, 0.6]])  # counts per g


def _unit_rows(R: np.ndarray) -> np.ndarray:
    return R / np.linalg.norm(R, axis=1, keepdims=True)


def _simulate(
    noise: float = 0.0, seed: int = 0
) -> tuple[np.ndarray, np.ndarray, dict[str, tuple[int, int]]]:
    a, w, sections = ferraris_session()
    rng = np.random.default_rng(seed)
    # Ferraris' model has unit-norm rows in R; fold the row norms into K
    ra, rg = _unit_rows(R_A), _unit_rows(R_G)
    acc = a @ (K_A @ ra).T + B_A + rng.normal(0, noise, a.shape)
    gyr = w @ (K_G @ rg).T + B_G + a @ K_GA.T + rng.normal(0, noise, w.shape)
    return acc, gyr, sections


def _check(cal) -> None:  # type: ignore[no-untyped-def]
    ra, rg = _unit_rows(R_A), _unit_rows(R_G)
    np.testing.assert_allclose(np.diag(cal.acc.K), np.diag(K_A), rtol=1e-3)
    np.testing.assert_allclose(np.diag(cal.gyr.K), np.diag(K_G), rtol=1e-3)
    assert np.all(np.abs(cal.acc.b - B_A) / np.diag(K_A) < 2e-3)  # 0.1 % of the ±1 g range
    assert np.all(np.abs(cal.gyr.b - B_G) / np.diag(K_G) < 0.1)  # °/s
    assert np.degrees(np.abs(cal.acc.R - ra).max()) < 0.05
    assert np.degrees(np.abs(cal.gyr.R - rg).max()) < 0.05
    np.testing.assert_allclose(cal.gyr.K_ga, K_GA, atol=0.05)


def test_noise_free_session_is_recovered_with_detected_sections() -> None:
    acc, gyr, truth = _simulate()
    cal = fit_ferraris(acc, gyr, FS)
    _check(cal)
    for name in ("x_rot", "y_rot", "z_rot"):
        [(a, b)] = cal.sections[name]
        # the smoothing (0.2 s) may widen a turn by a few samples of rest at each end
        assert truth[name][0] - 15 <= a <= truth[name][0] + 5
        assert truth[name][1] - 5 <= b <= truth[name][1] + 15
    assert cal.quality.residual_rms is not None and cal.quality.residual_rms < 1e-3


def test_noisy_session_within_the_targets() -> None:
    acc, gyr, _ = _simulate(noise=1.0, seed=3)
    cal = fit_ferraris(acc, gyr, FS)
    _check(cal)
    calibrated_acc, calibrated_gyr = cal.apply(acc, gyr)
    assert calibrated_acc.shape == calibrated_gyr.shape == acc.shape


def test_missing_rotation_is_refused() -> None:
    acc, gyr, sections = _simulate()
    a, b = sections["z_rot"]
    acc, gyr = np.delete(acc, np.s_[a:b], axis=0), np.delete(gyr, np.s_[a:b], axis=0)
    with pytest.raises(CalibrationError, match="no rotation about the z axis"):
        fit_ferraris(acc, gyr, FS)


def test_missing_position_is_refused() -> None:
    acc, gyr, sections = _simulate()
    a, b = sections["y_a"]
    acc[a - 100 : b + 100] = acc[a - 101]  # never rested with y down: hold the previous sample
    gyr[a - 100 : b + 100] = gyr[a - 101]
    with pytest.raises(CalibrationError, match="y axis pointing down"):
        fit_ferraris(acc, gyr, FS)


def test_a_ferraris_result_is_saved_part_by_part(tmp_path: Path) -> None:
    from gaitscope.calibration import load_set, save_calibration

    acc, gyr, _ = _simulate(noise=1.0, seed=4)
    cal = fit_ferraris(acc, gyr, FS)
    with pytest.raises(CalibrationError, match=r"result\.acc, result\.gyr"):
        save_calibration(tmp_path / "s", "imu", "acc", cal, device="generic-csv")  # type: ignore[arg-type]
    save_calibration(tmp_path / "s", "imu", "acc", cal.acc, device="generic-csv")
    save_calibration(tmp_path / "s", "imu", "gyr", cal.gyr)
    s = load_set(tmp_path / "s")
    acc_cal, gyr_cal = s.get("imu", "acc"), s.get("imu", "gyr")
    a = acc_cal.apply(acc)
    np.testing.assert_allclose(gyr_cal.apply(gyr, acc=a), cal.apply(acc, gyr)[1], atol=1e-9)  # type: ignore[call-arg]


def test_mismatched_sensors_are_refused() -> None:
    with pytest.raises(CalibrationError, match="100 accelerometer samples but 90 gyroscope"):
        fit_ferraris(np.zeros((100, 3)), np.zeros((90, 3)), FS)


# -- imucal's published result -----------------------------------------------------------
IMUCAL_G = 9.81  # imucal's grav: its K_a is in counts per m/s² of 9.81 per g


def _imucal_session(
    data_dir: Path,
) -> tuple[np.ndarray, np.ndarray, np.ndarray, dict[str, tuple[int, int]], dict]:  # type: ignore[type-arg]
    pd = pytest.importorskip("pandas")
    folder = data_dir / "calibration" / "imucal"
    df = pd.read_csv(require(folder / "example_data" / "annotated_session.csv")).sort_values(
        "samples"
    )
    snapshot = json.loads(require(folder / "tests" / "snapshots" / "example_cal.json").read_text())
    parts = df["part"].to_numpy()
    sections = {}
    for name in ("x_p", "x_a", "y_p", "y_a", "z_p", "z_a", "x_rot", "y_rot", "z_rot"):
        idx = np.flatnonzero(parts == name)
        sections[name] = (int(idx[0]), int(idx[-1]) + 1)
    acc = df[["acc_x", "acc_y", "acc_z"]].to_numpy(float)
    gyr = df[["gyr_x", "gyr_y", "gyr_z"]].to_numpy(float)
    return acc, gyr, df["samples"].to_numpy() / 204.8, sections, snapshot


@pytest.mark.realdata
def test_reproduces_imucal_with_its_sections(data_dir: Path) -> None:
    acc, gyr, _, sections, snap = _imucal_session(data_dir)
    cal = fit_ferraris(
        acc,
        gyr,
        204.8,
        sections=sections,
        rotation_deg={k: -360.0 for k in ("x_rot", "y_rot", "z_rot")},
        params={"turn_rest_s": 0},  # imucal's method: one gyroscope offset, the positions' mean
    )
    np.testing.assert_allclose(cal.acc.K / IMUCAL_G, snap["K_a"], rtol=1e-9, atol=1e-9)
    np.testing.assert_allclose(cal.acc.R, snap["R_a"], atol=1e-9)
    np.testing.assert_allclose(cal.acc.b, snap["b_a"], rtol=1e-9)
    np.testing.assert_allclose(cal.gyr.b, snap["b_g"], rtol=1e-9)
    np.testing.assert_allclose(cal.gyr.K_ga / IMUCAL_G, snap["K_ga"], atol=1e-12)
    # imucal integrates with a plain sum, GaitScope with the trapezoid rule
    np.testing.assert_allclose(cal.gyr.K, snap["K_g"], rtol=1e-5, atol=1e-9)
    np.testing.assert_allclose(cal.gyr.R, snap["R_g"], atol=1e-5)


@pytest.mark.realdata
def test_detected_sections_give_imucals_gains_within_1_percent(data_dir: Path) -> None:
    acc, gyr, t, _, snap = _imucal_session(data_dir)
    cal = fit_ferraris(acc, gyr, time=t)
    np.testing.assert_allclose(np.diag(cal.acc.K) / IMUCAL_G, np.diag(snap["K_a"]), rtol=0.01)
    np.testing.assert_allclose(np.diag(cal.gyr.K), np.diag(snap["K_g"]), rtol=0.01)

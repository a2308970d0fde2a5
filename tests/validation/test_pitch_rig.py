"""Wagyromag pitch rig: the lab's own numbers reproduced (data README, INMED 2014)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from gaitscope.validation import evaluate_pitch_rig, load_pitch_rig_all
from tests.conftest import require

pytestmark = pytest.mark.realdata


@pytest.fixture(scope="module")
def table(data_dir: Path) -> dict[str, dict[str, float]]:
    require(data_dir / "wagyromag_pitch" / "calib_wagyromag.mat")
    return evaluate_pitch_rig(load_pitch_rig_all(data_dir))


def test_accelerometer_pitch_is_off_by_about_17_degrees(table: dict[str, dict[str, float]]) -> None:
    """Data README: accelerometer-only pitch is ~17–18° RMSE on these fast/slow recordings."""
    acc = np.array([row["acc"] for row in table.values()])
    assert len(acc) == 8
    assert np.all((acc > 13.0) & (acc < 22.0))
    assert np.mean(acc) == pytest.approx(17.5, abs=1.0)


def test_kalman_filters_fix_most_of_it(table: dict[str, dict[str, float]]) -> None:
    """README: the lab's KF with its leg defaults is ~5°; gyro integration drifts far off."""
    kf = np.array([row["kf"] for row in table.values()])
    assert np.mean(kf) == pytest.approx(5.0, abs=1.0)
    for row in table.values():
        assert row["kf"] < 0.6 * row["acc"]
        assert row["gyro"] > row["kf"]
        assert row["gated_kf"] < row["acc"]


def test_lab_treadmill_results_are_read(data_dir: Path) -> None:
    from gaitscope.validation._lab_results import lab_treadmill_results

    results = lab_treadmill_results(
        require(data_dir / "gaitwatch_lab_results" / "console_output.txt")
    )
    assert set(results) == {"acc", "kf", "leg_ekf"}
    # 32 blocks (13 subjects, 2/4/6 km/h), left and right: 64 values per segment and method.
    assert all(len(v) == 64 for segs in results.values() for v in segs.values())
    # The file's first block: subject 01 at 2 km/h, left thigh (acc 12.9425, KF 2.1583).
    assert results["acc"]["thigh"][0] == 12.9425 and results["kf"]["thigh"][0] == 2.1583

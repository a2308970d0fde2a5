"""The foot trajectory below the rate it needs is withheld with one note (issue 14 §1, §6).

Independent expected values: gaitmap's motion-capture strides (heel-marker stride length) on
its foot IMUs resampled here (point samples, as the ECnsole insole's firmware reads its IMU),
and the real ECnsole insoles' gw02.csv (20 Hz), whose stride lengths read 0.73 ± 0.30 m.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
import pytest

import gaitscope
from gaitscope import gait, process
from gaitscope.gait import GaitConfig, GaitUnit, analyse_units, units_from_result
from gaitscope.gait.parameters._foot_rate import MIN_RATE_HZ, low_rate_note
from tests.conftest import require
from tests.gait.foot_datasets import point_sampled

#: The per-stride foot trajectory columns the guard withholds.
TRAJECTORY = ("stride_length", "gait_speed", "foot_clearance", "turning_angle",
              "lateral_excursion", "foot_strike_angle", "toe_off_angle")  # fmt: skip
FOOT_ONLY: dict[str, Any] = {"disabled": ["pressure_insole"]}


def _errors_m(st: Any, refs: list[Any]) -> np.ndarray:
    """Stride length − heel-marker stride length (m) of the measured strides matched to the
    motion-capture strides."""
    from tests.gait.foot_datasets import _match

    out = []
    for r in refs:
        k = _match(st, r)
        if k is not None and not st["excluded"][k] and np.isfinite(st["stride_length"][k]):
            out.append(st["stride_length"][k] - r.length_m)
    return np.asarray(out)


@pytest.fixture(scope="module")
def gaitmap_units(data_dir: Path) -> dict[str, GaitUnit]:
    from tests.gait.foot_datasets import read_gaitmap

    require(data_dir / "gait" / "gaitmap" / "example_data" / "imu_sample.csv")
    return units_from_result(process(read_gaitmap()))


def _analyse(units: dict[str, GaitUnit], fs: float, phase: float, **params: float) -> Any:
    slow = {k: point_sampled(u, fs, phase) for k, u in units.items()}
    config = {**FOOT_ONLY, "parameters": {"foot_trajectory": params}} if params else FOOT_ONLY
    return analyse_units(slow, GaitConfig.parse(config).resolve())


def test_the_note_names_the_unit_its_rate_and_what_is_withheld() -> None:
    note = low_rate_note("Left Foot", 20.0, 100.0)
    assert note is not None and note.startswith("Left Foot: sampled at 20 Hz, below the 100 Hz")
    for what in ("stride length", "gait speed", "foot clearance", "turning angle",
                 "toe-off angles", "foot pitch curve"):  # fmt: skip
        assert what in note
    assert low_rate_note("Left Foot", 100.0, 100.0) is None
    assert low_rate_note("Left Foot", 204.8, 100.0) is None


@pytest.mark.parametrize("phase", [0.0, 0.5])
def test_gaitmap_at_20_hz_withholds_the_trajectory_it_would_get_wrong(
    gaitmap_units: dict[str, GaitUnit], phase: float
) -> None:
    """Read at 20 Hz, single strides are tens of centimetres off the markers (the guard
    lowered to measure them: MAE over 15 cm, a stride over 40 cm off); by default none of
    the trajectory is reported, one note per foot says so, and the stride times stay."""
    from tests.gait.foot_datasets import gaitmap_strides

    refs = gaitmap_strides()
    measured = _analyse(gaitmap_units, 20.0, phase, min_sampling_rate_hz=1.0)
    offset = phase / 20.0  # the resampled clock's zero on the 204.8 Hz one
    st = {k: np.asarray(measured.strides[k]) for k in measured.strides.columns}
    st["ic_s"], st["next_ic_s"] = st["ic_s"] + offset, st["next_ic_s"] + offset
    e = _errors_m(st, refs)
    assert e.shape[0] >= 50
    assert np.mean(np.abs(e)) > 0.15 and np.max(np.abs(e)) > 0.40

    result = _analyse(gaitmap_units, 20.0, phase)
    strides = result.strides
    for name in TRAJECTORY:
        assert name not in strides.columns or np.isnan(np.asarray(strides[name])).all(), name
    assert not any(k.endswith("foot_pitch") for k in result.cycles)
    notes = [w for w in result.warnings if "foot trajectory needs" in w]
    assert sorted(n.split(":")[0] for n in notes) == ["Left Foot", "Right Foot"]
    assert all("sampled at 20 Hz" in n for n in notes)
    measured_times = np.asarray(strides["stride_time"])[~np.asarray(strides["excluded"])]
    assert measured_times.shape[0] >= 50 and np.all(np.isfinite(measured_times))


def test_gaitmap_at_the_lowest_rate_reported_meets_the_criterion(
    gaitmap_units: dict[str, GaitUnit],
) -> None:
    """At :data:`MIN_RATE_HZ` (point samples, two phases) the reported stride lengths stay
    within the criterion against the markers: MAE ≤ 5 cm, no stride more than 20 cm off."""
    from tests.gait.foot_datasets import gaitmap_strides

    refs = gaitmap_strides()
    for phase in (0.0, 0.5):
        result = _analyse(gaitmap_units, MIN_RATE_HZ, phase)
        assert not any("foot trajectory needs" in w for w in result.warnings)
        offset = phase / MIN_RATE_HZ
        st = {k: np.asarray(result.strides[k]) for k in result.strides.columns}
        st["ic_s"], st["next_ic_s"] = st["ic_s"] + offset, st["next_ic_s"] + offset
        e = _errors_m(st, refs)
        assert e.shape[0] >= 50
        assert np.mean(np.abs(e)) <= 0.05 and np.max(np.abs(e)) <= 0.20


def test_the_real_20_hz_insoles_report_no_foot_trajectory(data_dir: Path) -> None:
    """gw02.csv (ECnsole, 20 Hz, both IMUs working): its stride lengths read 0.73 ± 0.30 m
    (single strides 0.10–1.51 m) at a steady ~1.6 s stride time; now none is reported, a
    note per foot names it and its rate, and the stride times stay."""
    path = require(data_dir / "ecnsole" / "gw02.csv")
    result = gait.analyse(process(gaitscope.read(path)))
    st = result.strides
    for name in TRAJECTORY:
        assert name not in st.columns or np.isnan(np.asarray(st[name])).all(), name
    notes = [w for w in result.warnings if "foot trajectory needs" in w]
    assert sorted(n.split(":")[0] for n in notes) == ["Left Foot", "Right Foot"]
    assert all("sampled at 20 Hz, below the 100 Hz" in n for n in notes)
    times = np.asarray(st["stride_time"])[~np.asarray(st["excluded"])]
    assert times.shape[0] >= 40 and 1.4 < np.median(times) < 1.9
    # lowered for a sensor that averages its samples, the values come back (the same strides)
    lowered = gait.analyse(
        process(gaitscope.read(path)),
        {"parameters": {"foot_trajectory": {"min_sampling_rate_hz": 20.0}}},
    )
    assert np.isfinite(np.asarray(lowered.strides["stride_length"])).sum() >= 40

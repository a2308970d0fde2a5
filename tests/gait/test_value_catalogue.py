"""The gait value catalogue (labels and units known before any recording is analysed) agrees
with what the estimators give on simulated GaitWatch and ECnsole walks."""

from __future__ import annotations

import pytest

from gaitscope import process
from gaitscope.gait import RECORDING_VALUES, STRIDE_PARAMETERS, GaitResult, analyse, list_algorithms
from gaitscope.simulate import simulate


@pytest.fixture(scope="module")
def ecnsole_gait() -> GaitResult:
    """An ECnsole walk at 100 Hz: at the insole's own 20 Hz the foot trajectory (clearance,
    stride length...) is withheld (:mod:`gaitscope.gait.parameters._foot_rate`)."""
    return analyse(process(simulate("ecnsole", 30.0, seed=1, fs_hz=100.0).recording()))


def _check(result: GaitResult) -> None:
    for name, info in result.parameters.items():
        if name.startswith("peak_"):  # in the device's pressure unit
            continue
        assert (info.label, info.unit) == STRIDE_PARAMETERS[name][:2], name
    for row in result.overall.rows():
        expected = RECORDING_VALUES[row["name"]]
        assert (row["label"], row["unit"], row["description"]) == expected[:3], row["name"]


def test_the_catalogue_names_the_units_a_gaitwatch_walk_gives(walk_gait: GaitResult) -> None:
    assert {"stride_length", "cadence", "knee_rom", "arm_swing"} <= set(walk_gait.parameters)
    _check(walk_gait)


def test_the_catalogue_names_the_units_an_ecnsole_walk_gives(ecnsole_gait: GaitResult) -> None:
    assert {"foot_clearance", "cop_progression"} <= set(ecnsole_gait.parameters)
    _check(ecnsole_gait)


def test_every_stride_parameter_a_built_in_estimator_outputs_is_catalogued() -> None:
    outputs = {
        o
        for a in list_algorithms()
        if a.family == "parameters" and a.source == "gaitscope"
        for o in a.outputs
    }
    assert outputs - {"peak_<cell>"} == set(STRIDE_PARAMETERS)


def test_the_recording_cadence_and_the_per_stride_cadence_are_named_apart(
    walk_gait: GaitResult,
) -> None:
    strides = walk_gait.strides
    straight = ~strides["excluded"] & ~strides["turning"]
    stride_time = strides["stride_time"][straight]
    overall = {r["name"]: r for r in walk_gait.overall.rows()}
    # the card: 120 / the mean stride time; the summary: the mean of each stride's cadence
    assert overall["cadence_spm"]["value"] == pytest.approx(120.0 / stride_time.mean())
    both = next(
        r for r in walk_gait.summary.rows() if r["parameter"] == "cadence" and r["side"] == "both"
    )
    assert both["mean"] == pytest.approx((120.0 / stride_time).mean())
    assert both["mean"] > overall["cadence_spm"]["value"]  # stride times vary
    # so they are told apart by name, and the card says how it is computed
    assert overall["cadence_spm"]["label"] != both["label"]
    assert "mean stride time" in overall["cadence_spm"]["label"]
    assert "120 / the mean stride time" in overall["cadence_spm"]["description"]

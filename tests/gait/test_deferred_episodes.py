"""The episode detectors run when the result's episodes or warnings are first read, once, and
give what running them at once gave: the same episodes, the same warnings in the same order."""

from __future__ import annotations

import pickle
from collections.abc import Iterator
from typing import Any

import numpy as np
import pytest

from gaitscope import gait, process
from gaitscope.gait import GaitUnit, _registry
from gaitscope.gait._registry import reload_plugins
from gaitscope.gait._types import Episode, Episodes
from gaitscope.pipeline import ResultCache
from gaitscope.simulate import simulate

CALLS: list[int] = []


def _probe(units: list[GaitUnit], params: dict[str, Any]) -> Episodes:
    """One 'probe' episode over the first unit's first second, and a warning; counts its runs."""
    CALLS.append(len(units))
    if params.get("fail"):
        raise RuntimeError("probe failed")
    t0 = float(units[0].time[0])
    return Episodes("probe", units[0].unit, "episode_probe", dict(params),
                    (Episode("probe", t0, t0 + 1.0, units[0].unit, 1.0),),
                    warnings=(f"{units[0].label}: probe ran",))  # fmt: skip


@pytest.fixture
def probe() -> Iterator[None]:
    from gaitscope.params import ParamSpec

    _registry.register(
        name="episode_probe", label="Probe", family="episodes", segments=("shank", "trunk"),
        requires=("acc",), default=False, multi_unit=True,
        params=(ParamSpec(name="fail", label="Fail", type="bool", default=False, help="Raise."),),
    )(_probe)  # fmt: skip
    CALLS.clear()
    try:
        yield
    finally:
        del _registry._BUILTINS["episode_probe"]
        reload_plugins()


def test_the_detectors_run_when_the_warnings_or_episodes_are_read_once(probe: None) -> None:
    processed = process(simulate("gaitwatch", 30.0, seed=1).recording(), cache=ResultCache())
    result = gait.analyse(processed, {"episodes": {"episode_probe": {}}})
    assert len(result.strides) > 10 and len(result.events) > 10 and len(result.bouts) >= 1
    assert CALLS == []  # strides, events and bouts read: no detector ran
    assert any(w.endswith(": probe ran") for w in result.warnings)
    assert len(CALLS) == 1 and CALLS[0] >= 2  # one run, every suited unit at once
    assert list(result.episodes["kind"]) == ["probe"] and len(CALLS) == 1
    assert set(result.episodes["algorithm"]) == {"episode_probe"}
    # the other order, and a pickled result (its warnings and episodes made before pickling)
    other = gait.analyse(processed, {"episodes": {"episode_probe": {}}})
    assert list(other.episodes["kind"]) == ["probe"] and len(CALLS) == 2
    assert other.warnings == result.warnings and len(CALLS) == 2
    third = pickle.loads(pickle.dumps(gait.analyse(processed, {"episodes": {"episode_probe": {}}})))
    assert len(CALLS) == 3 and third.warnings == result.warnings
    assert np.array_equal(third.episodes["start_s"], result.episodes["start_s"])


def test_a_failing_detector_raises_when_its_episodes_are_read(probe: None) -> None:
    processed = process(simulate("gaitwatch", 30.0, seed=1).recording(), cache=ResultCache())
    result = gait.analyse(processed, {"episodes": {"episode_probe": {"fail": True}}})
    assert len(result.strides) > 10 and CALLS == []
    with pytest.raises(RuntimeError, match="probe failed"):
        result.warnings  # noqa: B018
    with pytest.raises(RuntimeError, match="probe failed"):
        result.episodes  # noqa: B018


def test_the_freezing_warnings_and_episodes_are_those_of_the_detector_run_at_once() -> None:
    """A simulated Parkinsonian walk (freezes): the episodes table lists what the freezing
    detector finds on the analysis's units, and the warnings end with its own."""
    from gaitscope.gait import get_algorithm, units_from_result

    processed = process(simulate("gaitwatch", 60.0, seed=2, preset="parkinson").recording())
    result = gait.analyse(processed)
    info = get_algorithm("freezing")
    units = units_from_result(processed)
    suited = [u for u in units.values() if info.applies_to(u.segment) and u.has("acc")]
    found = info.run(suited, info.validate({}))
    assert found.episodes
    kept = result.episodes
    assert len(kept) == len(found.episodes)  # none walked through on this walk
    assert np.array_equal(kept["start_s"], [e.start_s for e in found.episodes])
    assert np.array_equal(kept["end_s"], [e.end_s for e in found.episodes])
    assert all(w in result.warnings for w in found.warnings)

"""process() leaves the signal catalogue to its first read; it is the catalogue of the units."""

from __future__ import annotations

import pickle

import numpy as np

from gaitscope import process
from gaitscope.pipeline import ResultCache
from gaitscope.pipeline._catalogue import build_catalogue
from gaitscope.simulate import simulate


def _described(signals: dict) -> list:  # type: ignore[type-arg]
    return [(s.describe(), s.values.tobytes(), s.values.flags.writeable, s.warnings)
            for s in signals.values()]  # fmt: skip


def test_the_catalogue_is_built_on_first_read_and_kept() -> None:
    rec = simulate("gaitwatch", 20.0, seed=4).recording()
    result = process(rec, cache=ResultCache())
    assert callable(result.__dict__["_signals_value"])  # not built by process()
    signals = result.signals
    assert result.signals is signals  # built once
    assert _described(signals) == _described(build_catalogue(rec, result.units))
    assert not any(s.values.flags.writeable for s in signals.values())
    assert "trunk/acc/x/cal" in signals and result.signal("trunk/pitch/kf").unit == "deg"


def test_a_pickled_result_carries_its_catalogue() -> None:
    rec = simulate("gaitwatch", 20.0, seed=4).recording()
    result = process(rec, cache=ResultCache())
    back = pickle.loads(pickle.dumps(result))
    assert isinstance(back.__dict__["_signals_value"], dict)
    assert list(back.signals) == list(result.signals)
    first = next(iter(result.signals))
    assert np.array_equal(back.signals[first].values, result.signals[first].values)


def test_orientation_angles_are_read_only_before_the_catalogue_is_read() -> None:
    rec = simulate("gaitwatch", 20.0, seed=4).recording()
    result = process(rec, cache=ResultCache())
    assert callable(result.__dict__["_signals_value"])
    angles = [a for u in result.units.values() for o in u.orientation.values()
              for a in o.angles.values()]  # fmt: skip
    assert angles and not any(a.flags.writeable for a in angles)
    assert (
        result.signal("trunk/pitch/kf").values
        is result.units["trunk"].orientation["kf"].angles["pitch"]
    )

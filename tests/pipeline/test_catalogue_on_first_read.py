"""process() leaves the signal catalogue to its first read; it is the catalogue of the units."""

from __future__ import annotations

import pickle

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


def test_a_pickled_result_gives_the_same_catalogue_built_or_not() -> None:
    rec = simulate("gaitwatch", 20.0, seed=4).recording()
    result = process(rec, cache=ResultCache())
    lazy = pickle.loads(pickle.dumps(result))  # its catalogue not built yet
    assert callable(lazy.__dict__["_signals_value"])
    built = pickle.loads(pickle.dumps(result.signals and result))
    assert isinstance(built.__dict__["_signals_value"], dict)
    # (the values, not their read-only flag: unpickled arrays are writeable copies)
    same = [[(d, v, w) for d, v, _, w in _described(r.signals)] for r in (lazy, result, built)]
    assert same[0] == same[1] == same[2]


def test_two_threads_reading_a_new_catalogue_see_the_same_one() -> None:
    from concurrent.futures import ThreadPoolExecutor

    rec = simulate("gaitwatch", 20.0, seed=4).recording()
    result = process(rec, cache=ResultCache())
    with ThreadPoolExecutor(4) as pool:
        seen = list(pool.map(lambda _: result.signals, range(8)))
    assert all(s is seen[0] for s in seen)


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

"""The catalogue's plausibility checks and knee angles run on its threads; the catalogue (ids,
order, values, warnings) is the one a single thread builds."""

from __future__ import annotations

import threading

import numpy as np
import pytest

from gaitscope import process
from gaitscope._threads import thread_limit
from gaitscope.pipeline import ResultCache, _catalogue
from gaitscope.pipeline._catalogue import build_catalogue
from gaitscope.pipeline._plausibility import check_range, physical_range
from gaitscope.simulate import simulate


def _described(signals: dict) -> list:  # type: ignore[type-arg]
    return [(sid, s.describe(), s.values.tobytes(), s.values.flags.writeable, s.warnings)
            for sid, s in signals.items()]  # fmt: skip


def test_the_checks_run_off_the_calling_thread_and_give_the_one_thread_catalogue(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    rec = simulate("gaitwatch", 20.0, seed=4).recording()
    result = process(rec, cache=ResultCache())
    with thread_limit(1):
        alone = build_catalogue(rec, result.units)
    threads: set[str] = set()
    real = _catalogue._plausible

    def plausible(*args):  # type: ignore[no-untyped-def]
        threads.add(threading.current_thread().name)
        return real(*args)

    monkeypatch.setattr(_catalogue, "_plausible", plausible)
    shared = build_catalogue(rec, result.units)
    assert threads and all(t.startswith("gaitscope-catalogue") for t in threads)
    assert _described(shared) == _described(alone)
    # the knee angle and its check, written out: thigh pitch − shank pitch
    knee = shared["right_knee/flexion/kf"]
    expected = (
        result.signal("right_thigh/pitch/kf").values - result.signal("right_shank/pitch/kf").values
    )
    np.testing.assert_array_equal(knee.values, expected)
    check = check_range(expected, physical_range("knee", "flexion"), None)  # type: ignore[arg-type]
    # its warning names the knee ("Right Knee: flexion outside …")
    assert [w.message for w in knee.warnings if w.kind == "implausible"] == (
        [] if check is None else [f"Right Knee: {check.message}"]
    )
    pitch = shared["trunk/pitch/kf"]
    trunk = check_range(
        pitch.values,
        physical_range("trunk", "pitch"),
        result.units["trunk"].moving,  # type: ignore[arg-type]
    )
    assert [w.message for w in pitch.warnings if w.kind == "implausible"] == (
        [] if trunk is None else [f"Center Trunk: {trunk.message}"]
    )

"""The processing pool's order: the longest ready task first (pipeline._schedule), and the
order changes nothing processing computes."""

from __future__ import annotations

import threading
from concurrent.futures import ThreadPoolExecutor
from typing import Any

import numpy as np
import pytest

import gaitscope
from gaitscope._threads import thread_limit
from gaitscope.pipeline import ResultCache, _engine, process
from gaitscope.pipeline._schedule import LongestFirst, algorithm_cost, calibration_priority


def test_the_worker_takes_the_waiting_task_of_largest_priority_first() -> None:
    ran: list[str] = []
    gate = threading.Event()
    inner = ThreadPoolExecutor(1)
    inner.submit(gate.wait)  # the only worker is busy while every task is queued
    with LongestFirst(inner) as pool:
        futures = [
            pool.submit_costed(cost, ran.append, name)
            for name, cost in [("small", 1.0), ("large", 5.0), ("middle", 3.0), ("large 2", 5.0)]
        ]
        gate.set()
    assert ran == ["large", "large 2", "middle", "small"]  # equal priorities: submission order
    assert all(f.done() and f.result() is None for f in futures)


def test_a_task_that_raises_keeps_its_exception_in_its_future() -> None:
    def fail() -> None:
        raise ValueError("no")

    with LongestFirst(ThreadPoolExecutor(2)) as pool:
        failed = pool.submit_costed(2.0, fail)
        fine = pool.submit_costed(1.0, int, "7")
    with pytest.raises(ValueError, match="no"):
        failed.result()
    assert fine.result() == 7


def test_the_estimates_put_the_trunks_calibration_and_ekf_before_the_legs_work() -> None:
    n = 720_000  # the trunk: 9 input axes; a leg: acc x, z and gyr y
    trunk = calibration_priority(["acc", "gyro", "mag", "kf", "double_kf", "ekf"], 9, n)
    leg = calibration_priority(["acc", "gyro", "kf"], 3, n)
    assert trunk > leg > 0
    ekf = algorithm_cost("ekf", 9, n)
    assert ekf > algorithm_cost("double_kf", 9, n) > algorithm_cost("kf", 3, n)
    assert ekf > leg  # the EKF goes before a leg's calibration that is still waiting
    assert algorithm_cost("a_plugin", 3, n) > 0  # unknown algorithms get an estimate too


def test_processing_starts_the_trunk_first_and_its_ekf_before_other_units_algorithms(
    gaitwatch_rec: gaitscope.Recording, monkeypatch: pytest.MonkeyPatch
) -> None:
    with thread_limit(1):  # the reference: every task in the calling thread
        expected = process(gaitwatch_rec, cache=ResultCache())
    started: list[str] = []
    calibrate, orient = _engine._calibrate, _engine._orient

    def calibrating(*args: Any) -> Any:
        started.append(f"calibrate {args[2].unit}")
        return calibrate(*args)

    def orienting(*args: Any) -> Any:
        started.append(f"{args[1].unit} {args[2]}")
        return orient(*args)

    monkeypatch.setattr(_engine, "_calibrate", calibrating)
    monkeypatch.setattr(_engine, "_orient", orienting)
    # one worker thread (not the calling thread): tasks wait in the queue, the order shows
    monkeypatch.setattr(_engine, "_pool", lambda workers: ThreadPoolExecutor(1))
    result = process(gaitwatch_rec, cache=ResultCache())
    assert started[0] == "calibrate trunk"  # the device lists it last
    others = [i for i, s in enumerate(started) if not s.startswith(("calibrate", "trunk"))]
    assert others and started.index("trunk ekf") < min(others)
    assert (
        len(started)
        == len(set(started))
        == sum(1 + len(p.algorithms) for p in expected.plan.units.values())
    )
    # the order changes nothing processing computes, nor the order the result lists it in
    assert list(result.signals) == list(expected.signals)
    for sid in expected.signals:
        np.testing.assert_array_equal(result.signal(sid).values, expected.signal(sid).values)
    assert result.warning_summary() == expected.warning_summary()


def test_the_moving_masks_are_computed_on_the_pool_beside_the_algorithms(
    gaitwatch_rec: gaitscope.Recording, monkeypatch: pytest.MonkeyPatch
) -> None:
    with thread_limit(1):
        expected = process(gaitwatch_rec, cache=ResultCache())
        reference = {u: r.moving for u, r in expected.units.items()}
    computed: list[tuple[str | None, int]] = []
    moving_of = _engine._moving_of

    def computing(fs: float, inputs: Any) -> Any:
        computed.append((inputs.signals.unit, threading.get_ident()))
        return moving_of(fs, inputs)

    monkeypatch.setattr(_engine, "_moving_of", computing)
    monkeypatch.setattr(_engine, "_pool", lambda workers: ThreadPoolExecutor(1))
    result = process(gaitwatch_rec, cache=ResultCache())
    # every unit's mask, once, by the worker (not by the catalogue in the calling thread)
    assert sorted(u for u, _ in computed) == sorted(result.units)
    assert threading.get_ident() not in {t for _, t in computed}
    for unit, mask in reference.items():
        assert mask is not None
        np.testing.assert_array_equal(result.units[unit].moving, mask)
    assert len(computed) == len(result.units)  # reading it again computes nothing
    assert all(not result.units[u].moving.flags.writeable for u in reference)  # shared


def test_an_inline_run_leaves_each_moving_mask_to_its_first_reader(
    gaitwatch_rec: gaitscope.Recording, monkeypatch: pytest.MonkeyPatch
) -> None:
    computed: list[str | None] = []
    moving_of = _engine._moving_of

    def computing(fs: float, inputs: Any) -> Any:
        computed.append(inputs.signals.unit)
        return moving_of(fs, inputs)

    monkeypatch.setattr(_engine, "_moving_of", computing)
    with thread_limit(1):  # one thread: nothing runs beside the caller
        result = process(gaitwatch_rec, cache=ResultCache())
    assert computed == []  # a gait analysis, which reads no mask, pays for none
    unit = next(iter(result.units))
    assert result.units[unit].moving is not None and computed == [unit]


def test_ctrl_c_in_an_inline_task_is_raised_at_once() -> None:
    from gaitscope._threads import InlineExecutor

    ran: list[str] = []

    def interrupted() -> None:
        raise KeyboardInterrupt

    pool = LongestFirst(InlineExecutor())
    with pytest.raises(KeyboardInterrupt):
        for task in (interrupted, lambda: ran.append("next unit")):
            pool.submit_costed(1.0, task)
    assert ran == []  # not the next unit's calibration and algorithms first


def test_a_task_refused_by_a_shut_down_pool_leaves_nothing_queued() -> None:
    pool = LongestFirst(ThreadPoolExecutor(1))
    pool.shutdown()
    with pytest.raises(RuntimeError, match="shutdown"):
        pool.submit_costed(1.0, int, "1")
    assert pool._queue == []

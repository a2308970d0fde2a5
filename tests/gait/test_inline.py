"""Short analyses run their jobs in the calling thread; the results are those of the pool."""

from __future__ import annotations

import threading

import numpy as np
import pytest

from gaitscope._threads import InlineExecutor
from gaitscope.gait import _analyse
from gaitscope.gait._config import GaitConfig
from gaitscope.gait._inputs import units_from_result
from gaitscope.gait._pool import shared_pool, submit
from gaitscope.pipeline import Result


def test_an_inline_job_runs_in_the_calling_thread_and_keeps_its_exception() -> None:
    pool = InlineExecutor()
    job = pool.submit(threading.get_ident)
    assert job.done() and job.result() == threading.get_ident()
    failed = pool.submit(int, "not a number")
    assert failed.done()
    with pytest.raises(ValueError, match="not a number"):
        failed.result()


def test_the_analysis_runs_an_inline_job_at_once_and_raises_its_exception_when_read() -> None:
    ran: list[int] = []
    job = submit(InlineExecutor(), lambda x: ran.append(x) or threading.get_ident(), 5)
    assert ran == [5] and job.result() == threading.get_ident()  # run when submitted
    failed = submit(InlineExecutor(), int, "not a number")  # not raised here
    with pytest.raises(ValueError, match="not a number"):
        failed.result()
    pooled = submit(shared_pool(), threading.get_ident)  # a pool's job: its future
    assert pooled.result() != threading.get_ident()


def test_a_short_recording_is_analysed_alike_inline_and_in_the_pool(walk: tuple) -> None:
    result: Result = walk[1]
    plan = GaitConfig.parse({}).resolve()
    units = units_from_result(result, plan.orientation)
    assert sum(u.n_samples for u in units.values()) < _analyse.INLINE_SAMPLES
    tables = []
    for pool in (InlineExecutor(), shared_pool()):
        fresh = units_from_result(result, plan.orientation)  # no derived signal shared
        out = _analyse._analyse_with(fresh, plan, [], pool)
        tables.append((out.strides.columns, out.events.columns, out.warnings))
    (inline, inline_events, inline_notes), (pooled, pooled_events, pooled_notes) = tables
    assert len(inline["ic_s"]) > 20
    assert list(inline) == list(pooled) and inline_notes == pooled_notes
    for cols_a, cols_b in ((inline, pooled), (inline_events, pooled_events)):
        for name in cols_a:
            a, b = np.asarray(cols_a[name]), np.asarray(cols_b[name])
            if a.dtype.kind == "f":
                np.testing.assert_array_equal(a, b)
            else:
                assert list(a) == list(b), name

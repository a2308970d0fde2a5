"""A process-wide pool works in a forked child (a copy of the parent's pool has no threads:
its work would wait forever)."""

from __future__ import annotations

import multiprocessing

import pytest

from gaitscope._threads import ProcessPool

POOL = ProcessPool(2, "gaitscope-test")


def _square_on_the_pool(x: int) -> int:
    return POOL.get().submit(pow, x, 2).result(timeout=20)


def test_the_pool_is_started_once_and_shared() -> None:
    assert POOL.get() is POOL.get()
    assert POOL.get().submit(pow, 3, 2).result(timeout=20) == 9


@pytest.mark.skipif("fork" not in multiprocessing.get_all_start_methods(), reason="no fork")
def test_a_forked_child_gets_a_pool_of_its_own() -> None:
    assert _square_on_the_pool(2) == 4  # the parent's pool has started its threads
    ctx = multiprocessing.get_context("fork")
    with ctx.Pool(1) as children:
        assert children.apply_async(_square_on_the_pool, (5,)).get(timeout=60) == 25

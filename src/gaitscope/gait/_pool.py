"""The gait analysis's shared worker threads (started once per process, forgotten in a
forked child)."""

from __future__ import annotations

import os
from collections.abc import Callable
from concurrent.futures import Executor, ThreadPoolExecutor
from typing import Any, Generic, Protocol, TypeVar

from gaitscope._threads import InlineExecutor, ProcessPool

T = TypeVar("T")
T_co = TypeVar("T_co", covariant=True)

#: Threads of the shared pool (at most 4: the analysis has few independent jobs).
SHARED_WORKERS = max(1, min(4, os.cpu_count() or 1))
_POOL = ProcessPool(SHARED_WORKERS, "gaitscope-gait")


def shared_pool() -> ThreadPoolExecutor:
    """The worker threads of every analysis (started once: starting threads per call cost as
    much as analysing a short recording). Jobs never wait on other jobs, so concurrent
    analyses share it safely."""
    return _POOL.get()


class Job(Protocol[T_co]):
    """What the analysis reads of a submitted job (a :class:`~concurrent.futures.Future`)."""

    def result(self) -> T_co: ...


class _Ran(Generic[T]):
    """A job run when submitted: its value, or the exception it raised (raised by
    :meth:`result`, where a future would raise it)."""

    __slots__ = ("_error", "_value")

    def __init__(self, fn: Callable[..., T], args: tuple[Any, ...]) -> None:
        self._value: T | None = None
        self._error: Exception | None = None
        try:
            self._value = fn(*args)
        except Exception as exc:  # handed to whoever reads the job, as a future would
            self._error = exc

    def result(self) -> T:
        if self._error is not None:
            raise self._error
        return self._value  # type: ignore[return-value]


def submit(pool: Executor, fn: Callable[..., T], *args: Any) -> Job[T]:
    """``pool.submit(fn, *args)``; on an :class:`~gaitscope._threads.InlineExecutor` the call
    made now and kept without a future (a future's lock and condition cost ~2 µs a job, a
    dozen jobs an analysis of a short recording)."""
    if isinstance(pool, InlineExecutor):
        return _Ran(fn, args)
    return pool.submit(fn, *args)

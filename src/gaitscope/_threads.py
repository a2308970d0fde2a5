"""One library-wide limit on the threads GaitScope's own pools use (the lowest layer).

The readers, the processing engine and the gait analysis size their thread pools with
:func:`max_threads`: the CPU count, capped by :func:`thread_limit` when one is active. A study
worker that already has one process per core sets the limit to its own threads
(``with thread_limit(1): …``) so that the worker processes are the only parallelism and
recordings do not oversubscribe the cores. Results do not depend on the number of threads
(every pool job computes an independent part).

The limit is a :mod:`contextvars` variable: it holds for the code run inside the ``with``
block in that thread (pools are created by the calling thread, so they read it there) and
does not leak into other threads or tasks.

:class:`InlineExecutor` runs a pool's jobs in the calling thread, for work too small to be
worth handing to another thread (a thread wakes up in tens of microseconds on a quiet machine,
in milliseconds on a loaded one). :class:`ProcessPool` is a process-wide pool that a forked
child forgets.
"""

from __future__ import annotations

import contextlib
import os
import threading
from collections.abc import Callable, Iterator
from concurrent.futures import Executor, Future, ThreadPoolExecutor
from contextvars import ContextVar
from typing import Any, TypeVar

T = TypeVar("T")

_LIMIT: ContextVar[int | None] = ContextVar("gaitscope_thread_limit", default=None)

#: The CPU count, read once: ``os.cpu_count()`` reads a file of ``/sys`` on Linux (~45 µs
#: under load, twice per processed and analysed recording).
CPU_COUNT = os.cpu_count() or 1


def max_threads(wanted: int | None = None) -> int:
    """Threads a pool may use: ``wanted`` (default the CPU count), at most the CPU count and
    the active :func:`thread_limit`, at least 1."""
    n = CPU_COUNT
    if wanted is not None:
        n = min(n, wanted)
    limit = _LIMIT.get()
    if limit is not None:
        n = min(n, limit)
    return max(1, n)


@contextlib.contextmanager
def thread_limit(n: int | None) -> Iterator[None]:
    """Cap the threads of GaitScope's pools at ``n`` inside the block (None: no cap)."""
    if n is not None and n < 1:
        raise ValueError(f"a thread limit must be at least 1; got {n}")
    token = _LIMIT.set(n)
    try:
        yield
    finally:
        _LIMIT.reset(token)


class InlineExecutor(Executor):
    """An executor that runs each job when it is submitted, in the submitting thread: the
    returned future is already done (an exception the job raises is kept in it, as a pool
    would keep it)."""

    def submit(self, fn: Callable[..., T], /, *args: Any, **kwargs: Any) -> Future[T]:
        future: Future[T] = Future()
        try:
            future.set_result(fn(*args, **kwargs))
        except Exception as exc:  # handed to whoever reads the future
            future.set_exception(exc)
        return future


def pool_for(workers: int, thread_name_prefix: str = "") -> Executor:
    """A pool of ``workers`` threads, or the calling thread (:class:`InlineExecutor`) for one."""
    if workers == 1:
        return InlineExecutor()
    return ThreadPoolExecutor(workers, thread_name_prefix)


class ProcessPool:
    """A process-wide thread pool started on first use and forgotten in a forked child
    (whose copy of the parent's pool has no threads: work submitted there would wait
    forever). ``ProcessPool(4, "gaitscope-x").get()`` gives the pool of this process."""

    def __init__(self, max_workers: int, thread_name_prefix: str) -> None:
        self._max_workers = max_workers
        self._prefix = thread_name_prefix
        self._pool: ThreadPoolExecutor | None = None
        self._lock = threading.Lock()
        os.register_at_fork(after_in_child=self._forget)

    def _forget(self) -> None:
        self._pool = None
        self._lock = threading.Lock()  # a lock held by another thread at the fork stays held

    def get(self) -> ThreadPoolExecutor:
        """This process's pool (started now if it has none yet)."""
        with self._lock:
            if self._pool is None:
                self._pool = ThreadPoolExecutor(self._max_workers, self._prefix)
            return self._pool

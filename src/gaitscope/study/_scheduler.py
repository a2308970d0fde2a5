"""Waiting on a Dask scheduler within limits: a study run never waits forever.

Every answer a run waits for — the cluster's workers and their threads, the warming of its
workers, each task's result once it is done — comes within :data:`ANSWER_TIMEOUT_S` or the
run stops with a :class:`~gaitscope.study._file.StudyError` that names the scheduler's
address and what did not come (the command line prints it as one line, the app as the job's
error), not a traceback and not a hang.

The tasks themselves may take any time (an hour-long recording), so the wait for their
completions has no limit of its own: :class:`SchedulerWatch` asks the scheduler every
:data:`WATCH_S` whether it is there and how many workers it has, and stops the wait when it
has not answered for :data:`ANSWER_TIMEOUT_S` (stopped, unreachable, its event loop stuck) or
has had no worker for :data:`NO_WORKERS_S` (a remote cluster whose workers are gone: its
tasks would wait for a worker forever). The recordings not finished then stay pending: a
later run computes only them.
"""

from __future__ import annotations

import threading
import time
from collections.abc import Callable
from typing import Any

from gaitscope.study._file import StudyError

#: Seconds a run waits for any one answer of the scheduler or its workers before it stops.
ANSWER_TIMEOUT_S = 60.0
#: Seconds a run goes on while its scheduler has no worker before it stops.
NO_WORKERS_S = 120.0
#: Seconds between two questions of :class:`SchedulerWatch` to the scheduler.
WATCH_S = 2.0


def scheduler_address(client: Any) -> str:
    """The address of ``client``'s scheduler (``tcp://host:port``, ``inproc://…``)."""
    address = getattr(getattr(client, "scheduler", None), "address", None)
    return str(address) if address else "(address unknown)"


def not_answering(client: Any, what: str, seconds: float) -> StudyError:
    """The error of a run whose scheduler did not give ``what`` within ``seconds``."""
    return StudyError(
        f"the Dask scheduler at {scheduler_address(client)} did not answer within "
        f"{seconds:g} s ({what}); is it running, reachable and not overloaded? The "
        "recordings not finished stay pending: run the study again"
    )


def within(client: Any, what: str, call: Callable[..., Any], *args: Any, **kwargs: Any) -> Any:
    """``call(*args, **kwargs)``, one of ``client``'s blocking methods (they all take Dask's
    ``callback_timeout``), limited to :data:`ANSWER_TIMEOUT_S`.

    Raises
    ------
    StudyError
        Naming the scheduler and ``what`` when it did not answer in time or the connection
        to it is lost.
    """
    try:
        return call(*args, callback_timeout=ANSWER_TIMEOUT_S, **kwargs)
    except TimeoutError:
        raise not_answering(client, what, ANSWER_TIMEOUT_S) from None
    except OSError as exc:  # distributed's CommClosedError: the connection is lost
        raise StudyError(
            f"lost the connection to the Dask scheduler at {scheduler_address(client)} "
            f"({what}: {type(exc).__name__}: {exc}); the recordings not finished stay "
            "pending: run the study again"
        ) from None


def worker_threads(client: Any) -> dict[str, int]:
    """The threads of each of the scheduler's workers (address → count; ``Client.nthreads``:
    every worker, whatever Dask's version, a few bytes each), within :data:`ANSWER_TIMEOUT_S`."""
    return dict(within(client, "telling its workers", client.nthreads))


class SchedulerWatch:
    """While a run waits for its tasks, a daemon thread asks the scheduler every
    :data:`WATCH_S` for its workers; when the scheduler has not answered for
    :data:`ANSWER_TIMEOUT_S` (or the client lost it) or has had no worker for
    :data:`NO_WORKERS_S`, :attr:`problem` says so (a :class:`StudyError`) and ``stop()`` is
    called once, to end the wait. Use as a context manager around the wait."""

    def __init__(self, client: Any, stop: Callable[[], None]) -> None:
        self._client = client
        self._stop = stop
        self._finished = threading.Event()
        self.problem: StudyError | None = None

    def __enter__(self) -> SchedulerWatch:
        threading.Thread(target=self._watch, name="gaitscope-study-watch", daemon=True).start()
        return self

    def __exit__(self, *exc: object) -> None:
        self._finished.set()  # the thread notices within WATCH_S; the run need not wait

    def _watch(self) -> None:
        answered = with_workers = time.monotonic()
        while not self._finished.wait(WATCH_S):
            workers = self._workers()
            now = time.monotonic()
            if workers is not None:
                answered = now
                if workers > 0:
                    with_workers = now
            if now - answered > ANSWER_TIMEOUT_S:
                asked = "its workers, asked while the tasks run"
                self._report(not_answering(self._client, asked, ANSWER_TIMEOUT_S))
                return
            if now - with_workers > NO_WORKERS_S:
                self._report(StudyError(
                    f"the Dask scheduler at {scheduler_address(self._client)} has had no "
                    f"worker for {NO_WORKERS_S:g} s: nothing can run the study's "
                    "tasks; the recordings not finished stay pending: start workers and "
                    "run the study again"
                ))  # fmt: skip
                return

    def _workers(self) -> int | None:
        """The scheduler's number of workers; None when it did not answer (in time)."""
        if self._client.status != "running":  # reconnecting, or closed
            return None
        try:
            threads = self._client.nthreads(callback_timeout=WATCH_S * 5)
        except Exception:  # no answer (in time): counted against ANSWER_TIMEOUT_S
            return None
        return len(threads)

    def _report(self, problem: StudyError) -> None:
        if self._finished.is_set():
            return
        self.problem = problem
        self._stop()

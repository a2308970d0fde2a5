"""The processing pool's order: the longest task first, from a static cost estimate.

:func:`~gaitscope.pipeline.process` runs each unit's calibration, then every (unit, algorithm),
as tasks of one pool. In submission order (a FIFO pool) the trunk — the longest calibration
and the longest algorithms (EKF, double KF) — came last, and one worker idled while the other
finished the trunk's EKF (0.15-0.3 s of a 1-hour recording). :class:`LongestFirst` hands the
workers the ready task with the largest estimate first (the longest-processing-time-first
rule), so that the workers finish together.

The estimates are the thread CPU each built-in algorithm took per sample and per input axis
(acc, gyr and mag axes of the unit, as the recording has them), warm, on a simulated 1-hour
200 Hz GaitWatch recording; only their order matters. A calibration's priority is its own
estimate plus its unit's longest algorithm (the path it starts). The order changes nothing a
task computes: every task is independent of the others that may run beside it.
"""

from __future__ import annotations

import heapq
import itertools
import threading
from collections.abc import Callable, Iterable
from concurrent.futures import Executor, Future
from typing import Any, TypeVar

from gaitscope._threads import InlineExecutor

T = TypeVar("T")

#: Thread CPU in ns per sample and per input axis of the built-in algorithms (warm).
ALGORITHM_COST_NS: dict[str, float] = {
    "acc": 1.4,
    "gyro": 3.0,
    "int": 0.5,
    "hpf": 12.7,
    "kf": 8.0,
    "gated_kf": 25.0,
    "mag": 4.7,
    "double_kf": 10.6,
    "ekf": 26.0,
    "kf3": 51.0,
    "madgwick": 11.0,
    "mahony": 10.0,
    "complementary": 17.0,
    "vqf": 39.0,
    "offline_vqf": 91.0,
    "vqf_magref": 38.0,
    "offline_vqf_magref": 90.0,
}
#: The estimate for an algorithm the table does not list (a plugin), ns per sample and axis.
DEFAULT_ALGORITHM_COST_NS = 10.0
#: A unit's calibration (and spike masks, rest bias, inputs), ns per sample and axis.
CALIBRATION_COST_NS = 5.0
#: A unit's moving mask (the plausibility checks' running statistics), ns per sample and axis.
MOVING_MASK_COST_NS = 1.6


def algorithm_cost(name: str, n_axes: int, n_samples: int) -> float:
    """Estimated thread CPU (ns) of algorithm ``name`` on a unit of ``n_axes`` input axes."""
    return ALGORITHM_COST_NS.get(name, DEFAULT_ALGORITHM_COST_NS) * n_axes * n_samples


def moving_mask_cost(n_axes: int, n_samples: int) -> float:
    """Estimated thread CPU (ns) of a unit's moving mask."""
    return MOVING_MASK_COST_NS * n_axes * n_samples


def calibration_priority(algorithms: Iterable[str], n_axes: int, n_samples: int) -> float:
    """A calibration's priority: its estimate and that of the longest algorithm it enables."""
    longest = max((algorithm_cost(a, n_axes, n_samples) for a in algorithms), default=0.0)
    return CALIBRATION_COST_NS * n_axes * n_samples + longest


class LongestFirst(Executor):
    """Runs the submitted tasks on ``pool``, the one with the largest priority first.

    Every :meth:`submit_costed` queues the task and one job on ``pool``; each job runs the
    queued task of largest priority (equal priorities in submission order). On an inline
    executor each task therefore runs when it is submitted, as before.
    """

    def __init__(self, pool: Executor) -> None:
        self._pool = pool
        self._queue: list[tuple[float, int, Future[Any], Callable[..., Any], tuple[Any, ...]]] = []
        self._lock = threading.Lock()
        self._order = itertools.count()

    def submit_costed(self, priority: float, fn: Callable[..., T], /, *args: Any) -> Future[T]:
        """Queue ``fn(*args)``; the workers take the ready task of largest ``priority`` first."""
        future: Future[T] = Future()
        entry = (-priority, next(self._order), future, fn, args)
        with self._lock:
            heapq.heappush(self._queue, entry)
        try:
            self._pool.submit(self._run_next)
        except BaseException:  # the pool is shut down (no job will run this task), or an
            # inline task's Ctrl-C
            with self._lock:
                left = [e for e in self._queue if e is not entry]
                if len(left) < len(self._queue):  # not run: no job will take it
                    self._queue[:] = left
                    heapq.heapify(self._queue)
                    future.cancel()
            raise
        return future

    @property
    def inline(self) -> bool:
        """Whether the tasks run in the submitting thread (an inline pool): nothing runs
        beside the caller."""
        return isinstance(self._pool, InlineExecutor)

    def submit(self, fn: Callable[..., T], /, *args: Any, **kwargs: Any) -> Future[T]:
        """Queue ``fn`` with priority 0 (after every costed task that is waiting)."""
        return self.submit_costed(0.0, lambda: fn(*args, **kwargs))

    def _run_next(self) -> None:
        with self._lock:
            _, _, future, fn, args = heapq.heappop(self._queue)
        if not future.set_running_or_notify_cancel():
            return
        try:
            result = fn(*args)
        except BaseException as exc:  # kept in the future, as a pool's worker keeps it
            future.set_exception(exc)
            if not isinstance(exc, Exception):  # Ctrl-C, SystemExit: not held back either
                raise
        else:
            future.set_result(result)

    def shutdown(self, wait: bool = True, *, cancel_futures: bool = False) -> None:
        if cancel_futures:  # the pool's jobs would be cancelled: cancel their tasks too
            with self._lock:
                for _, _, future, _, _ in self._queue:
                    future.cancel()
        self._pool.shutdown(wait=wait, cancel_futures=cancel_futures)

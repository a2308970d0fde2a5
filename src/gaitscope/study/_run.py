"""Running a study on Dask (``dask.distributed``): a local cluster by default, or any
existing scheduler; the same code path for both.

One Dask task per recording, or per few recordings in a large study
(:func:`gaitscope.study._task.run_recordings`, cut by :func:`batches`: a Dask task's own
cost shared), submitted with a key naming its first recording and its inputs. The workers
write the results; the client receives only each recording's small outcome. A worker that
dies mid-task has its task re-run elsewhere by the scheduler
(``distributed.scheduler.allowed-failures``); since results are written atomically and the
outcome last, a recording is recorded once (one of a batch may be computed twice: done
before its worker died, then again with the rest of the batch, to the same files). A task
that still ends without its outcomes (its workers kept dying, it was cancelled) is decided
recording by recording from the output folder (:func:`run_tasks`): nothing written is
reported lost, and the rest of a batch is computed one recording per task.
"""

from __future__ import annotations

import contextlib
import os
import threading
import time
from collections.abc import Callable, Iterator, Mapping
from dataclasses import dataclass, field
from typing import Any

from gaitscope.study._file import StudyError
from gaitscope.study._plan import StudyPlan, Task, meta_name, plan_study, status_of
from gaitscope.study._results import Lost, write_results
from gaitscope.study._scheduler import (
    ANSWER_TIMEOUT_S,
    SchedulerWatch,
    scheduler_address,
    worker_threads,
)
from gaitscope.study._store import Store
from gaitscope.study._task import run_recordings
from gaitscope.study._warm import warm_workers

#: Folder of the per-recording summary parts of an earlier layout (the summary rows now live
#: in the recordings' outcomes).
LEGACY_SUMMARIES = "summaries"

#: Seconds to wait for a scheduler given by address before saying it is unreachable.
CONNECT_TIMEOUT_S = 5.0
#: Seconds a local cluster may take to close (its worker processes ending) before the run
#: says so.
LOCAL_CLUSTER_TIMEOUT_S = 120.0


@dataclass
class RunReport:
    """What a run did.

    Attributes
    ----------
    submitted
        Recordings computed in this run (ids).
    outcomes
        Their outcomes, in completion order.
    lost
        Recordings whose task produced no outcome (e.g. its worker kept dying).
    plan
        The study's plan after the run (statuses as now on disk).
    results
        What :func:`~gaitscope.study._results.write_results` wrote.
    seconds
        Wall time of the run (cluster start included).
    dashboard
        The Dask dashboard's address (None without one).
    """

    submitted: list[str] = field(default_factory=list)
    outcomes: list[dict[str, Any]] = field(default_factory=list)
    lost: list[Lost] = field(default_factory=list)
    plan: StudyPlan | None = None
    results: dict[str, Any] = field(default_factory=dict)
    seconds: float = 0.0
    dashboard: str | None = None

    @property
    def failed(self) -> int:
        """Recordings failed now (in this run or before, with the same inputs) or lost."""
        return int(self.results.get("failures", 0))


#: Dask settings of the local cluster a study creates: its periodic housekeeping made rarer.
#: An idle 2-worker cluster used 14 % of a core with Dask's defaults (a 20 ms event-loop
#: tick in every process, work stealing every 100 ms, a system monitor every 0.5 s, a
#: memory monitor every 0.1 s) and 8 % with these (2026-12-24, loaded machine): CPU the
#: workers get back when they fill the cores. The tasks are queued on the scheduler and
#: handed to workers as they free up, so stealing has nothing to balance; the memory
#: monitor still pauses or restarts a worker over its limits, within 1 s. The workers'
#: statistical profiler (the dashboard's Profile page) is off: every 10 ms it stopped the
#: running recording to walk its stack, ≈ 130 µs a time at load 12 (2026-12-24, measured
#: beside a recording's analysis: about 3 % of it). A worker holds only the task it runs
#: (``worker-saturation`` 1.0; Dask's 1.1 sends a single-threaded worker a second one to hold
#: queued): Dask counts a worker's death against every task it holds, so a task queued behind
#: one that kills its worker would be given up with it (``allowed-failures``) without ever
#: having run; the next task then waits for the scheduler's reply once per task (a batch of
#: up to 16 recordings). A worker whose process died (a recording killed it) and that its
#: nanny restarts has 120 s to be back (``lost-worker-timeout``; Dask's 15 s), past which the
#: cluster closes the nanny for good: at load ~25 (2026-12-25) restarts took longer, a
#: 1-worker cluster was left with no worker and its run waited for one (forever, before
#: :class:`~gaitscope.study._scheduler.SchedulerWatch`; then it stopped after 120 s).
LOCAL_CLUSTER_CONFIG: dict[str, Any] = {
    "distributed.deploy.lost-worker-timeout": "120s",
    "distributed.admin.tick.interval": "1s",
    "distributed.scheduler.work-stealing": False,
    "distributed.admin.system-monitor.interval": "5s",
    "distributed.worker.memory.monitor-interval": "1s",
    "distributed.worker.profile.enabled": False,
    "distributed.scheduler.worker-saturation": 1.0,
}


def _task_key(batch: list[Task]) -> str:
    first = batch[0]
    more = f"+{len(batch) - 1}" if len(batch) > 1 else ""
    return f"gaitscope-study-{first.rid}-{first.key}{more}"


#: Most recordings run in one Dask task (:func:`batches`): 16 share a task's ≈ 5.7 ms (a
#: 1-worker cluster, the benchmark's outcome-sized tasks), 0.55 ms of scheduling per
#: recording against 0.81 ms with 8 (alternating, load ≈ 0.8).
MAX_BATCH = 16
#: A batch's recordings hold at most this many bytes together (a batch of 1 may hold more):
#: 16 ten-minute ECnsole recordings (1.24 MB each: ≈ 2 s of work, reported when it ends)
#: fit, three 1-hour ones (7.4 MB each), a 1-hour GaitWatch file (33 MB) runs alone — long
#: recordings gain nothing from sharing a task's few ms, and a batch's recordings are
#: reported when it ends.
BATCH_BYTES = 24 << 20
#: A batch holds at most the remaining recordings / (task slots × this): the batches shrink
#: towards the run's end, the last ones a recording each, so no slot idles while another
#: still has a long batch to finish (a batch is at most half a slot's share of what remains).
BATCHES_PER_SLOT = 2


def batches(tasks: list[Task], slots: int, sizes: list[int] | None = None) -> list[list[Task]]:
    """``tasks`` in order, cut into the Dask tasks of a run: up to :data:`MAX_BATCH`
    recordings each (and :data:`BATCH_BYTES` of their files, ``sizes``) while many
    remain, fewer as the run nears its end (guided self-scheduling: remaining // (``slots``
    × :data:`BATCHES_PER_SLOT`), at least 1).

    A Dask task costs the client, the scheduler and a worker ≈ 1.8 ms whatever it runs
    (2026-12-24, 2-core EPYC: 40 empty tasks in one ``client.map``), 1 % of a 10-minute
    ECnsole recording's processing; a batch of 16 shares it among 16 recordings. A small
    study (fewer than slots × 4 recordings) runs one recording per task, as before."""
    out: list[list[Task]] = []
    i, n, slots = 0, len(tasks), max(1, slots)
    while i < n:
        size = max(1, min(MAX_BATCH, (n - i) // (slots * BATCHES_PER_SLOT)))
        if sizes is not None:
            total, cut = sizes[i], 1
            while cut < size and total + sizes[i + cut] <= BATCH_BYTES:
                total += sizes[i + cut]
                cut += 1
            size = cut
        out.append(tasks[i : i + size])
        i += size
    return out


def file_sizes(tasks: list[Task]) -> list[int]:
    """Each task's recording's size in bytes: from its stamp when planning made one (no stat
    per recording), else read (0 when it cannot be: its task says why)."""
    out = []
    for task in tasks:
        if task.stamp is not None:
            out.append(int(task.stamp[0]))
            continue
        try:
            out.append(os.path.getsize(task.path))
        except OSError:
            out.append(0)
    return out


@contextlib.contextmanager
def open_client(workers: int | None = None, scheduler: str | None = None) -> Iterator[Any]:
    """A Dask client: on ``scheduler`` (an address such as ``tcp://host:8786``), or on a
    local cluster of ``workers`` single-threaded worker processes (default: the CPU count)
    created here, with :data:`LOCAL_CLUSTER_CONFIG`, and closed on exit.

    Raises
    ------
    StudyError
        When the scheduler cannot be reached within :data:`CONNECT_TIMEOUT_S`, or the local
        cluster does not close within :data:`LOCAL_CLUSTER_TIMEOUT_S`.
    """
    import dask
    from distributed import Client, LocalCluster

    if scheduler is not None:
        _probe(scheduler)
        try:
            client = Client(scheduler, timeout=CONNECT_TIMEOUT_S, set_as_default=False)
        except (OSError, TimeoutError, ValueError) as exc:
            raise StudyError(
                f"cannot reach the Dask scheduler at {scheduler} within {CONNECT_TIMEOUT_S:g} s "
                f"({type(exc).__name__}: {exc}); is `dask scheduler` running there?"
            ) from None
        try:
            yield client
        finally:
            client.close()
        return
    n = workers or default_workers()
    if n < 1:
        raise StudyError(f"--workers must be at least 1; got {n}")
    with dask.config.set(LOCAL_CLUSTER_CONFIG), contextlib.ExitStack() as stack:
        cluster = LocalCluster(
            n_workers=n,
            threads_per_worker=1,
            processes=True,
            dashboard_address=":0",
            silence_logs=40,  # logging.ERROR: a worker's death is reported by the study
        )
        stack.enter_context(_closed_in_time(cluster))
        client = stack.enter_context(Client(cluster, set_as_default=False))
        yield client


@contextlib.contextmanager
def _closed_in_time(cluster: Any) -> Iterator[None]:
    """Close a local cluster on leaving, within :data:`LOCAL_CLUSTER_TIMEOUT_S` (Dask's own
    close waits without a limit for its worker processes to end): a StudyError when it does
    not, unless the block is already raising."""
    try:
        yield
    except BaseException:
        with contextlib.suppress(TimeoutError):
            cluster.close(timeout=LOCAL_CLUSTER_TIMEOUT_S)
        raise
    try:
        cluster.close(timeout=LOCAL_CLUSTER_TIMEOUT_S)
    except TimeoutError:
        raise StudyError(
            f"the local Dask cluster (scheduler {cluster.scheduler_address}) did not close "
            f"within {LOCAL_CLUSTER_TIMEOUT_S:g} s; the results are written"
        ) from None


def _probe(address: str) -> None:
    """Refuse at once an address nothing listens on (a TCP connect, before Dask's retries)."""
    import socket
    from urllib.parse import urlsplit

    parts = urlsplit(address if "://" in address else f"tcp://{address}")
    if parts.scheme not in ("tcp", "tls") or parts.hostname is None:
        return  # other transports (inproc, ucx): left to Dask
    try:
        with socket.create_connection((parts.hostname, parts.port or 8786), CONNECT_TIMEOUT_S):
            pass
    except OSError as exc:
        raise StudyError(
            f"cannot reach the Dask scheduler at {address} ({exc.strerror or exc}); is "
            "`dask scheduler` running there and reachable from this machine?"
        ) from None


def host_threads(client: Any) -> dict[str, int]:
    """Task slots per host: the threads of every Dask worker on it, summed (asked within
    :data:`~gaitscope.study._scheduler.ANSWER_TIMEOUT_S`)."""
    from urllib.parse import urlsplit

    out: dict[str, int] = {}
    for address, threads in worker_threads(client).items():
        host = urlsplit(address).hostname or ""
        out[host] = out.get(host, 0) + int(threads)
    return out


#: Seconds within which a cancel reaches the cluster (the results themselves are handled as
#: each arrives: :func:`run_tasks` waits for completions, it does not poll them).
WAIT_S = 0.2


@dataclass(frozen=True)
class Progress:
    """How far a run is: recordings finished (done, failed or lost) of ``total``, and how
    many of them did not succeed."""

    done: int
    total: int
    failures: int


def default_workers() -> int:
    """Worker processes of a local cluster when none are asked for: the CPU count."""
    return os.cpu_count() or 1


def run_tasks(
    client: Any,
    tasks: list[Task],
    on_done: Callable[[dict[str, Any]], None] | None = None,
    *,
    cancel: threading.Event | None = None,
    on_progress: Callable[[Progress], None] | None = None,
    earlier: Mapping[str, Any] | None = None,
) -> tuple[list[dict[str, Any]], list[Lost]]:
    """Submit ``tasks`` and wait for them; outcomes in completion order and the lost ones.

    Each outcome is handled as soon as its task completes (:func:`distributed.as_completed`
    on this client's loop: the same with a local cluster and with ``--scheduler``).
    ``cancel`` set: the tasks not finished yet are cancelled within :data:`WAIT_S` and the
    call returns; the recordings of tasks not started write nothing and stay pending (a
    later run computes only them; a batch already running finishes the recording in hand,
    Dask does not interrupt it, and leaves the rest). ``on_progress`` is called once before
    the first result and after each recording's.

    The wait for completions stops with a :class:`StudyError` naming the scheduler when it
    stops answering, the client loses it, or it has no worker for long
    (:class:`~gaitscope.study._scheduler.SchedulerWatch`); a done task's result comes within
    :data:`~gaitscope.study._scheduler.ANSWER_TIMEOUT_S` or its recordings are decided from
    the output folder. The recordings not finished then stay pending.

    A task that ends without its outcomes (its workers kept dying: ``KilledWorker``; it was
    cancelled while the run goes on; any exception) is decided recording by recording from
    the output folder (:func:`written`): those its worker wrote are reported with their
    outcome, the others of a batch are submitted again one recording per task (so Dask's
    retry limit, ``distributed.scheduler.allowed-failures``, then counts per recording: one
    that kills its worker does not take the rest of its batch with it), and a lone
    recording without an outcome is lost. ``earlier``: recording id → the ``started`` time
    of the outcome on disk before this run (``--force`` recomputes recordings whose outcome
    is current: that one is not this run's).
    """
    from distributed import as_completed

    slots = host_threads(client)
    store = Store(tasks[0].out) if tasks else None
    before = earlier or {}
    outcomes: list[dict[str, Any]] = []
    lost: list[Lost] = []
    failures = 0

    def submit(groups: list[list[Task]]) -> dict[Any, list[Task]]:
        # one graph update for all tasks (a submit each costs the scheduler ~1 ms more per task)
        submitted = client.map(
            run_recordings, groups, host_threads=slots, key=[_task_key(g) for g in groups],
            pure=False,
        )  # fmt: skip
        return dict(zip(submitted, groups, strict=True))

    def progress() -> None:
        if on_progress is not None:
            on_progress(Progress(len(outcomes) + len(lost), len(tasks), failures))

    def finish(outcome: dict[str, Any]) -> None:
        nonlocal failures
        outcomes.append(outcome)
        failures += outcome.get("status") != "done"
        if on_done is not None:
            on_done(outcome)
        progress()

    def lose(task: Task, error: str) -> None:
        nonlocal failures
        lost.append(Lost(task.rid, task.path, error))
        failures += 1
        if on_done is not None:
            on_done({"recording": task.rid, "status": "lost", "duration_s": None, "error": error})
        progress()

    futures = submit(batches(tasks, sum(slots.values()), file_sizes(tasks)))
    progress()
    stop = cancel or threading.Event()
    lock = threading.Lock()

    def unfinished() -> list[Any]:
        with lock:
            return [f for f in futures if not f.done()]

    def recover(group: list[Task], missing: list[Task], error: str) -> None:
        """The ``missing`` recordings of ``group``, whose task returned no outcome for them:
        those written reported, the rest of a batch submitted again one per task."""
        assert store is not None
        unwritten = []
        for task in missing:
            outcome = written(store, task, before.get(task.rid))
            if outcome is not None:  # written before its worker died or the cancel
                finish(outcome)
            else:
                unwritten.append(task)
        if len(group) == 1:
            for task in unwritten:
                lose(task, error)
        elif unwritten and not stop.is_set() and watch.problem is None:  # they stay pending
            # one per task: the retry limit then counts per recording
            again = submit([[t] for t in unwritten])
            with lock:
                if stop.is_set():  # cancelled meanwhile: they stay pending
                    client.cancel(list(again))
                else:
                    futures.update(again)
                    completions.update(again)

    completions = as_completed(list(futures), with_results=False, loop=client.loop)
    # a problem found by the watch empties the completions: the loop below ends at once
    with (
        _cancelling(client, unfinished, cancel),
        SchedulerWatch(client, completions.clear) as watch,
    ):
        for future in completions:
            if stop.is_set() or watch.problem is not None:
                break
            with lock:
                group = futures.pop(future)
            try:
                results = future.result(timeout=ANSWER_TIMEOUT_S)
            except Exception as exc:  # KilledWorker, cancelled: no outcome returned
                future.release()
                if client.status != "running":  # the connection to the scheduler is lost
                    break  # its tasks were cancelled by the client, not computed
                recover(group, group, f"{type(exc).__name__}: {exc}")
                continue
            # the outcomes are on disk and here: a worker dying later must not recompute
            future.release()
            for outcome in results:  # progress reported per recording, batched or not
                finish(outcome)
            returned = {o.get("recording") for o in results}
            if len(returned) < len(group):  # a batch stopped early (its task cancelled)
                missing = [t for t in group if t.rid not in returned]
                recover(group, missing, "its task ended before analysing it")
    if watch.problem is not None:
        # none of its tasks is to run later, on a worker that joins while the study runs again
        with contextlib.suppress(Exception):
            client.cancel(unfinished())
        raise watch.problem
    if client.status != "running" and len(outcomes) + len(lost) < len(tasks):
        raise StudyError(
            f"lost the connection to the Dask scheduler at {scheduler_address(client)} "
            f"after {len(outcomes) + len(lost)} of {len(tasks)} recordings; the others stay "
            "pending: run the study again"
        )
    return outcomes, lost


def written(store: Store, task: Task, earlier_start: Any = None) -> dict[str, Any] | None:
    """The outcome of ``task`` in the output folder, as its worker returned it (without its
    summary rows), when it is done or failed with the task's inputs by planning's rule
    (:func:`gaitscope.study._plan.status_of`: a done outcome counts only with its stride
    part) and is not the one that was there before the run (``earlier_start``: its
    ``started`` time); else None."""
    meta = store.read_json(meta_name(task.rid))
    if status_of(task, meta, store) not in ("done", "failed"):
        return None
    if earlier_start is not None and meta.get("started") == earlier_start:
        return None
    return {k: v for k, v in meta.items() if k != "summary"}


@contextlib.contextmanager
def _cancelling(
    client: Any, unfinished: Callable[[], list[Any]], cancel: threading.Event | None
) -> Iterator[None]:
    """While the block runs, a watcher cancels the ``unfinished()`` futures within
    :data:`WAIT_S` of ``cancel`` being set; the cancelled ones complete at once, which wakes
    the caller's wait for completions. Leaving the block with ``cancel`` set cancels them
    too (the caller may stop at a completion already queued, before the watcher runs)."""
    if cancel is None:
        yield
        return
    finished = threading.Event()

    def watch() -> None:
        while not finished.is_set():
            if cancel.wait(WAIT_S) and not finished.is_set():
                with contextlib.suppress(Exception):  # the run may have ended meanwhile
                    client.cancel(unfinished())
                return

    # not joined at the end: it notices ``finished`` within WAIT_S, the run need not wait
    threading.Thread(target=watch, name="gaitscope-study-cancel", daemon=True).start()
    try:
        yield
    finally:
        finished.set()
        if cancel.is_set():  # the loop may stop before the watcher wakes: cancel here too
            with contextlib.suppress(Exception):
                client.cancel(unfinished())


def run_study(
    plan: StudyPlan,
    *,
    client: Any = None,
    workers: int | None = None,
    scheduler: str | None = None,
    force: bool = False,
    on_start: Callable[[list[Task], str | None], None] | None = None,
    on_done: Callable[[dict[str, Any]], None] | None = None,
    cancel: threading.Event | None = None,
    on_progress: Callable[[Progress], None] | None = None,
) -> RunReport:
    """Run the plan's stale and pending recordings (all with ``force``) and write the tables.

    Parameters
    ----------
    plan
        From :func:`~gaitscope.study.plan_study`.
    client
        An existing Dask client (tests, notebooks); otherwise one is opened with
        :func:`open_client` from ``workers`` / ``scheduler`` and closed at the end.
    on_start
        Called with the tasks and the dashboard address before the first result.
    on_done
        Called with each recording's outcome as it arrives.
    cancel
        Set it (from another thread) to stop: the recordings not finished stay pending and
        the tables are written for what is done (see :func:`run_tasks`).
    on_progress
        Called with a :class:`Progress` before the first result and after each one.
    """
    started = time.perf_counter()
    store = Store(plan.out)
    store.remove_stale_temporaries()  # once per run: the writes do not list folders
    # the summary parts of results written before the summary rows moved into the outcomes:
    # read by nothing, removed once per run
    store.remove_folder(LEGACY_SUMMARIES)
    tasks = plan.todo(force)
    report = RunReport(submitted=[t.rid for t in tasks])
    if tasks:
        with contextlib.ExitStack() as stack:
            if client is None:
                client = stack.enter_context(open_client(workers, scheduler))
            report.dashboard = _dashboard(client)
            warm_workers(client)  # counted in the run, not in its first recordings
            if on_start is not None:
                on_start(tasks, report.dashboard)
            earlier = {r.task.rid: r.meta.get("started") for r in plan.recordings if r.meta}
            report.outcomes, report.lost = run_tasks(
                client, tasks, on_done, cancel=cancel, on_progress=on_progress, earlier=earlier
            )
    elif on_start is not None:
        on_start(tasks, None)
    report.plan = plan_study(plan.study, plan.out)
    report.lost = still_lost(report.lost, report.plan)
    report.results = write_results(report.plan, report.lost)
    report.seconds = time.perf_counter() - started
    return report


def still_lost(lost: list[Lost], plan: StudyPlan) -> list[Lost]:
    """The ``lost`` recordings that have no outcome for their current inputs in ``plan``:
    of a batch lost after some of its recordings were written (its worker died), those are
    done or failed (their outcome is on disk), not lost."""
    finished = {r.task.rid for r in plan.recordings if r.status in ("done", "failed")}
    return [x for x in lost if x.recording not in finished]


def _dashboard(client: Any) -> str | None:
    try:
        link = client.dashboard_link
    except (AttributeError, KeyError):
        return None
    return str(link) if link else None

"""The study machinery's cheaper paths give the same results: stale temporary files are
removed once, at a run's start (not by every write), the summary rows and stride parts are
built column by column as the value-by-value conversion built them, and the workers are
warmed once per run, a worker that cannot run GaitScope being one clear error."""

from __future__ import annotations

import json
import math
import os
import sys
import time
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pyarrow as pa
import pyarrow.parquet as pq
import pytest

from gaitscope._io import TEMP_SUFFIX
from gaitscope.simulate import write_demo_study
from gaitscope.study import load_study, plan_study, run_recording, run_study
from gaitscope.study._file import StudyError
from gaitscope.study._plan import stride_part
from gaitscope.study._store import Store
from gaitscope.study._summary import SUMMARY_STATS, front_values, summary_record
from gaitscope.study._task import analyse_safely
from gaitscope.study._warm import warm_workers


def _stale_temporary(folder: Path, name: str) -> Path:
    """A temporary file as a killed writer leaves it (unlocked, unmodified for 2 minutes)."""
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / f".{name}.ab12cd34{TEMP_SUFFIX}"
    path.write_bytes(b"half a file")
    old = time.time() - 120.0
    os.utime(path, (old, old))
    return path


def test_stale_temporaries_are_removed_at_a_runs_start_not_by_each_write(
    tmp_path: Path,
) -> None:
    study = write_demo_study(tmp_path / "s", 2, duration_s=15.0, seed=7)
    plan = plan_study(load_study(study))
    for r in plan.recordings:  # every recording done: the run below has nothing to compute
        run_recording(r.task)
    out = Path(plan.out)
    rid = plan.recordings[0].task.rid
    leftovers = [
        _stale_temporary(out / "recordings", f"{rid}.json"),
        _stale_temporary(out, "strides.parquet"),
    ]
    # a write does not list its folder any more: the leftovers stay until a run starts
    Store(plan.out).write_json(f"recordings/{rid}.json", {"rewritten": True})
    run_recording(plan.recordings[0].task)
    assert all(p.exists() for p in leftovers)
    leftovers.append(_stale_temporary(out / f"strides/recording={rid}", "part.parquet"))

    report = run_study(plan_study(load_study(study)))
    assert report.submitted == []  # nothing to compute, the folders still cleaned
    assert not any(p.exists() for p in leftovers)
    assert (out / f"recordings/{rid}.json").exists()
    # the parts are gathered in manifest order
    gathered = pq.read_table(out / "strides.parquet").column("recording").to_pylist()
    assert list(dict.fromkeys(gathered)) == [r.task.rid for r in plan.recordings]


# -- the summary rows and stride parts, against the value-by-value conversion ---------------


def _json_float(value: Any) -> Any:
    return None if value is None or not math.isfinite(float(value)) else float(value)


def _summary_by_rows(gait: Any, status: str, error: str, duration_s: float) -> dict[str, Any]:
    """The summary record as it was built from ``Table.rows()``, one value at a time."""
    sides = ("left", "right", "both") if gait is not None else ("",)
    rows = {s: {"side": s, "status": status, "error": error, "duration_s": duration_s}
            for s in sides}  # fmt: skip
    units = {"duration_s": "s"}
    if gait is not None:
        for r in gait.summary.rows():
            if r["side"] not in rows:
                continue
            row = rows[r["side"]]
            for stat in SUMMARY_STATS:
                row[f"{r['parameter']}_{stat}"] = r[stat]
                units[f"{r['parameter']}_{stat}"] = "" if stat in ("n", "cv_pct") else r["unit"]
            units[f"{r['parameter']}_cv_pct"] = "%"
            if r["side"] == "both":
                row[f"{r['parameter']}_si_pct"] = r.get("symmetry_index_pct")
                units[f"{r['parameter']}_si_pct"] = "%"
        for r in gait.overall.rows():
            rows["both"][r["name"]] = r["value"]
            units[r["name"]] = r["unit"]
    names = list(dict.fromkeys(k for row in rows.values() for k in row))
    text = ("side", "status", "error")
    values = [[row.get(n) if n in text else _json_float(row.get(n)) for n in names]
              for row in rows.values()]  # fmt: skip
    return {"columns": names, "units": [units.get(n, "") for n in names], "rows": values}


def _strides_by_values(task: Any, gait: Any) -> pa.Table:
    """A stride part's table with every front value repeated as a list of Python strings."""
    strides = gait.strides.to_arrow()
    front = front_values(task.rid, task.path, task.device, task.sha256, task.columns)
    arrays = [pa.array([v] * strides.num_rows, pa.string()) for v in front.values()]
    fields = [pa.field(k, pa.string()) for k in front] + list(strides.schema)
    return pa.Table.from_arrays(
        arrays + strides.columns, schema=pa.schema(fields, strides.schema.metadata)
    )


def test_summary_rows_and_stride_parts_equal_the_value_by_value_conversion(
    demo_study: Path,
) -> None:
    plan = plan_study(load_study(demo_study))
    # two walks and a corrupt file (the demo's last recordings are unreadable)
    for r in (*plan.recordings[:2], plan.recordings[-1]):
        task = r.task
        analysed = analyse_safely(task)
        record = summary_record(analysed.gait, analysed.status, analysed.error, 15.0)
        expected = _summary_by_rows(analysed.gait, analysed.status, analysed.error, 15.0)
        # the same JSON text: names, units, every float exactly, nulls where not finite
        assert json.dumps(record) == json.dumps(expected)
        outcome = run_recording(task)
        assert outcome["status"] == analysed.status
        if analysed.status != "done":
            assert not (Path(plan.out) / stride_part(task.rid, task.key)).exists()
            continue
        assert len(record["rows"]) == 3 and len(record["columns"]) > 100
        part = pq.ParquetFile(Path(plan.out) / stride_part(task.rid, task.key)).read()
        reference = _strides_by_values(task, analysed.gait)
        assert part.schema.equals(reference.schema, check_metadata=True)
        assert part.to_pandas().equals(reference.to_pandas())  # NaN equal to NaN


def test_summary_rows_of_other_column_sets_each_keep_their_own_names_and_places(
    demo_study: Path,
) -> None:
    """The names and places of a column set are laid out once and reused: recordings whose
    gait tables have other columns (parameters missing on one side, no symmetry index, a
    recording-level value fewer), written one after another, each get their own record."""
    import dataclasses

    import numpy as np

    from gaitscope.gait import Table

    plan = plan_study(load_study(demo_study))
    gait = analyse_safely(plan.recordings[0].task).gait
    summary, overall = gait.summary, gait.overall
    left = summary["side"] == "left"
    some = np.ones(len(left), dtype=bool)
    some[np.flatnonzero(left)[::2]] = False  # every other parameter of the left side gone
    no_si = Table({k: v for k, v in summary.columns.items() if k != "symmetry_index_pct"},
                  summary.units, summary.descriptions, summary.metadata)  # fmt: skip
    fewer = overall.where(np.arange(len(overall)) > 0)

    @dataclasses.dataclass
    class Tables:  # what summary_record reads of a gait result
        summary: Table
        overall: Table

    assert "symmetry_index_pct" in summary and left.any() and len(overall) > 1
    variants = [Tables(summary, overall), Tables(summary.where(some), overall),
                Tables(no_si, fewer), Tables(summary, overall)]  # fmt: skip
    for variant in variants * 2:
        record = summary_record(variant, "done", "", 600.0)
        assert json.dumps(record) == json.dumps(_summary_by_rows(variant, "done", "", 600.0))
    names = [summary_record(v, "done", "", 600.0)["columns"] for v in variants]
    # the left side's gaps move its parameters after the right side's; fewer columns
    assert names[1] != names[0] and sorted(names[1]) == sorted(names[0])
    assert len(names[2]) < len(names[0]) and names[3] == names[0]


# -- warming the workers ----------------------------------------------------------------------


def _break_an_import() -> None:
    sys.modules["gaitscope.exports"] = None  # type: ignore[assignment]  # import: ModuleNotFoundError


def _claim_another_version() -> None:
    import gaitscope.study._warm as warm

    warm.__version__ = "0.0.0-other"  # type: ignore[attr-defined]


@pytest.fixture
def own_client() -> Iterator[Any]:
    """A client of a 1-worker cluster of its own (its worker is broken by the test)."""
    from distributed import Client, LocalCluster

    with (
        LocalCluster(n_workers=1, threads_per_worker=1, processes=True,
                     dashboard_address=":0", silence_logs=40) as cluster,
        Client(cluster, set_as_default=False) as client,
    ):  # fmt: skip
        client.wait_for_workers(1, timeout=120)
        yield client


def test_warm_up_returns_each_workers_seconds(client: Any) -> None:
    seconds = warm_workers(client)
    assert sorted(seconds) == sorted(client.scheduler_info()["workers"])
    assert all(0.0 <= s < 60.0 for s in seconds.values())


def test_a_worker_that_cannot_run_gaitscope_is_one_clear_error_before_any_work(
    tmp_path: Path, own_client: Any
) -> None:
    study = write_demo_study(tmp_path / "s", 2, duration_s=15.0, seed=8)
    own_client.run(_break_an_import)
    worker = next(iter(own_client.scheduler_info()["workers"]))
    with pytest.raises(StudyError) as caught:
        run_study(plan_study(load_study(study)), client=own_client)
    message = str(caught.value)
    assert worker in message and "ModuleNotFoundError" in message
    assert "gaitscope.exports" in message
    assert "install the same GaitScope on every worker" in message
    assert not (tmp_path / "s" / "results" / "recordings").exists()  # no recording run

    own_client.restart()
    own_client.run(_claim_another_version)
    with pytest.raises(StudyError, match=r"runs GaitScope 0\.0\.0-other, this machine"):
        warm_workers(own_client)


def _tick_interval() -> Any:
    import dask

    return dask.config.get("distributed.admin.tick.interval")


def _profiling(dask_worker: Any) -> bool:
    return "profile" in dask_worker.periodic_callbacks


def _stealing(dask_scheduler: Any) -> bool:
    return "stealing" in dask_scheduler.extensions


def test_the_local_cluster_of_a_study_runs_its_housekeeping_rarely() -> None:
    """The local cluster a study creates: no work stealing, a 1 s event-loop tick in the
    workers, no statistical profiler sampling the running task (Dask's defaults: stealing
    every 100 ms, a 20 ms tick in every process, a stack sample every 10 ms)."""
    from gaitscope.study._run import open_client

    with open_client(1) as client:
        assert set(client.run(_tick_interval).values()) == {"1s"}
        assert client.run_on_scheduler(_stealing) is False
        assert set(client.run(_profiling).values()) == {False}


def test_summary_parts_of_the_earlier_layout_are_removed_once_per_run_not_by_each_write(
    tmp_path: Path,
) -> None:
    """The ``summaries/`` folder of results written before the summary rows moved into the
    outcomes is read by nothing: a run removes it once, at its start; a recording's write
    does not look at it."""
    study = write_demo_study(tmp_path / "s", 2, duration_s=15.0, seed=8)
    plan = plan_study(load_study(study))
    out = Path(plan.out)
    rid = plan.recordings[0].task.rid
    old_part = out / f"summaries/recording={rid}/0123456789abcdef-0123456789abcdef.parquet"
    old_part.parent.mkdir(parents=True)
    old_part.write_bytes(b"a summary part of the earlier layout")
    for r in plan.recordings:
        run_recording(r.task)
    assert old_part.exists()  # the writes left it
    report = run_study(plan_study(load_study(study)))
    assert report.submitted == []  # nothing to compute, the folder still removed
    assert not (out / "summaries").exists()
    assert (out / f"recordings/{rid}.json").exists()


@pytest.mark.skipif(not Path("/proc/self/fd").is_dir(), reason="needs /proc to name descriptors")
def test_a_recording_flushes_its_parts_data_only_before_its_outcome_is_written(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """One flush per recording: the part's data, before its rename and before the outcome is
    written. Neither the part's folder entry nor the outcome is flushed: after a power cut
    the recording is pending again when either is lost (planning trusts an outcome only
    with its part under its name, and reads an outcome that is not whole JSON as none:
    the two tests below)."""
    study = write_demo_study(tmp_path / "s", 1, duration_s=15.0, seed=9)
    task = plan_study(load_study(study)).recordings[0].task
    analysed = analyse_safely(task)
    out = Path(task.out)
    outcome = out / f"recordings/{task.rid}.json"
    real_fsync = os.fsync
    flushed: list[tuple[str, bool]] = []  # (what, outcome already under its name)

    def fsync(fd: int) -> None:
        flushed.append((os.readlink(f"/proc/self/fd/{fd}"), outcome.exists()))
        real_fsync(fd)

    monkeypatch.setattr(os, "fsync", fsync)
    from gaitscope.study._task import write_recording

    write_recording(task, analysed, started=time.time(), t0=time.perf_counter())
    monkeypatch.undo()
    part_dir = out / f"strides/recording={task.rid}"
    assert len(flushed) == 1
    ((what, outcome_seen),) = flushed
    assert Path(what).parent == part_dir and Path(what).name.endswith(".gaitscope.tmp")
    assert not outcome_seen  # before the outcome took its name
    assert outcome.exists() and (part_dir / f"{task.key}.parquet").exists()


@pytest.mark.skipif(not Path("/proc/self/fd").is_dir(), reason="needs /proc to name descriptors")
def test_a_batch_analyses_its_next_recording_while_a_part_is_flushed(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """The part's flush (a wait on the disk) overlaps the next recording: while the first
    recording's part is being flushed, the batch analyses the second and hands its part
    over; the first outcome is written only once its part is under its name, and the
    batch returns every outcome, written."""
    from gaitscope.study._task import run_recordings

    study = write_demo_study(tmp_path / "s", 2, duration_s=15.0, seed=14)
    tasks = [r.task for r in plan_study(load_study(study)).recordings]
    out = Path(tasks[0].out)
    first_part = out / stride_part(tasks[0].rid, tasks[0].key)
    second_folder = (out / stride_part(tasks[1].rid, tasks[1].key)).parent
    seen: list[bool] = []
    real_fsync = os.fsync

    def fsync(fd: int) -> None:
        if f"recording={tasks[0].rid}" in os.readlink(f"/proc/self/fd/{fd}") and not seen:
            deadline = time.monotonic() + 20.0  # the first part's flush, held until the
            while time.monotonic() < deadline:  # second recording's part is being written
                if second_folder.is_dir() and any(second_folder.iterdir()):
                    break
                time.sleep(0.01)
            seen.append(second_folder.is_dir() and any(second_folder.iterdir()))
            seen.append((out / f"recordings/{tasks[0].rid}.json").exists())
        real_fsync(fd)

    monkeypatch.setattr(os, "fsync", fsync)
    outcomes = run_recordings(tasks)
    monkeypatch.undo()
    assert seen == [True, False]  # the next recording went on; the first outcome waited
    assert [o["status"] for o in outcomes] == ["done", "done"]
    assert [o["recording"] for o in outcomes] == [t.rid for t in tasks]
    assert first_part.exists()
    assert all((out / f"recordings/{t.rid}.json").exists() for t in tasks)


def test_a_batch_that_fails_midway_ends_with_the_outcomes_in_hand_written(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """A bug raised by a batch's second write (no output folder) while the first part is
    still being flushed on a slow disk: the task ends with the first outcome written (not
    left to the part's writer after the task), so the client finds that recording done."""
    import dataclasses

    from gaitscope.study._task import run_recordings

    study = write_demo_study(tmp_path / "s", 2, duration_s=15.0, seed=15)
    tasks = [r.task for r in plan_study(load_study(study)).recordings]
    broken = dataclasses.replace(tasks[1], out=None)  # type: ignore[arg-type]
    real_fsync = os.fsync

    def slow(fd: int) -> None:
        time.sleep(0.5)
        real_fsync(fd)

    monkeypatch.setattr(os, "fsync", slow)
    with pytest.raises(AttributeError):
        run_recordings([tasks[0], broken])
    monkeypatch.undo()
    assert (Path(tasks[0].out) / f"recordings/{tasks[0].rid}.json").exists()
    assert plan_study(load_study(study)).recordings[0].status == "done"


def test_a_batch_whose_outcome_cannot_be_written_ends_with_no_write_pending(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """The first recording's outcome meets a full disk on the part's writer while the next
    recordings' parts are still being flushed: the batch raises the full disk only once
    every outcome it handed over is written, so nothing is written behind the client's
    back after the task ended (the client then decides each recording from the disk)."""
    from gaitscope.exceptions import OutputError
    from gaitscope.study import _store
    from gaitscope.study._task import run_recordings

    study = write_demo_study(tmp_path / "s", 3, duration_s=15.0, seed=14)
    tasks = [r.task for r in plan_study(load_study(study)).recordings]
    out = Path(tasks[0].out)
    real = _store.Store.write_bytes

    def full_then_slow(self: Any, name: str, data: Any, **kw: Any) -> Any:
        if name == f"recordings/{tasks[0].rid}.json":
            raise OutputError(out / name, "cannot be written (no space left on the disk)")
        if name.startswith("strides/") and tasks[0].rid not in name:
            time.sleep(0.6)  # the later parts' flushes are slow
        return real(self, name, data, **kw)

    monkeypatch.setattr(_store.Store, "write_bytes", full_then_slow)
    with pytest.raises(OutputError, match="no space left"):
        run_recordings(tasks)
    at_return = sorted(p.relative_to(out).as_posix() for p in out.rglob("*") if p.is_file())
    time.sleep(1.5)
    later = sorted(p.relative_to(out).as_posix() for p in out.rglob("*") if p.is_file())
    assert later == at_return  # no outcome or part written after the task ended
    outcomes = {p for p in at_return if p.startswith("recordings/")}
    assert f"recordings/{tasks[0].rid}.json" not in outcomes
    for task in tasks[1:]:  # a later recording analysed has its outcome beside its part
        has_part = any(p.startswith(f"strides/recording={task.rid}/") for p in at_return)
        assert has_part == (f"recordings/{task.rid}.json" in outcomes)


def _done_study(tmp_path: Path, n: int = 2) -> tuple[Path, Any]:
    study = write_demo_study(tmp_path / "s", n, duration_s=15.0, seed=11)
    plan = plan_study(load_study(study))
    for r in plan.recordings:
        assert run_recording(r.task)["status"] == "done"
    return study, plan


def test_an_outcome_whose_stride_part_was_lost_is_pending_and_recomputed(
    tmp_path: Path,
) -> None:
    """A power cut that kept a recording's outcome but not its part's name (the part's folder
    entry is not flushed): the recording is pending, not done with its strides missing."""
    study, plan = _done_study(tmp_path)
    lost, kept = (r.task for r in plan.recordings)
    part = Path(plan.out) / stride_part(lost.rid, lost.key)
    part.unlink()
    again = plan_study(load_study(study))
    assert [r.status for r in again.recordings] == ["pending", "done"]
    report = run_study(again)
    assert report.submitted == [lost.rid]
    assert part.exists()
    gathered = pq.read_table(Path(plan.out) / "strides.parquet").column("recording")
    assert set(gathered.to_pylist()) == {lost.rid, kept.rid}


def test_an_outcome_cut_short_or_with_zeroed_blocks_leaves_its_recording_pending(
    tmp_path: Path,
) -> None:
    """What a power cut can leave of an outcome whose data were not flushed: nothing, an
    empty file, any prefix of it, or its size with blocks of zeros; each is no outcome."""
    study, plan = _done_study(tmp_path, 1)
    task = plan.recordings[0].task
    path = Path(plan.out) / f"recordings/{task.rid}.json"
    whole = path.read_bytes()
    assert len(whole) > 4096  # the summary rows: more than one block
    torn = [whole[:cut] for cut in range(0, len(whole), 97)]
    torn += [whole[:-1], b"\0" * len(whole), b"\0" * 4096 + whole[4096:]]
    torn += [whole[:4096] + b"\0" * (len(whole) - 4096)]
    for data in torn:
        path.write_bytes(data)
        assert plan_study(load_study(study)).recordings[0].status == "pending", len(data)
    path.write_bytes(whole)
    assert plan_study(load_study(study)).recordings[0].status == "done"


def test_a_part_that_cannot_be_written_makes_its_recording_failed_with_the_reason(
    tmp_path: Path,
) -> None:
    """The part is written on a thread of its own while the summary rows are built: a part
    the system refuses (its folder's name taken by a file) still makes the recording failed
    with the reason, its summary the failed one, and no part."""
    study = write_demo_study(tmp_path / "s", 1, duration_s=15.0, seed=12)
    task = plan_study(load_study(study)).recordings[0].task
    blocker = Path(task.out) / f"strides/recording={task.rid}"
    blocker.parent.mkdir(parents=True)
    blocker.write_text("not a folder")
    outcome = run_recording(task)
    assert outcome["status"] == "failed"
    assert "is a file, not a folder" in outcome["error"]
    meta = json.loads((Path(task.out) / f"recordings/{task.rid}.json").read_text())
    assert meta["status"] == "failed" and meta["summary"]["rows"][0][:2] == ["", "failed"]
    assert len(meta["summary"]["rows"]) == 1
    assert plan_study(load_study(study)).counts()["failed"] == 1


def test_writing_a_recording_leaves_another_writers_temporary_part_alone(tmp_path: Path) -> None:
    """Two writers of one recording (a cancelled batch finishing it while it runs again
    alone): the first to finish removes the recording's older parts, not the other's part
    in the making (its rename would fail, and the recording be failed)."""
    _, plan = _done_study(tmp_path, 1)
    task = plan.recordings[0].task
    folder = (Path(plan.out) / stride_part(task.rid, task.key)).parent
    in_the_making = folder / f".{task.key}.parquet.abcd1234.gaitscope.tmp"
    in_the_making.write_bytes(b"half a part")
    older = folder / "0123456789abcdef-0123456789abcdef.parquet"
    older.write_bytes(b"another key's part")
    assert run_recording(task)["status"] == "done"
    assert in_the_making.exists() and not older.exists()


def _rewrite_keeping_size_and_mtime(path: Path) -> None:
    data = bytearray(path.read_bytes())
    st = path.stat()
    i = len(data.rstrip(b"\r\n")) - 1  # the last value's last digit (a sensor's, not time)
    assert data[i : i + 1].isdigit()
    data[i : i + 1] = b"9" if data[i : i + 1] != b"9" else b"8"
    path.write_bytes(bytes(data))
    os.utime(path, ns=(st.st_atime_ns, st.st_mtime_ns))


def test_a_task_takes_its_planned_hash_while_its_file_keeps_its_stamp(tmp_path: Path) -> None:
    """The reader does not hash the recording again in its task: the hash planning made is
    taken while the file's stamp (size, modification and change times, inode) is the one it
    was hashed with. A file rewritten since — even keeping its size and modification time,
    as ``cp -p`` or ``touch -r`` do — is hashed again and refused."""
    import dataclasses

    from gaitscope.exceptions import GaitScopeError
    from gaitscope.readers import file_stamp
    from gaitscope.study import analyse_recording

    study = write_demo_study(tmp_path / "s", 1, duration_s=15.0, seed=13)
    task = plan_study(load_study(study)).recordings[0].task
    path = Path(task.path)
    st = path.stat()
    assert task.stamp == (st.st_size, st.st_mtime_ns, st.st_ctime_ns, st.st_ino)
    assert task.stamp is not None and list(task.stamp) == file_stamp(path)
    # a hash that is not the file's, with the file's stamp: taken as given (not read again)
    other = dataclasses.replace(task, sha256="0" * 64)
    analyse_recording(other)
    with pytest.raises(GaitScopeError, match="the file changed since the study was planned"):
        analyse_recording(dataclasses.replace(other, stamp=None))  # hashed: refused
    _rewrite_keeping_size_and_mtime(path)  # the content changed, size and mtime did not
    assert path.stat().st_mtime_ns == st.st_mtime_ns and path.stat().st_size == st.st_size
    with pytest.raises(GaitScopeError, match="the file changed since the study was planned"):
        analyse_recording(task)  # its change time moved: hashed again, refused


def test_a_file_hashed_again_while_planning_gives_its_task_no_stamp(tmp_path: Path) -> None:
    """The hash cache's stamp belongs to the hash it was made with: a file rewritten between
    its hashing and its task's making (a copy in progress) is hashed again by the cache, and
    the task, holding the first hash, must not get the new stamp (its reader would take the
    old hash for the new content)."""
    from gaitscope.readers import file_stamp
    from gaitscope.study._hashes import HashCache

    path = tmp_path / "walk.bin"
    path.write_bytes(b"first content")
    cache = HashCache()
    first = cache.sha256(str(path))
    assert cache.stamp(str(path), first) is not None
    path.write_bytes(b"other content")
    second = cache.sha256(str(path))  # the file changed: hashed again
    assert second != first
    assert cache.stamp(str(path), first) is None
    assert cache.stamp(str(path), second) == tuple(file_stamp(path))

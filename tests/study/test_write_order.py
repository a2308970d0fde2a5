"""A recording's files are written in the order a power cut or a failure needs: its stride
part flushed and under its name before its outcome, the outcome written by the part's writer
while the batch analyses its next recording, every outcome in hand written before a batch
ends, and a part or outcome that cannot be written said so without losing the others."""

from __future__ import annotations

import json
import os
import time
from pathlib import Path
from typing import Any

import pyarrow.parquet as pq
import pytest

from gaitscope.simulate import write_demo_study
from gaitscope.study import load_study, plan_study, run_recording, run_study
from gaitscope.study._plan import stride_part
from gaitscope.study._task import analyse_safely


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

"""Killing a run (SIGKILL) loses at most the recordings in flight; a worker dying mid-task has
its task re-run elsewhere and every recording is computed and recorded once."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path
from typing import Any

import pyarrow.parquet as pq

from gaitscope.simulate import write_demo_study
from gaitscope.study import load_study, plan_study, run_study
from tests.study.conftest import N_CORRUPT, N_RECORDINGS


def _metas(folder: Path) -> dict[str, dict[str, Any]]:
    return {
        p.stem: json.loads(p.read_text()) for p in sorted((folder / "recordings").glob("*.json"))
    }


def test_sigkill_mid_run_then_resume_recomputes_only_the_missing(
    demo_study: Path, client: Any
) -> None:
    out = demo_study.parent / "results"
    cmd = [sys.executable, "-m", "gaitscope", "study", "run", str(demo_study), "--workers", "2"]
    proc = subprocess.Popen(
        cmd, start_new_session=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL
    )
    try:
        deadline = time.monotonic() + 240
        while time.monotonic() < deadline and proc.poll() is None:
            done = [p for p in (out / "recordings").glob("*.json") if not p.name.startswith(".")]
            if len(done) >= 4:  # complete outcomes (a write in flight is a hidden temporary)
                break
            time.sleep(0.05)
        assert proc.poll() is None, "the run ended before it could be killed"
    finally:
        os.killpg(proc.pid, signal.SIGKILL)  # the command, its scheduler and its workers
        proc.wait()
    before = _metas(out)
    assert 4 <= len(before) < N_RECORDINGS
    plan = plan_study(load_study(demo_study))
    assert plan.counts()["pending"] == N_RECORDINGS - len(before)
    # every file under its final name is complete (atomic writes); partial ones are hidden
    for part in (out / "strides").rglob("*.parquet"):
        if not part.name.startswith("."):
            pq.read_table(part)

    report = run_study(plan, client=client)
    assert sorted(report.submitted) == sorted(
        r.task.rid for r in plan.recordings if r.task.rid not in before
    )
    after = _metas(out)
    for rid, meta in before.items():
        assert after[rid] == meta  # untouched: not computed again
    assert report.plan is not None and report.plan.counts()["pending"] == 0
    assert report.plan.counts()["failed"] == N_CORRUPT


def test_a_worker_dying_mid_task_is_retried_and_computed_once(tmp_path: Path, client: Any) -> None:
    study = write_demo_study(tmp_path / "long", 4, duration_s=240.0, seed=100)
    plan = plan_study(load_study(study))
    pids: dict[str, int] = client.run(os.getpid)
    result: dict[str, Any] = {}
    runner = threading.Thread(target=lambda: result.update(report=run_study(plan, client=client)))
    runner.start()
    busy: list[str] = []
    deadline = time.monotonic() + 120
    while not busy and time.monotonic() < deadline:
        busy = [w for w, keys in client.processing().items() if keys]
        time.sleep(0.02)
    assert busy, "no worker started a task"
    time.sleep(0.2)
    killed_at = time.time()
    os.kill(pids[busy[0]], signal.SIGKILL)
    runner.join(timeout=600)
    report = result["report"]
    assert not report.lost
    recordings = [o["recording"] for o in report.outcomes]
    assert sorted(recordings) == sorted(r.task.rid for r in plan.recordings)  # once each
    assert report.plan.counts()["done"] == 4
    # the killed worker is credited only with tasks it had finished before it died
    # (under load it may finish one between the look at its tasks and the kill)
    by_killed = [o for o in report.outcomes if o["worker"] == busy[0]]
    assert all(o["started"] + o["seconds"] < killed_at for o in by_killed)
    strides = pq.read_table(tmp_path / "long" / "results" / "strides.parquet").to_pandas()
    assert not strides.duplicated(["recording", "side", "stride"]).any()
    client.wait_for_workers(2, timeout=120)


def test_results_of_the_earlier_layout_are_stale_and_recomputed(tmp_path: Path) -> None:
    """An outcome written before the summary rows moved into it (no ``summary``) has no
    summary rows to gather: the recording is stale, and running it again writes them."""
    from gaitscope.study import read_summary, run_recording

    study = write_demo_study(tmp_path / "old", 3, duration_s=15.0, seed=4)
    for r in plan_study(load_study(study)).recordings:
        run_recording(r.task)
    plan = plan_study(load_study(study))
    assert plan.counts()["done"] == 3
    old = plan.recordings[1].task.rid
    meta_file = tmp_path / "old" / "results" / "recordings" / f"{old}.json"
    meta = json.loads(meta_file.read_text())
    del meta["summary"]
    meta_file.write_text(json.dumps(meta))

    plan = plan_study(load_study(study))
    assert [r.status for r in plan.recordings] == ["done", "stale", "done"]
    assert [r.task.rid for r in plan.recordings if r.status in ("stale", "pending")] == [old]
    table = read_summary(plan)
    assert old not in table.column("recording").to_pylist()
    run_recording(plan.recordings[1].task)
    table = read_summary(plan_study(load_study(study)))
    assert table.column("recording").to_pylist().count(old) == 3  # left, right, both

"""Processing jobs: worker threads, progress events (SSE), cancellation, errors as messages."""

from __future__ import annotations

import json
import threading
import time

import pytest

from gaitscope.exceptions import CancelledError, GaitScopeError
from gaitscope.server._jobs import Job, JobRunner
from gaitscope.server._sessions import SessionStore


def _wait(job: Job, timeout: float = 20.0) -> None:
    deadline = time.monotonic() + timeout
    while job.state == "running":
        assert time.monotonic() < deadline, "job did not finish"
        time.sleep(0.01)


def _session(root):
    import gaitscope

    return SessionStore().add(gaitscope.read(root / "walk" / "GaitWatch_test.mat"), "t.mat")


def test_a_job_reports_progress_and_finishes(root) -> None:
    seen: list[float] = []

    def work(job: Job) -> None:
        for k in range(5):
            job.report(k / 5, f"step {k}")
            seen.append(job.fraction)

    job = JobRunner().start(_session(root), work)
    _wait(job)
    snap = job.snapshot()
    assert snap["state"] == "done" and snap["fraction"] == 1.0 and snap["stage"] == "Done"
    assert seen == [0.0, 0.2, 0.4, 0.6, 0.8]


def test_cancel_and_errors(root) -> None:
    runner = JobRunner()
    started = threading.Event()

    def wait_for_cancel(job: Job) -> None:
        started.set()
        assert job.cancel.wait(10)
        raise CancelledError("processing cancelled")

    job = runner.start(_session(root), wait_for_cancel)
    assert started.wait(10)
    runner.cancel_all()
    _wait(job)
    assert job.state == "cancelled" and job.stage == "Cancelled"

    def user_error(_: Job) -> None:
        raise GaitScopeError("right_shank: parameter 'alpha' (KF Alpha) is -1, below the minimum")

    job = runner.start(_session(root), user_error)
    _wait(job)
    assert job.state == "error" and "KF Alpha" in (job.error or "")
    with pytest.raises(GaitScopeError, match="no processing job"):
        runner.get("nope")


def test_unknown_job_over_http(client) -> None:
    assert client.get("/api/jobs/nope").status_code == 404
    assert client.post("/api/jobs/nope/cancel").status_code == 404
    assert client.get("/api/jobs/nope/events").status_code == 404


# -- with the processing pipeline ----------------------------------------------------------------
def _pipeline():
    return pytest.importorskip(
        "gaitscope.pipeline", reason="gaitscope.pipeline is not in the tree yet"
    )


def _events(client, job_id: str) -> list[dict]:
    out = []
    with client.stream("GET", f"/api/jobs/{job_id}/events") as r:
        assert r.headers["content-type"].startswith("text/event-stream")
        for line in r.iter_lines():
            if line.startswith("data: "):
                out.append(json.loads(line[6:]))
    return out


def test_processing_streams_progress_and_gives_the_catalogue(client, gaitwatch) -> None:
    _pipeline()
    sid = gaitwatch["id"]
    config = {
        "units": ["right_shank", "right_thigh"],
        "orientation": {"right_shank": {"kf": {"alpha": 500}}},
    }
    preview = client.post(f"/api/sessions/{sid}/catalogue", json={"config": config})
    assert preview.status_code == 200, preview.text
    job = client.post(f"/api/sessions/{sid}/jobs", json={"config": config})
    assert job.status_code == 202
    events = _events(client, job.json()["id"])
    fractions = [e["fraction"] for e in events]
    assert fractions == sorted(fractions) and events[-1]["state"] == "done", events[-1]
    signals = client.get(f"/api/sessions/{sid}/signals").json()
    # the preview lists exactly the signals the full run gives
    assert [s["id"] for s in signals] == [s["id"] for s in preview.json()]
    ids = {s["id"] for s in signals}
    assert "right_shank/pitch/kf" in ids and "right_shank/acc/x/cal" in ids
    assert not any(s.startswith("left_") for s in ids)
    assert client.get(f"/api/sessions/{sid}").json()["processed"] is True


def test_bad_configurations_are_messages(client, gaitwatch) -> None:
    _pipeline()
    sid = gaitwatch["id"]
    bad = {"units": ["right_shank"], "orientation": {"right_shank": {"kf": {"alpha": -1}}}}
    r = client.post(f"/api/sessions/{sid}/catalogue", json={"config": bad})
    assert r.status_code == 400 and "alpha" in r.json()["detail"]
    job = client.post(f"/api/sessions/{sid}/jobs", json={"config": bad}).json()
    final = _events(client, job["id"])[-1]
    assert final["state"] == "error" and "alpha" in final["error"]
    for config, says in [
        ({"calibration_roots": ["/etc"]}, "calibration_roots"),
        (
            {
                "calibration_files": {"right_shank": {"acc": "/etc/passwd"}},
                "units": ["right_shank"],
            },
            "not in a calibration set",
        ),
        ({"calibration_set": "/etc"}, "unknown calibration set"),
    ]:
        r = client.post(f"/api/sessions/{sid}/catalogue", json={"config": config})
        assert r.status_code == 400 and says in r.json()["detail"], r.text


def test_workspace_round_trip(client, gaitwatch, settings) -> None:
    _pipeline()
    pytest.importorskip("gaitscope.workspace", reason="gaitscope.workspace is not in the tree yet")
    sid = gaitwatch["id"]
    config = {"units": ["right_shank"], "spikes": []}
    job = client.post(f"/api/sessions/{sid}/jobs", json={"config": config}).json()
    assert _events(client, job["id"])[-1]["state"] == "done"
    layout = {"figures": [{"number": 2, "rows": 1, "cols": 1, "cells": [["right_shank/pitch/kf"]]}]}
    saved = client.post(
        f"/api/sessions/{sid}/workspace", json={"name": "walk one", "layout": layout}
    )
    assert saved.status_code == 201, saved.text
    assert saved.json()["name"] == "walk one.gaitscope.json"
    assert (settings.workspace_dir / "walk one.gaitscope.json").is_file()
    again = client.post(
        f"/api/sessions/{sid}/workspace", json={"name": "walk one", "layout": layout}
    )
    assert again.status_code == 400 and "already exists" in again.json()["detail"]
    opened = client.post("/api/workspaces/open", json={"name": "walk one.gaitscope.json"}).json()
    assert opened["workspace_layout"] == layout
    assert opened["workspace_config"]["units"] == ["right_shank"]
    assert [w["name"] for w in client.get("/api/workspaces").json()] == ["walk one.gaitscope.json"]

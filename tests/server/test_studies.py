"""``POST /api/studies/open``: a study under a data root — statuses, errors, summary values
per side — and its recordings open through the normal load flow."""

from __future__ import annotations

import time
from pathlib import Path

import pyarrow.parquet as pq
import pytest
from fastapi.testclient import TestClient

from gaitscope.simulate import write_demo_study
from gaitscope.study import load_study, plan_study, run_recording, write_results

N, CORRUPT = 6, 2


@pytest.fixture
def study_in_root(root: Path) -> Path:
    """A simulated study of 6 recordings (2 unreadable) in the data root, analysed by the
    sequential path (each task in this process)."""
    path = write_demo_study(root / "cohort", N, corrupt=CORRUPT, duration_s=15.0)
    plan = plan_study(load_study(path))
    for r in plan.recordings:
        run_recording(r.task)
    write_results(plan_study(load_study(path)))
    return path


def test_a_study_opens_with_statuses_errors_and_summary_values(
    client: TestClient, study_in_root: Path
) -> None:
    r = client.post("/api/studies/open", json={"root": 0, "path": "cohort/study.yaml"})
    assert r.status_code == 200, r.text
    body = r.json()
    assert body["counts"] == {"done": N - CORRUPT, "stale": 0, "failed": CORRUPT, "pending": 0}
    assert body["columns"][:4] == ["subject", "session", "condition", "group"]
    assert "site" in body["columns"]
    recs = body["recordings"]
    assert [x["path"] for x in recs] == [
        f"cohort/data/S0{i // 2 + 1}_{('normal', 'fast')[i % 2]}.csv" for i in range(N)
    ]
    failed = [x for x in recs if x["status"] == "failed"]
    assert len(failed) == CORRUPT
    assert all("cohort/data/S03" in x["path"] for x in failed)
    assert all(x["error"] for x in failed)
    assert not any(x["path"].rpartition("/")[2] in x["error"] for x in failed)  # said apart
    units = {v["name"]: v["unit"] for v in body["values"]}
    assert units["gait_speed_m_s"] == "m/s"
    assert units["cadence_spm"] == "steps/min"
    assert units["duration_s"] == "s"  # a results column the catalogue does not name
    # the values are summary.parquet's, as pandas reads it
    summary = pq.read_table(study_in_root.parent / "results" / "summary.parquet").to_pylist()
    done = [x for x in recs if x["status"] == "done"]
    for rec in done:
        row = next(s for s in summary if s["recording"] == rec["recording"] and s["side"] == "both")
        assert rec["values"]["both"]["cadence_spm"] == pytest.approx(row["cadence_spm"])
        assert set(rec["values"]) == {"left", "right", "both"}
        assert rec["columns"]["group"] in ("PD", "HC")


def test_a_study_never_run_names_its_values_units_and_labels(
    client: TestClient, root: Path
) -> None:
    """Before any recording is done there are no results, yet the columns the cohort plots and
    the table show come with their label and unit (the gait value catalogue)."""
    write_demo_study(root / "fresh", 2, corrupt=0, duration_s=15.0)
    r = client.post("/api/studies/open", json={"root": 0, "path": "fresh/study.yaml"})
    assert r.status_code == 200, r.text
    body = r.json()
    assert body["counts"]["pending"] == 2
    values = {v["name"]: (v["label"], v["unit"]) for v in body["values"]}
    assert values["gait_speed_m_s"] == ("Gait speed", "m/s")
    assert values["cadence_spm"] == ("Cadence (from mean stride time)", "steps/min")
    assert values["stride_length_mean"] == ("Stride length", "m")
    assert values["stride_length_cv_pct"] == ("Stride length CV", "%")
    assert values["stride_time_n"] == ("Stride time: strides", "")
    assert values["n_strides"] == ("Measured strides", "")
    # each with the decimals the app shows it with (the gait layer's rule)
    decimals = {v["name"]: v["decimals"] for v in body["values"]}
    assert decimals["stride_time_mean"] == 3 and decimals["stride_length_mean"] == 2
    assert decimals["stride_length_cv_pct"] == 1 and decimals["stride_time_n"] == 0
    assert decimals["walking_time_s"] == 1 and decimals["cadence_spm"] == 1


def test_a_20_hz_insole_study_says_why_it_has_no_stride_length_and_labels_every_value(
    client: TestClient, root: Path
) -> None:
    """ECnsole insoles at their own 20 Hz: stride times but no foot trajectory. The results
    have stride length (no value in any recording) and each recording says why (its foot
    units' note); every column the results have is labelled in words, the pressure cells'
    peak loads (named per recording, not in the catalogue) with the results' own labels."""
    path = write_demo_study(root / "insoles", 2, corrupt=0, duration_s=15.0, seed=5)
    for r in plan_study(load_study(path)).recordings:
        run_recording(r.task)
    body = client.post("/api/studies/open", json={"root": 0, "path": "insoles/study.yaml"}).json()
    values = {v["name"]: v for v in body["values"]}
    assert values["stride_length_mean"]["in_results"] is True
    assert values["stride_length_mean"]["statistic"] == "mean"
    assert values["cadence_spm"]["statistic"] == "value"
    assert values["stride_length_cv_pct"]["statistic"] == "cv_pct"
    assert values["knee_rom_mean"]["in_results"] is False  # the catalogue's only
    assert values["duration_s"]["label"] == "Recording duration"
    in_results = [v for v in body["values"] if v["in_results"]]
    assert [v["name"] for v in in_results if v["label"] == v["name"]] == []
    peaks = [v for v in in_results if v["name"].startswith("peak_") and v["statistic"] == "mean"]
    assert peaks and all(v["label"].startswith("Peak load, ") for v in peaks), peaks
    for rec in body["recordings"]:
        assert rec["status"] == "done"
        assert rec["values"]["both"]["stride_length_mean"] is None
        assert rec["values"]["both"]["stride_time_mean"] > 0
        why = rec["why"]["stride_length_mean"]
        assert "20 Hz" in why and "stride length" in why, why
        assert "stride_time_mean" not in rec["why"]


def test_a_study_recording_opens_through_the_normal_load(
    client: TestClient, study_in_root: Path
) -> None:
    body = client.post("/api/studies/open", json={"root": 0, "path": "cohort/study.yaml"}).json()
    first = body["recordings"][0]
    r = client.post("/api/sessions", json={"root": 0, "path": first["path"]})
    assert r.status_code == 201, r.text
    assert r.json()["device"] == "ecnsole"


def test_a_missing_or_bad_study_file_is_one_clear_message(client: TestClient, root: Path) -> None:
    r = client.post("/api/studies/open", json={"root": 0, "path": "nothing/study.yaml"})
    assert r.status_code == 404
    assert "'nothing/study.yaml' is not a file" in r.json()["detail"]
    (root / "bad.yaml").write_text("recordings: {glob: []}\noutputs: {exports: [xls]}\n")
    r = client.post("/api/studies/open", json={"root": 0, "path": "bad.yaml"})
    assert r.status_code == 400
    assert "bad.yaml" in r.json()["detail"]
    r = client.post("/api/studies/open", json={"root": 0, "path": "../etc/passwd"})
    assert r.status_code in (400, 403)


# -- running a study (a job on a real local Dask cluster) ----------------------------------------
def _wait_job(client: TestClient, job_id: str, timeout: float = 300.0) -> dict:
    deadline = time.monotonic() + timeout
    while True:
        body = client.get(f"/api/jobs/{job_id}").json()
        if body["state"] != "running":
            return body
        assert time.monotonic() < deadline, f"the study run did not end: {body}"
        time.sleep(0.1)


def test_a_study_runs_as_a_job_with_progress_failures_and_one_run_at_a_time(
    client: TestClient, root: Path
) -> None:
    path = write_demo_study(root / "cohort", N, corrupt=CORRUPT, duration_s=15.0)
    request = {"root": 0, "path": "cohort/study.yaml"}
    assert client.get("/api/studies/run").json() is None  # no run yet
    r = client.post("/api/studies/run", json=request)
    assert r.status_code == 202, r.text
    job = r.json()
    assert job["state"] == "running"
    # the app, coming back to the study screen, finds the run
    current = client.get("/api/studies/run").json()
    assert current["id"] == job["id"]
    assert current["state"] == "running" or current["study"]["done"] == N
    second = client.post("/api/studies/run", json={**request, "force": True})
    assert second.status_code == 409
    assert "cohort/study.yaml is still running" in second.json()["detail"]

    seen = []
    deadline = time.monotonic() + 300
    while (body := client.get(f"/api/jobs/{job['id']}").json())["state"] == "running":
        seen.append(body["study"])
        assert time.monotonic() < deadline
        time.sleep(0.05)
    assert body["state"] == "done", body
    study = body["study"]
    assert (study["done"], study["total"], study["failures"]) == (N, N, CORRUPT)
    assert sorted(f["path"] for f in study["failed"]) == sorted(
        f"cohort/data/{p.name}" for p in (path.parent / "data").glob("S03_*.csv")
    )
    assert all(f["error"] for f in study["failed"])
    # the error says why, without the file's path (given apart)
    assert not any(f["path"].rpartition("/")[2] in f["error"] for f in study["failed"])
    assert (study["root"], study["path"]) == (0, "cohort/study.yaml")
    ended = client.get("/api/studies/run").json()  # the last run, once it has ended
    assert ended["id"] == job["id"] and ended["state"] == "done"
    progress = [s["done"] for s in seen if s]
    assert progress == sorted(progress) and all(s["total"] == N for s in seen if s)

    opened = client.post("/api/studies/open", json=request).json()
    assert opened["counts"] == {"done": N - CORRUPT, "stale": 0, "failed": CORRUPT, "pending": 0}
    # nothing left to do: a run ends at once with nothing computed
    again = _wait_job(client, client.post("/api/studies/run", json=request).json()["id"])
    assert again["state"] == "done" and again["study"]["total"] == 0


def test_a_cancelled_study_run_leaves_the_rest_pending(client: TestClient, root: Path) -> None:
    write_demo_study(root / "cohort", N, corrupt=CORRUPT, duration_s=15.0)
    request = {"root": 0, "path": "cohort/study.yaml"}
    job = client.post("/api/studies/run", json=request).json()
    assert client.post(f"/api/jobs/{job['id']}/cancel").status_code == 200
    body = _wait_job(client, job["id"])
    assert body["state"] == "cancelled", body
    counts = client.post("/api/studies/open", json=request).json()["counts"]
    # Recordings a worker had already finished (a corrupt file fails in milliseconds) or was
    # running at the cancel may still have written their outcome (docs/studies.md): at least
    # the progress's count are no longer pending, and some stay pending.
    assert 0 < counts["pending"] <= N - body["study"]["done"]
    assert sum(counts.values()) == N
    # a new run may start once the cancelled one has ended
    r = client.post("/api/studies/run", json=request)
    assert r.status_code == 202, r.text
    assert _wait_job(client, r.json()["id"])["state"] == "done"


def test_running_a_missing_or_bad_study_file_is_one_clear_message(
    client: TestClient, root: Path
) -> None:
    r = client.post("/api/studies/run", json={"path": "nothing/study.yaml"})
    assert r.status_code == 404 and "'nothing/study.yaml' is not a file" in r.json()["detail"]
    (root / "bad.yaml").write_text("recordings: {glob: []}\noutputs: {exports: [xls]}\n")
    r = client.post("/api/studies/run", json={"path": "bad.yaml"})
    assert r.status_code == 400 and "bad.yaml" in r.json()["detail"]

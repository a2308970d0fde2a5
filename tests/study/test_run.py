"""A study on a real LocalCluster: results equal a sequential run's, resumable, incremental."""

from __future__ import annotations

import json
import shutil
from pathlib import Path
from typing import Any

import numpy as np
import pyarrow.dataset as ds
import pyarrow.parquet as pq
import pytest

from gaitscope.gait import analyse
from gaitscope.pipeline import process
from gaitscope.readers import read
from gaitscope.study import load_study, plan_study, run_study
from tests.study.conftest import N_CORRUPT, N_RECORDINGS


def _sequential_strides(path: str) -> dict[str, np.ndarray]:
    """The stride table of one recording analysed directly, without the study machinery."""
    return dict(analyse(process(read(path, "ecnsole"))).strides.columns)


def test_results_equal_a_sequential_run_and_failures_are_recorded(
    demo_study: Path, client: Any
) -> None:
    report = run_study(plan_study(load_study(demo_study)), client=client)
    out = demo_study.parent / "results"
    assert report.plan is not None
    assert report.plan.counts() == {
        "done": N_RECORDINGS - N_CORRUPT, "stale": 0, "failed": N_CORRUPT, "pending": 0
    }  # fmt: skip
    assert len(report.outcomes) == N_RECORDINGS and not report.lost
    assert report.failed == N_CORRUPT

    strides = pq.read_table(out / "strides.parquet").to_pandas()
    manifest = (demo_study.parent / "manifest.csv").read_text().splitlines()[1:]
    good = [line.split(",") for line in manifest[: N_RECORDINGS - N_CORRUPT]]
    for row in good:
        path = str((demo_study.parent / row[0]).resolve())
        expected = _sequential_strides(path)
        got = strides[strides["path"] == path]
        assert len(got) == len(expected["stride"]) > 0
        # manifest columns carried on every stride
        assert set(got["subject"]) == {row[1]} and set(got["group"]) == {row[4]}
        assert set(got["site"]) == {row[5]}
        for name, values in expected.items():
            if values.dtype.kind == "f":
                np.testing.assert_array_equal(got[name].to_numpy(dtype=float), values)
            else:
                assert list(got[name]) == list(values), name

    # the partitioned dataset holds the same rows as the single file
    dataset = ds.dataset(out / "strides", format="parquet", partitioning="hive").to_table()
    assert dataset.num_rows == len(strides)

    summary = pq.read_table(out / "summary.parquet").to_pandas()
    done = summary[summary["status"] == "done"]
    assert len(done) == 3 * (N_RECORDINGS - N_CORRUPT)  # one row per recording × side
    assert sorted(set(done["side"])) == ["both", "left", "right"]
    failed = summary[summary["status"] == "failed"]
    assert len(failed) == N_CORRUPT and all(failed["error"].str.len() > 0)
    assert "the file is empty" in " ".join(failed["error"])
    # the summary's mean stride time per side is the mean of the measured straight strides
    # (the demo's 20 Hz insoles have no gait speed: their foot trajectory is withheld)
    one = good[0]
    path = str((demo_study.parent / one[0]).resolve())
    rows = strides[(strides["path"] == path) & (strides["side"] == "left")]
    assert rows["gait_speed"].isna().all()
    measured = rows[~rows["excluded"] & ~rows["turning"]]["stride_time"].dropna()
    left = done[(done["path"] == path) & (done["side"] == "left")]
    assert left["stride_time_mean"].item() == pytest.approx(measured.mean(), rel=1e-12)
    assert pq.read_schema(out / "summary.parquet").field("stride_time_mean").metadata == {
        b"unit": b"s"
    }

    failures = (out / "failures.csv").read_text().splitlines()
    assert len(failures) == 1 + N_CORRUPT
    assert failures[0].startswith("recording,path,source,subject")
    provenance = json.loads((out / "provenance.json").read_text())
    assert len(provenance["recordings"]) == N_RECORDINGS
    first = provenance["recordings"][0]
    assert first["status"] == "done" and first["worker"].startswith("tcp://")
    assert len(first["sha256"]) == 64 and first["versions"]["gaitscope"]
    assert provenance["configurations"][0]["calibration_files_sha256"]

    # a second run finds everything up to date and computes nothing
    again = run_study(plan_study(load_study(demo_study)), client=client)
    assert again.submitted == [] and again.plan is not None
    assert again.plan.counts()["done"] == N_RECORDINGS - N_CORRUPT


def test_changed_configuration_recomputes_all(demo_study: Path, client: Any) -> None:
    run_study(plan_study(load_study(demo_study)), client=client)
    text = demo_study.read_text()
    # writing out a default leaves the effective configuration, and so every result, as it is
    demo_study.write_text(text + "gait:\n  bouts: {walking_bouts: {min_bout_strides: 3}}\n")
    assert plan_study(load_study(demo_study)).counts()["done"] == N_RECORDINGS - N_CORRUPT
    demo_study.write_text(text + "gait:\n  bouts: {walking_bouts: {min_bout_strides: 2}}\n")
    plan = plan_study(load_study(demo_study))
    assert plan.counts() == {"done": 0, "stale": N_RECORDINGS, "failed": 0, "pending": 0}
    report = run_study(plan, client=client)
    assert len(report.submitted) == N_RECORDINGS
    again = plan_study(load_study(demo_study))
    assert again.todo() == [] and len(again.todo(force=True)) == N_RECORDINGS


def test_changed_calibration_file_recomputes_only_its_recordings(
    demo_study: Path, client: Any
) -> None:
    from gaitscope.calibration import load_set

    folder = demo_study.parent
    shipped = load_set("ecnsole-default").path
    for name in ("set-a", "set-b"):
        shutil.copytree(shipped, folder / name)
    lines = (folder / "manifest.csv").read_text().splitlines()
    lines = [lines[0] + ",calibration_set"] + [
        f"{line},{'set-a' if i < 10 else 'set-b'}" for i, line in enumerate(lines[1:])
    ]
    (folder / "manifest.csv").write_text("\n".join(lines) + "\n")
    run_study(plan_study(load_study(demo_study)), client=client)

    acc = folder / "set-b" / "left_foot.acc.yaml"
    acc.write_text(acc.read_text() + "# re-measured\n")
    plan = plan_study(load_study(demo_study))
    stale = {r.task.rid for r in plan.recordings if r.status == "stale"}
    in_b = {r.task.rid for r in plan.recordings[10:]}
    assert stale == in_b
    report = run_study(plan, client=client)
    assert set(report.submitted) == in_b

"""Bad studies: one message naming the file, line or field; exit 2 in the CLI."""

from __future__ import annotations

import shutil
import subprocess
import sys
import time
from pathlib import Path
from typing import Any

import pyarrow.parquet as pq
import pytest

from gaitscope.cli import run
from gaitscope.simulate import write_demo_study
from gaitscope.study import StudyError, load_study, plan_study


def _manifest_lines(study: Path) -> list[str]:
    return (study.parent / "manifest.csv").read_text().splitlines()


def _write_manifest(study: Path, lines: list[str]) -> None:
    (study.parent / "manifest.csv").write_text("\n".join(lines) + "\n")


def test_missing_files_in_the_manifest_are_all_named_with_their_lines(demo_study: Path) -> None:
    lines = _manifest_lines(demo_study)
    lines[2] = lines[2].replace("data/", "gone/")
    lines[5] = lines[5].replace("data/", "gone/")
    _write_manifest(demo_study, lines)
    with pytest.raises(StudyError, match=r"2 listed file\(s\) not found: manifest.csv:3 .*"
                       r"manifest.csv:6"):  # fmt: skip
        plan_study(load_study(demo_study))


def test_duplicate_recordings_by_hash_are_refused(demo_study: Path) -> None:
    data = demo_study.parent / "data"
    shutil.copy(data / "S01_normal.csv", data / "again.csv")
    lines = _manifest_lines(demo_study)
    _write_manifest(demo_study, [*lines, "data/again.csv,S99,1,normal,PD,lab-A"])
    with pytest.raises(StudyError, match=r"1 duplicate recording.*again.csv.*same file as "
                       r"manifest.csv:2"):  # fmt: skip
        plan_study(load_study(demo_study))


def test_mixed_devices_need_a_device_column(tmp_path: Path) -> None:
    write_demo_study(tmp_path / "a", 1, duration_s=12.0)
    write_demo_study(tmp_path / "b", 1, duration_s=12.0, device="gaitwatch")
    study = tmp_path / "study.yaml"
    study.write_text("recordings:\n  glob: ['a/data/*', 'b/data/*']\n")
    with pytest.raises(StudyError, match=r"several devices \(ecnsole: 1 file.*gaitwatch: 1 "
                       r"file.*give the manifest a 'device' column"):  # fmt: skip
        plan_study(load_study(study))
    (tmp_path / "m.csv").write_text(
        "path,device\na/data/S01_normal.csv,ecnsole\nb/data/S01_normal.mat,gaitwatch\n"
    )
    study.write_text("recordings:\n  manifest: m.csv\n")
    plan = plan_study(load_study(study))
    assert [r.task.device for r in plan.recordings] == ["ecnsole", "gaitwatch"]
    assert plan.recordings[0].task.fingerprint != plan.recordings[1].task.fingerprint


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("recordings: {manifest: m.csv}\noutputs:\n  exports: [pdf]\n",
         r"study.yaml:3: outputs.exports.0: Input should be 'csv', 'parquet', 'h5' or 'mat'"),
        ("recordings: {manifest: m.csv, glob: '*.csv'}\n",
         r"study.yaml:1: recordings: Value error, give either 'manifest'"),
        ("name: x\nrecordings: {glob: '*.csv'}\nprocessing:\n  gyro_bias: sometimes\n",
         r"study.yaml:4: processing.gyro_bias: Input should be 'auto'"),
        ("recordings: {glob: '*.csv'}\ncolour: red\n",
         r"study.yaml:2: colour: Extra inputs are not permitted"),
        ("recordings: {glob: '*.csv'}\ngait:\n  bouts: {walking_bouts: {min_bout_strides: 0}}\n",
         r"study.yaml:3: gait: .*min_bout_strides"),
    ],
)  # fmt: skip
def test_study_file_errors_name_the_line_and_field(
    tmp_path: Path, text: str, expected: str, capsys: pytest.CaptureFixture[str]
) -> None:
    study = tmp_path / "study.yaml"
    study.write_text(text)
    with pytest.raises(StudyError, match=expected):
        load_study(study)
    assert run(["study", "status", str(study)]) == 2
    err = capsys.readouterr().err
    assert err.count("error:") == 1 and "Traceback" not in err


def test_unreachable_scheduler_exits_2_within_10_s(
    demo_study: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    import socket

    with socket.socket() as s:  # a free port nothing listens on
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    address = f"tcp://127.0.0.1:{port}"
    started = time.monotonic()
    assert run(["study", "run", str(demo_study), "--scheduler", address]) == 2
    assert time.monotonic() - started < 10
    err = capsys.readouterr().err
    assert f"cannot reach the Dask scheduler at {address}" in err
    assert err.count("error:") == 1 and "Traceback" not in err
    assert not (demo_study.parent / "results").exists()  # refused before any work


def test_cli_options_are_checked_before_work(demo_study: Path) -> None:
    assert run(["study", "run", str(demo_study), "--workers", "0"]) == 2
    assert run(["study", "run", str(demo_study), "--workers", "2", "--scheduler", "tcp://h:1"]) == 2
    assert run(["study", "run", str(demo_study.parent / "nope.yaml")]) == 2
    assert not (demo_study.parent / "results").exists()


def test_cli_run_on_an_existing_scheduler_exits_1_naming_the_failures(
    tmp_path: Path, cluster: Any
) -> None:
    study = write_demo_study(tmp_path / "small", 3, corrupt=1, duration_s=12.0)
    study.write_text(study.read_text() + "  exports: [parquet]\n")
    cmd = [sys.executable, "-m", "gaitscope", "study"]
    proc = subprocess.run(
        [*cmd, "run", str(study), "--scheduler", cluster.scheduler_address],
        capture_output=True, text=True, timeout=300,
    )  # fmt: skip
    assert proc.returncode == 1, proc.stderr
    assert "analysing 3 recording(s) on the Dask cluster at tcp://" in proc.stdout
    assert "Dask dashboard: http://" in proc.stdout
    assert "1 recording(s) failed" in proc.stderr and "failures.csv" in proc.stderr
    status = subprocess.run([*cmd, "status", str(study)], capture_output=True, text=True)
    assert status.returncode == 0
    assert "2 done, 0 stale, 1 failed, 0 pending" in status.stdout.replace("\n", " ")
    exports = sorted(p.name for p in (study.parent / "results" / "exports").iterdir())
    assert len(exports) == 2 and all(name.endswith(".parquet") for name in exports)
    table = pq.read_table(study.parent / "results" / "exports" / exports[0])
    assert "left_foot/pitch/kf" in table.column_names


def test_a_moved_study_names_its_failures_where_they_are_now(tmp_path: Path) -> None:
    """A failed outcome is reused by its hash after the study's folder is copied; its message
    had named the file of the first run, which a user auditing the copy could not find."""
    from gaitscope.study import run_study

    write_demo_study(tmp_path / "first", 2, corrupt=1, duration_s=12.0)
    run_study(plan_study(load_study(tmp_path / "first" / "study.yaml")), workers=1)
    shutil.copytree(tmp_path / "first", tmp_path / "moved")
    again = run_study(plan_study(load_study(tmp_path / "moved" / "study.yaml")), workers=1)
    assert again.submitted == []  # the copy's outcomes are reused, the failure too
    results = tmp_path / "moved" / "results"
    failures = (results / "failures.csv").read_text()
    assert str(tmp_path / "moved" / "data") in failures
    assert str(tmp_path / "first") not in failures
    summary = pq.read_table(results / "summary.parquet").to_pandas()
    (error,) = summary.loc[summary["status"] == "failed", "error"]
    assert str(tmp_path / "moved" / "data") in error and str(tmp_path / "first") not in error

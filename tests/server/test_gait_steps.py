"""The gait routes on accelerometers alone (issue 14 §1/§2): a real Daphnet recording read
through ``benchmarks/devices/daphnet-fog.yaml`` (given to the app as ``gaitscope open
--device`` does). The trunk's steps have no side: the summary carries the walking time and
cadence from the steps, the bouts table their steps, as the library gives them."""

from __future__ import annotations

import pytest

from gaitscope import gait, process, read
from gaitscope.server import Settings
from tests.conftest import ROOT, require
from tests.gait.foot_datasets import daphnet_path
from tests.server.conftest import app_client
from tests.server.test_jobs import _events

DEVICE = ROOT / "benchmarks" / "devices" / "daphnet-fog.yaml"


def test_the_gait_summary_of_steps_whose_sides_are_unknown(tmp_path) -> None:
    path = require(daphnet_path("S02R01"))
    settings = Settings(
        data_roots=[path.parent], device_files=[DEVICE], workspace_dir=tmp_path / "workspaces"
    )
    expected = gait.analyse(process(read(path, DEVICE)))
    with app_client(settings) as client:
        session = client.post("/api/sessions", json={"root": 0, "path": path.name}).json()
        job = client.post(f"/api/sessions/{session['id']}/jobs", json={"config": {}}).json()
        assert _events(client, job["id"])[-1]["state"] == "done"
        summary = client.get(f"/api/sessions/{session['id']}/gait").json()
        bouts = client.get(f"/api/sessions/{session['id']}/gait/tables/bouts").json()
    assert summary["n_strides"] == 0 and summary["sources"] == {}
    values = {r["name"]: r for r in summary["overall"]["rows"]}
    cadence = values["step_cadence_spm"]
    assert cadence["label"] == "Cadence (from steps, sides unknown)"
    assert cadence["unit"] == "steps/min"
    assert cadence["value"] == pytest.approx(expected.value("step_cadence_spm"), rel=1e-12)
    assert values["walking_time_s"]["value"] == pytest.approx(expected.value("walking_time_s"))
    assert values["n_steps"]["value"] == expected.value("n_steps") > 500
    assert "cadence_spm" not in values and "n_turns" not in values
    assert any("cadence and walking time come from the steps" in w for w in summary["warnings"])
    columns = {c["name"]: c for c in bouts["columns"]}
    assert columns["cadence_spm"]["unit"] == "steps/min" and "n_steps" in columns
    assert [r["n_steps"] for r in bouts["rows"]] == list(expected.bouts["n_steps"])
    assert all(r["n_strides"] == 0 for r in bouts["rows"])

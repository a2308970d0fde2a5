"""The gait routes: the registry for the options form, the gait result of a processed session
(summary, tables, cycles, provenance, warnings) and its exports, against the library's own
analysis of the same file."""

from __future__ import annotations

import io
import json
import zipfile
from dataclasses import asdict
from pathlib import Path

import numpy as np
import pytest

from gaitscope import gait, process, read
from gaitscope.gait import summary_lines
from gaitscope.simulate import simulate
from tests.server.conftest import TestClient
from tests.server.test_jobs import _events

GAIT_OPTIONS = {"bouts": {"walking_bouts": {"min_bout_strides": 4}}}


@pytest.fixture(scope="module")
def walk_file(tmp_path_factory: pytest.TempPathFactory) -> Path:
    folder = tmp_path_factory.mktemp("walks")
    simulate("gaitwatch", 30.0, seed=6).write(folder / "walk.mat")
    return folder / "walk.mat"


@pytest.fixture
def walked(client: TestClient, root: Path, walk_file: Path) -> dict:
    """The simulated walk loaded (from the data root) and processed with gait options."""
    (root / "walk" / "sim.mat").write_bytes(walk_file.read_bytes())
    session = client.post("/api/sessions", json={"root": 0, "path": "walk/sim.mat"}).json()
    config = {"units": ["right_shank", "left_shank", "right_thigh"], "gait": GAIT_OPTIONS}
    job = client.post(f"/api/sessions/{session['id']}/jobs", json={"config": config}).json()
    final = _events(client, job["id"])[-1]
    assert final["state"] == "done", final
    return session


@pytest.fixture(scope="module")
def expected(walk_file: Path) -> gait.GaitResult:
    """The library's analysis of the same file and options, computed on its own."""
    config = {"units": ["right_shank", "left_shank", "right_thigh"], "gait": GAIT_OPTIONS}
    return gait.analyse(process(read(walk_file), config))


def test_the_registry_is_served_with_its_specs(client: TestClient) -> None:
    served = {a["name"]: a for a in client.get("/api/gait/algorithms").json()}
    registry = gait.list_algorithms()
    assert set(served) == {a.name for a in registry}
    for info in registry:
        params = served[info.name]["params_schema"]["properties"]
        assert list(params) == [p.name for p in info.params]
        assert [p["default"] for p in params.values()] == [p.default for p in info.params]
        assert [p.get("x-unit", "") for p in params.values()] == [p.unit for p in info.params]
        assert served[info.name]["family"] == info.family


def test_the_plan_writes_the_gait_defaults_out_and_checks_them(client, gaitwatch) -> None:
    sid = gaitwatch["id"]
    r = client.post(f"/api/sessions/{sid}/plan", json={"config": {"gait": GAIT_OPTIONS}})
    assert r.status_code == 200, r.text
    section = r.json()["gait"]
    assert section["bouts"]["walking_bouts"]["min_bout_strides"] == 4
    assert section["bouts"]["walking_bouts"]["max_stride_s"] == 3  # a default, written out
    assert section["parameters"]["shank_stride_length"]["ankle_distance_m"] == 0.27  # mounting
    again = client.post(f"/api/sessions/{sid}/plan", json={"config": r.json()})
    assert again.json() == r.json()  # a resolved plan resolves to itself
    bad = {"gait": {"events": {"shank": {"shank_gyro": {"impact_fraction": 2}}}}}
    for route in ("plan", "catalogue"):
        r = client.post(f"/api/sessions/{sid}/{route}", json={"config": bad})
        assert r.status_code == 400 and "impact_fraction" in r.json()["detail"], r.text


def test_before_processing_the_gait_routes_say_so(client, gaitwatch) -> None:
    r = client.get(f"/api/sessions/{gaitwatch['id']}/gait")
    assert r.status_code == 400 and "process the recording first" in r.json()["detail"]


def test_the_summary_and_tables_are_the_librarys(client, walked, expected) -> None:
    sid = walked["id"]
    summary = client.get(f"/api/sessions/{sid}/gait").json()
    rows = {(r["parameter"], r["side"]): r for r in summary["summary"]["rows"]}
    counts = {(r["parameter"], r["side"]): r["n"] for r in expected.summary.rows()}
    assert len(rows) == len(counts) > 20
    for (param, side), row in rows.items():
        assert row["n"] == counts[(param, side)]
        want = expected.mean(param, side)
        assert (row["mean"] is None) == bool(np.isnan(want))
        if row["mean"] is not None:
            assert row["mean"] == pytest.approx(want, rel=1e-12)
    # the lines as shown are the library's (CV and SI where they mean something)
    assert summary["lines"] == [asdict(line) for line in summary_lines(expected.summary)]
    assert {line["parameter"] for line in summary["lines"]} == {p for p, _ in counts}
    columns = {c["name"]: c for c in summary["summary"]["columns"]}
    assert "Robinson" in columns["symmetry_index_pct"]["description"]  # the definition
    assert summary["sources"] == expected.sources
    assert summary["warnings"] == list(expected.warnings)
    assert summary["n_strides"] == len(expected.strides) > 10
    assert summary["config"]["bouts"]["walking_bouts"]["min_bout_strides"] == 4
    units = {u["unit"]: u for u in summary["units"]}
    assert set(units) == {"right_shank", "left_shank", "right_thigh"}
    assert units["right_shank"]["events"] > 0 and units["right_thigh"]["events"] == 0
    strides = client.get(f"/api/sessions/{sid}/gait/tables/strides").json()
    assert [r["ic_s"] for r in strides["rows"]] == pytest.approx(list(expected.strides["ic_s"]))
    assert {c["name"]: c["unit"] for c in strides["columns"]}["stride_length"] == "m"
    for name in ("events", "bouts", "turns", "episodes"):
        table = client.get(f"/api/sessions/{sid}/gait/tables/{name}").json()
        assert len(table["rows"]) == len(getattr(expected, name)), name
    r = client.get(f"/api/sessions/{sid}/gait/tables/nope")
    assert r.status_code == 400 and "strides, events" in r.json()["detail"]


def test_the_payload_carries_the_decimals_each_value_is_shown_with(client, walked) -> None:
    """The app writes what the library says: each summary line, overall value and table
    column carries its decimals (a stride time to the millisecond, a walking time and a
    bout's duration to a tenth of a second, a stride length to the centimetre)."""
    sid = walked["id"]
    summary = client.get(f"/api/sessions/{sid}/gait").json()
    lines = {line["parameter"]: line for line in summary["lines"]}
    assert lines["stride_time"]["decimals"] == 3
    assert lines["stride_length"]["decimals"] == 2
    assert lines["cadence"]["decimals"] == 1 and lines["knee_rom"]["decimals"] == 1
    assert {line["percent_decimals"] for line in lines.values()} == {1}
    overall = {r["name"]: r["decimals"] for r in summary["overall"]["rows"]}
    assert overall["walking_time_s"] == 1 and overall["n_strides"] == 0
    assert overall["cadence_spm"] == 1 and overall["gait_speed_m_s"] == 2
    strides = client.get(f"/api/sessions/{sid}/gait/tables/strides").json()
    columns = {c["name"]: c["decimals"] for c in strides["columns"]}
    assert columns["stride_time"] == 3 and columns["ic_s"] == 3 and columns["side"] is None
    bouts = client.get(f"/api/sessions/{sid}/gait/tables/bouts").json()
    columns = {c["name"]: c["decimals"] for c in bouts["columns"]}
    assert columns["duration_s"] == 1 and columns["start_s"] == 1
    assert columns["cadence_spm"] == 1 and columns["n_strides"] == 0


def test_cycles_parameters_catalogue_and_warnings(client, walked, expected) -> None:
    sid = walked["id"]
    cycles = {c["id"]: c for c in client.get(f"/api/sessions/{sid}/gait/cycles").json()}
    shank = cycles["gait/right/shank_pitch_cycle"]
    want = expected.cycles["right/shank_pitch"]
    # mean and n over the straight-walking strides (the summary's), every stride's curve kept
    straight = ~np.asarray(expected.strides["turning"], dtype=bool)[want.stride]
    assert shank["n"] == int(straight.sum()) <= want.values.shape[0]
    assert len(shank["percent"]) == 101
    np.testing.assert_allclose(
        np.array(shank["mean"], dtype=float), want.values[straight].mean(axis=0), rtol=1e-12
    )
    assert shank["unit"] == "deg" and shank["curves"] is None
    with_curves = client.get(f"/api/sessions/{sid}/gait/cycles?curves=true").json()
    shank_curves = next(c for c in with_curves if c["id"] == "gait/right/shank_pitch_cycle")
    assert len(shank_curves["curves"]) == want.values.shape[0]
    params = {p["name"]: p for p in client.get(f"/api/sessions/{sid}/gait/parameters").json()}
    assert params["stride_length"]["unit"] == "m"
    assert params["stride_length"]["algorithm"] == "shank_stride_length"
    assert params["stride_length"]["params"]["ankle_distance_m"] == 0.27
    assert params["stride_length"]["circular"] is False  # linear statistics, with symmetry
    assert params["stride_length"]["sides_comparable"] is True
    entries = {e["id"] for e in client.get(f"/api/sessions/{sid}/gait/catalogue").json()}
    assert {"gait/right/stride_length", "gait/right/knee_flexion_cycle"} <= entries
    assert client.get(f"/api/sessions/{sid}/gait/warnings").json() == list(expected.warnings)


def test_the_stride_table_and_summary_download(client, walked, expected) -> None:
    import pandas as pd
    from scipy.io import loadmat

    sid = walked["id"]
    r = client.post(f"/api/sessions/{sid}/gait/exports/strides", json={"format": "csv"})
    assert r.status_code == 200
    assert 'filename="sim_strides_csv.zip"' in r.headers["content-disposition"]
    with zipfile.ZipFile(io.BytesIO(r.content)) as z:  # a plain CSV and its sidecar
        assert sorted(z.namelist()) == ["sim_strides.csv", "sim_strides.json"]
        table = pd.read_csv(io.BytesIO(z.read("sim_strides.csv")))
        meta = json.loads(z.read("sim_strides.json"))
    np.testing.assert_allclose(table["ic_s [s]"], expected.strides["ic_s"], rtol=1e-6)
    assert meta["source"].endswith("sim.mat") and meta["device"] == "gaitwatch"
    body = {"format": "csv", "csv_metadata": "embed"}
    r = client.post(f"/api/sessions/{sid}/gait/exports/strides", json=body)
    assert r.status_code == 200 and 'filename="sim_strides.csv"' in r.headers["content-disposition"]
    embedded = pd.read_csv(io.StringIO(r.text), comment="#")
    np.testing.assert_array_equal(embedded["ic_s [s]"], table["ic_s [s]"])
    assert json.loads(r.text.splitlines()[0].split(": ", 1)[1])["device"] == "gaitwatch"
    r = client.post(f"/api/sessions/{sid}/gait/exports/strides", json={"format": "mat"})
    assert r.content[:6] == b"MATLAB"
    mat = loadmat(io.BytesIO(r.content))
    right = np.asarray(expected.strides["side"]) == "right"
    np.testing.assert_allclose(mat["ic_s_right"][:, 0], expected.strides["ic_s"][right])
    r = client.post(f"/api/sessions/{sid}/gait/exports/strides", json={"format": "xls"})
    assert r.status_code == 400 and "unknown data format" in r.json()["detail"]
    r = client.post(f"/api/sessions/{sid}/gait/exports/summary")
    data = r.json()
    assert data["warnings"] == list(expected.warnings)
    assert data["metadata"]["gait"]["bouts"]["walking_bouts"]["min_bout_strides"] == 4

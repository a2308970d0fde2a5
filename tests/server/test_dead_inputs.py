"""The catalogue of a recording whose IMUs are dead (issue 11 B10): pressure is offered, the
algorithms that need the dead sensors are not, and the raw channels say what they are stuck at.

Before the fix the catalogue preview (the first seconds of the recording, without the whole
recording's dead-channel flags) ran the EKF on all-zero accelerations and failed ("zero norm"),
so every list in the app said "No signals", pressure included."""

from __future__ import annotations

from pathlib import Path

import pytest

from gaitscope.server import Settings
from gaitscope.simulate import simulate
from tests.conftest import data_root
from tests.server.conftest import app_client

REAL = data_root() / "ecnsole" / "insoles_subj11_01.csv"


@pytest.fixture
def client(tmp_path: Path):
    """Data roots: a simulated dead-IMU insole file (root 0) and the real data (root 1)."""
    base = tmp_path / "data"
    base.mkdir()
    simulate("ecnsole", 20.0, seed=2, dead_imu="both").write(base / "dead_sim.csv")
    settings = Settings(data_roots=[base, data_root()], workspace_dir=tmp_path / "ws")
    with app_client(settings) as c:
        yield c


SIMULATED = (0, "dead_sim.csv")
REAL_FILE = (1, "ecnsole/insoles_subj11_01.csv")


def _catalogue(client, where: tuple[int, str]) -> tuple[str, list[dict]]:
    if where[0] == 1 and not REAL.is_file():
        pytest.skip(f"real data file missing: {REAL}")
    r = client.post("/api/sessions", json={"root": where[0], "path": where[1]})
    assert r.status_code == 201, r.text
    sid = r.json()["id"]
    r = client.post(f"/api/sessions/{sid}/catalogue", json={"config": {}})
    assert r.status_code == 200, r.text
    return sid, r.json()


@pytest.mark.parametrize("where", [SIMULATED, REAL_FILE], ids=["simulated", "real"])
def test_dead_imu_catalogue_offers_pressure(client, where: tuple[int, str]) -> None:
    sid, listed = _catalogue(client, where)
    ids = {s["id"] for s in listed}
    for unit in ("right_foot", "left_foot"):
        pressure = {f"{unit}/pressure/heel/raw", f"{unit}/pressure/met1/cal", f"{unit}/load/total"}
        assert pressure <= ids
    assert not [s for s in listed if s["group"] == "Orientation"]
    assert not [i for i in ids if "/acc/" in i and i.endswith("/cal")]
    raw = {s["id"]: s for s in listed}["right_foot/gyr/y/raw"]
    (warning,) = raw["warnings"]
    assert warning["kind"] == "dead_input"
    assert "y (GDX) = " in warning["message"] and "not run on this unit" in warning["message"]
    # the full run gives the same list
    job = client.post(f"/api/sessions/{sid}/jobs", json={"config": {}}).json()
    with client.stream("GET", f"/api/jobs/{job['id']}/events") as r:
        for _ in r.iter_lines():
            pass
    signals = client.get(f"/api/sessions/{sid}/signals").json()
    assert [s["id"] for s in signals] == [s["id"] for s in listed]


def test_real_dead_imu_names_each_stuck_value(client) -> None:
    _, listed = _catalogue(client, REAL_FILE)
    by_id = {s["id"]: s for s in listed}
    gyr = by_id["left_foot/gyr/y/raw"]["warnings"][0]["message"]
    assert "x (GIY) = 0, y (GIX) = 210, z (GIZ) = 0 counts" in gyr
    mag = by_id["right_foot/mag/y/raw"]["warnings"][0]["message"]
    assert "y (HDX) = -1792" in mag


@pytest.mark.parametrize("where", [SIMULATED, REAL_FILE], ids=["simulated", "real"])
def test_the_gait_notes_do_not_restate_the_processing(client, where: tuple[int, str]) -> None:
    """The Gait screen's notes of dead-IMU insoles listed the processing's own warnings again
    (a dead sensor's calibrated values set to NaN, each algorithm not run: 19 bullets on the
    real file), beside the results screen's banner that shows them: the gait route gives the
    gait analysis's own warnings, each once."""
    sid, _ = _catalogue(client, where)
    job = client.post(f"/api/sessions/{sid}/jobs", json={"config": {}}).json()
    with client.stream("GET", f"/api/jobs/{job['id']}/events") as r:
        for _ in r.iter_lines():
            pass
    notes = client.get(f"/api/sessions/{sid}/gait").json()["warnings"]
    assert notes == client.get(f"/api/sessions/{sid}/gait/warnings").json()
    assert notes and len(notes) == len(set(notes))
    assert not [n for n in notes if "not run" in n or "set to NaN" in n], notes
    assert any("no events from its IMU" in n for n in notes), notes  # the gait's own say

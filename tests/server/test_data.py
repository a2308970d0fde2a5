"""Binary plot data: exact samples, the visible range, MinMaxLTTB downsampling, bad requests."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

import gaitscope
from gaitscope.server._binary import MEDIA_TYPE, decode_series
from tests.server.conftest import N

IDS = ["right_shank/acc/x/raw", "trunk/mag/y/raw"]


def _get(client, sid, **params):
    return client.get(f"/api/sessions/{sid}/data", params={"ids": IDS, **params})


@pytest.fixture
def rec(root: Path):
    return gaitscope.read(root / "walk" / "GaitWatch_test.mat")


def test_all_samples_of_a_short_range_exactly(client, gaitwatch, rec) -> None:
    r = _get(client, gaitwatch["id"], t0=1.0, t1=2.0, n=1000)
    assert r.status_code == 200 and r.headers["content-type"] == MEDIA_TYPE
    header, time, values = decode_series(r.content)
    # 1.0 s .. 2.0 s at 200 Hz holds samples 200..400, plus one beyond each end.
    np.testing.assert_array_equal(header["index"], np.arange(199, 402))
    np.testing.assert_array_equal(time, rec.time[199:402])
    np.testing.assert_array_equal(values[0], rec.raw("right_shank", "acc")["x"][199:402])
    np.testing.assert_array_equal(
        values[1], rec.raw("trunk", "mag")["y"][199:402].astype(np.float32)
    )
    assert header["downsampled"] is False and header["samples_in_range"] == 203
    assert [s["id"] for s in header["signals"]] == IDS
    assert header["signals"][1]["name"] == "Mag.Field(Y axis)-Center Trunk"


def test_long_range_is_downsampled_keeping_extremes(client, gaitwatch, rec) -> None:
    r = _get(client, gaitwatch["id"], n=100)
    header, time, values = decode_series(r.content)
    idx = header["index"]
    assert header["downsampled"] is True and header["samples_in_range"] == N
    # at most MinMaxLTTB's 100 points plus the two extremes, per signal; sorted, unique
    assert len(idx) <= 2 * (100 + 2)
    assert np.all(np.diff(idx.astype(np.int64)) > 0)
    for k, (unit, sensor, axis) in enumerate([("right_shank", "acc", "x"), ("trunk", "mag", "y")]):
        full = np.asarray(rec.raw(unit, sensor)[axis], dtype=np.float64)
        # each series is exact at the points sent and keeps its global minimum and maximum
        np.testing.assert_array_equal(values[k], full[idx].astype(np.float32))
        assert full[idx].max() == full.max() and full[idx].min() == full.min()
    np.testing.assert_array_equal(time, rec.time[idx])


def test_zooming_in_gives_finer_data(client, gaitwatch) -> None:
    coarse, _, _ = decode_series(_get(client, gaitwatch["id"], n=100).content)
    fine, time, _ = decode_series(_get(client, gaitwatch["id"], t0=4.0, t1=5.0, n=100).content)
    in_coarse = np.sum((coarse["index"] >= 800) & (coarse["index"] <= 1000))
    assert fine["n"] > 2 * in_coarse
    assert time[0] >= 4.0 - 1 / 200 - 1e-9 and time[-1] <= 5.0 + 1 / 200 + 1e-9


@pytest.mark.parametrize(
    ("params", "status", "says"),
    [
        ({"ids": ["right_shank/acc/q/raw"]}, 404, "unknown signal id"),
        ({"ids": ["right_shank/pitch/kf"]}, 404, "process the recording"),
        ({"ids": ["nope"]}, 404, "unknown signal id"),
        ({"ids": IDS, "t0": 5, "t1": 5}, 400, "t0 < t1"),
        ({"ids": IDS, "n": 3}, 422, "invalid request"),
        ({"ids": ["right_shank/acc/x/raw"] * 40}, 400, "at most 32"),
        ({}, 422, "invalid request"),
    ],
)
def test_bad_data_requests(client, gaitwatch, params, status, says) -> None:
    r = client.get(f"/api/sessions/{gaitwatch['id']}/data", params=params)
    assert r.status_code == status and says in r.json()["detail"]


def test_markers_are_always_sent(client, gaitwatch, rec) -> None:
    """The plot's markers (explicit ``include`` and automatic spike flags) survive downsampling."""
    mask = rec.spike_mask("trunk", "mag")
    assert mask is not None and mask[:, 1].any()  # the fixture's spike on y is flagged
    auto = set(np.flatnonzero(mask[:, 1]).tolist())
    r = _get(client, gaitwatch["id"], n=16, include=[7, 123])
    header, _, values = decode_series(r.content)
    sent = set(header["index"].tolist())
    assert header["downsampled"] is True
    assert {7, 123} <= sent and auto <= sent
    full = rec.raw("trunk", "mag")["y"].astype(np.float32)
    np.testing.assert_array_equal(values[1], full[header["index"]])


def test_markers_outside_the_visible_range_are_not_sent(client, gaitwatch, rec) -> None:
    t = rec.time
    inside, outside = 600, 5
    r = _get(
        client, gaitwatch["id"], n=16, t0=float(t[500]), t1=float(t[700]), include=[inside, outside]
    )
    header, _, _ = decode_series(r.content)
    sent = set(header["index"].tolist())
    assert inside in sent and outside not in sent
    assert min(sent) >= 499 and max(sent) <= 701  # one sample beyond each bound

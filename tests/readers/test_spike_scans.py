"""The multiplexed magnetometer's spike scans (one per axis) are queued on the read's pool
once its stream is split: a worker done with the other sensors takes them while the
magnetometer's job resamples the axes, and the job runs those still queued itself — with one
worker too. The spike mask flags the grid samples around each spike put in the card."""

from __future__ import annotations

import threading
import time
from pathlib import Path

import numpy as np
import pytest

import gaitscope
from gaitscope._threads import thread_limit
from gaitscope.readers import _assemble, _multiplex
from tests.readers.gaitwatch_files import card_image, smooth_data

N = 3000


def spiky_card(tmp_path: Path) -> Path:
    data = smooth_data(N)
    data[[301, 1201, 2401], 22] += 3000  # one spike on the y axis (positions 1 mod 3)
    data[[600, 1500], 22] += 3000  # and two on x
    path = tmp_path / "card.img"
    path.write_bytes(card_image([data]))
    return path


def scan_threads(monkeypatch: pytest.MonkeyPatch) -> tuple[list[str], list[str]]:
    """Record the threads the scans and the magnetometer's resampling run on; the resampling
    is slowed (0.5 s an axis) so that the other worker, done with the plain sensors, is free."""
    scans: list[str] = []
    resamples: list[str] = []
    real_scan, real_resample = _assemble.axis_spikes, _multiplex.resample

    def axis_spikes(*args: object) -> object:
        scans.append(threading.current_thread().name)
        return real_scan(*args)  # type: ignore[arg-type]

    def resample(*args: object) -> object:
        resamples.append(threading.current_thread().name)
        time.sleep(0.5)
        return real_resample(*args)  # type: ignore[arg-type]

    monkeypatch.setattr(_assemble, "axis_spikes", axis_spikes)
    monkeypatch.setattr(_multiplex, "resample", resample)
    return scans, resamples


def expected_mask() -> np.ndarray:
    """The grid samples each spike of :func:`spiky_card` affects: an axis's native samples are
    every third grid sample, and the spline resampling them reaches two native samples to
    each side, so a spike at grid sample ``s`` flags ``s - 5 … s + 5``."""
    mask = np.zeros((N, 3), dtype=bool)
    for axis, spikes in ((0, (600, 1500)), (1, (301, 1201, 2401))):
        for s in spikes:
            mask[s - 5 : s + 6, axis] = True
    return mask


@pytest.mark.parametrize("workers", [2, 1])
def test_a_free_worker_takes_the_spike_scans_and_alone_the_job_runs_them(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, workers: int
) -> None:
    path = spiky_card(tmp_path)
    scans, resamples = scan_threads(monkeypatch)
    with thread_limit(workers):
        rec = gaitscope.read(path)
    assert len(scans) == 3 and len(set(resamples)) == 1
    if workers == 2:
        assert set(scans) - set(resamples), "every scan ran on the magnetometer's own thread"
    else:  # no other worker: the magnetometer's job ran them all
        assert set(scans) == set(resamples)
    np.testing.assert_array_equal(rec.spike_mask("trunk", "mag"), expected_mask())

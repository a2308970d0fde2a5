"""A recording's SHA-256 (its provenance) is read while its device is detected, not after,
and a GaitWatch card's sensors are read without waiting for it."""

from __future__ import annotations

import hashlib
import threading
from concurrent.futures import Future
from pathlib import Path

import pytest

import gaitscope
import gaitscope.readers as readers
from gaitscope.devices import load_device
from gaitscope.readers import _assemble, _hashing
from gaitscope.readers._gaitwatch import read_gaitwatch
from tests.readers.gaitwatch_files import card_image, smooth_data


def test_the_files_hash_starts_before_its_device_is_detected(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    path = tmp_path / "card.img"
    path.write_bytes(card_image([smooth_data(400)]))
    hashing = threading.Event()
    seen_while_detecting: list[bool] = []
    real_hash, real_detect = _hashing.sha256_file, readers.detect_device

    def sha256_file(p: str | Path, chunk_size: int = 1 << 22) -> str:
        hashing.set()
        return real_hash(p, chunk_size)

    def detect_device(p: Path, *args: object) -> object:
        # the hash of an earlier start runs on its own thread: seen here within seconds
        seen_while_detecting.append(hashing.wait(timeout=5.0))
        return real_detect(p, *args)  # type: ignore[arg-type]

    monkeypatch.setattr(_hashing, "sha256_file", sha256_file)
    monkeypatch.setattr(readers, "detect_device", detect_device)
    rec = gaitscope.read(path)
    assert seen_while_detecting == [True]
    assert rec.metadata.sha256 == hashlib.sha256(path.read_bytes()).hexdigest()


def test_a_given_device_is_read_with_the_files_hash(tmp_path: Path) -> None:
    path = tmp_path / "card.img"
    path.write_bytes(card_image([smooth_data(400)]))
    rec = gaitscope.read(path, "gaitwatch")
    assert rec.metadata.sha256 == hashlib.sha256(path.read_bytes()).hexdigest()


def test_a_cards_sensors_are_read_while_its_hash_still_runs(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """The hash is waited for once the sensors' jobs are done (the recording's metadata),
    not before they start: here it is done only when the first job has started (or, if the
    reader waited for it first, after five seconds)."""
    path = tmp_path / "card.img"
    path.write_bytes(card_image([smooth_data(400)]))
    expected = hashlib.sha256(path.read_bytes()).hexdigest()
    digest: Future[str] = Future()
    lock = threading.Lock()

    def complete() -> None:
        with lock:
            if not digest.done():
                digest.set_result(expected)

    late = threading.Timer(5.0, complete)
    hashed_at_start: list[bool] = []
    real = _assemble._read_sensor

    def read_sensor(*args: object) -> object:
        hashed_at_start.append(digest.done())
        complete()  # the hash completes now
        return real(*args)  # type: ignore[arg-type]

    monkeypatch.setattr(_assemble, "_read_sensor", read_sensor)
    late.start()
    try:
        rec = read_gaitwatch(path, load_device("gaitwatch"), sha256=digest)
    finally:
        late.cancel()
    assert hashed_at_start[0] is False
    assert rec.metadata.sha256 == expected

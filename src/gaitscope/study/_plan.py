"""Planning a study: every recording hashed, its effective configuration fingerprinted, and
its status computed from what the output folder already holds.

Status of a recording (``gaitscope study status``):

* ``done`` — results exist for its current SHA-256 and fingerprint;
* ``failed`` — it was processed with its current SHA-256 and fingerprint and failed (the
  error is kept; the same inputs would fail again, so it is not retried unless ``--force``);
* ``stale`` — results exist, but for another file content or configuration;
* ``pending`` — never processed (or its run was killed before it finished, or a power cut
  lost its outcome or, in a local folder, its stride part: an outcome is trusted only
  with its part, see :func:`status_of`).
"""

from __future__ import annotations

import os
import time
from collections import Counter
from dataclasses import dataclass, field
from typing import Any, Literal

from gaitscope.exceptions import GaitScopeError
from gaitscope.readers import detect_device
from gaitscope.study._file import Study, StudyError
from gaitscope.study._fingerprint import Effective, device_spec, effective
from gaitscope.study._hashes import HashCache
from gaitscope.study._manifest import Entry, list_entries
from gaitscope.study._store import Store

Status = Literal["done", "stale", "failed", "pending"]
STATUSES: tuple[Status, ...] = ("done", "stale", "failed", "pending")


def meta_name(rid: str) -> str:
    """Where a recording's outcome (its commit marker) is stored."""
    return f"recordings/{rid}.json"


def stride_part(rid: str, key: str) -> str:
    """Name of a recording's part of the hive-partitioned Parquet dataset ``strides/``
    (``key``: :attr:`Task.key`; the study-wide ``strides.parquet`` is gathered from the
    parts)."""
    return f"strides/recording={rid}/{key}.parquet"


@dataclass(frozen=True)
class Task:
    """Everything a worker needs to analyse one recording (small: sent to the cluster)."""

    rid: str
    path: str
    source: str
    sha256: str
    fingerprint: str
    device: str | None
    calibration: str | None
    processing: dict[str, Any]
    gait: dict[str, Any]
    exports: tuple[str, ...]
    columns: dict[str, str]
    out: str
    #: The recording's stamp when ``sha256`` was made of it (size, modification and change
    #: times, inode: :func:`gaitscope.readers.file_stamp`; None: unknown): while the file
    #: still has it, the task's reader takes ``sha256`` instead of hashing it again.
    stamp: tuple[int, ...] | None = None

    @property
    def key(self) -> str:
        """Short key of this recording's inputs (file content and configuration)."""
        return f"{self.sha256[:16]}-{self.fingerprint[:16]}"


@dataclass(frozen=True)
class PlannedRecording:
    """One recording with its status and, when processed before, its stored outcome."""

    task: Task
    status: Status
    meta: dict[str, Any] | None = None


@dataclass
class StudyPlan:
    """The study's recordings, their tasks and statuses.

    Attributes
    ----------
    study
        The study file.
    out
        The output folder (path or URL).
    recordings
        In manifest order.
    hashed
        Files actually read to hash them (the others came from the cache).
    seconds
        Time the planning took.
    """

    study: Study
    out: str
    recordings: list[PlannedRecording]
    hashed: int = 0
    seconds: float = 0.0
    effective: dict[tuple[str | None, str | None], Effective] = field(default_factory=dict)

    def counts(self) -> dict[str, int]:
        """Recordings per status (every status present, zeros included)."""
        found = Counter(r.status for r in self.recordings)
        return {s: found.get(s, 0) for s in STATUSES}

    def todo(self, force: bool = False) -> list[Task]:
        """Tasks to run: every recording with ``force``, else the stale and pending ones."""
        return [r.task for r in self.recordings if force or r.status in ("stale", "pending")]


def _devices(study: Study, entries: list[Entry], hashes: HashCache) -> list[str | None]:
    """Each entry's device: the study's, the manifest column's, or detected (one device)."""
    out: list[str | None] = []
    detected: dict[str, list[str]] = {}
    for entry in entries:
        given = study.device or entry.device
        if given is not None:
            if given.lower().endswith((".yaml", ".yml")):
                given = study.resolve_path(given)
            out.append(given)
            continue
        found = hashes.device(entry.path)
        if found is None:
            try:
                found = detect_device(entry.path).id
            except GaitScopeError:
                out.append(None)  # unreadable: the worker reports why
                continue
            hashes.set_device(entry.path, found)
        detected.setdefault(found, []).append(entry.source)
        out.append(found)
    if len(detected) > 1:
        which = "; ".join(f"{d}: {len(s)} file(s), e.g. {s[0]}" for d, s in detected.items())
        raise StudyError(
            f"{study.path}: the recordings are of several devices ({which}); set 'device' in "
            "the study file or give the manifest a 'device' column"
        )
    return out


def _refuse_duplicates(entries: list[Entry], shas: list[str]) -> None:
    first: dict[str, Entry] = {}
    dupes = []
    for entry, sha in zip(entries, shas, strict=True):
        if sha in first:
            dupes.append(f"{entry.source} ({entry.path}) is the same file as {first[sha].source}")
        else:
            first[sha] = entry
    if dupes:
        more = f"; and {len(dupes) - 3} more" if len(dupes) > 3 else ""
        raise StudyError(
            f"{len(dupes)} duplicate recording(s) (same SHA-256): {'; '.join(dupes[:3])}{more}"
        )


def status_of(task: Task, meta: Any, store: Store) -> Status:
    """The recording's status from its outcome ``meta`` (None: missing or not JSON).

    A done outcome in a local folder counts only with its stride part under its name: the
    worker flushes the part's data before its rename, but neither the part's folder entry
    nor the outcome (:func:`gaitscope.study._task.write_recording`), so after a power cut
    the outcome may be on the disk and the part's name not; the recording is then pending
    again. A part under its name is complete (its data reached the disk first)."""
    if not isinstance(meta, dict):
        return "pending"
    if "summary" not in meta:  # written before the summary rows moved into the outcome
        return "stale"
    if meta.get("sha256") == task.sha256 and meta.get("fingerprint") == task.fingerprint:
        if meta.get("status") == "failed":
            return "failed"
        if store.local and not os.path.isfile(store.path(stride_part(task.rid, task.key))):
            return "pending"
        return "done"
    return "stale"


def plan_study(study: Study, out: str | None = None, *, use_hash_cache: bool = True) -> StudyPlan:
    """Hash, fingerprint and look up every recording of ``study``.

    Parameters
    ----------
    study
        From :func:`~gaitscope.study.load_study`.
    out
        Output folder or URL (default: the study's ``outputs.folder``).
    use_hash_cache
        Reuse hashes of unchanged files (size and mtime) from the output folder's cache.

    Raises
    ------
    StudyError
        Missing or duplicate recordings, mixed devices without a device column, an invalid
        configuration for a device.
    """
    started = time.perf_counter()
    root = study.output_folder(out)
    store = Store(root)
    entries = list_entries(study)
    hashes = HashCache(store, use_cache=use_hash_cache)
    shas = hashes.sha256_many([e.path for e in entries])
    _refuse_duplicates(entries, shas)
    devices = _devices(study, entries, hashes)
    configs: dict[tuple[str | None, str | None], Effective] = {}
    recordings = []
    for entry, sha, device in zip(entries, shas, devices, strict=True):
        calibration = entry.calibration or study.calibration
        if device is not None and (device, calibration) not in configs:
            device_spec(device, study)
            configs[(device, calibration)] = effective(study, device, calibration, hashes)
        eff = configs.get((device, calibration))
        task = Task(
            rid=entry.rid,
            path=entry.path,
            source=entry.source,
            sha256=sha,
            fingerprint=eff.fingerprint if eff else "undetected",
            device=device,
            calibration=eff.calibration if eff else calibration,
            processing=eff.config if eff else study.processing.model_dump(mode="json"),
            gait=eff.gait_config if eff else study.gait.model_dump(mode="json"),
            exports=tuple(study.outputs.exports),
            columns=dict(entry.columns),
            out=root,
            stamp=hashes.stamp(entry.path, sha),
        )
        meta = store.read_json(meta_name(entry.rid))
        recordings.append(PlannedRecording(task, status_of(task, meta, store), meta))
    hashes.save()
    return StudyPlan(
        study=study,
        out=root,
        recordings=recordings,
        hashed=hashes.hashed,
        seconds=time.perf_counter() - started,
        effective=configs,
    )

"""``/api/studies``: a study file under a data root, planned by :mod:`gaitscope.study` — its
statuses and its summary table — and run as a job (glue: the study layer does the work). Its
recordings open through ``POST /api/sessions`` like any file."""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

from fastapi import APIRouter

from gaitscope.server._paths import inside, relative_to_root
from gaitscope.server._session_schemas import JobOut
from gaitscope.server._sessions import NotFoundError
from gaitscope.server._study_run import study_run_work, without_path
from gaitscope.server._study_schemas import (
    StudyOpenRequest,
    StudyOut,
    StudyRecordingOut,
    StudyRunRequest,
    StudyValueOut,
)
from gaitscope.server.api.routes.files import data_root
from gaitscope.server.deps import StateDep

router = APIRouter(tags=["studies"])

#: Summary columns that are text, not values.
_TEXT = {"side", "status", "error"}


def _relative(root: Path, path: str) -> str | None:
    try:
        return relative_to_root(root, Path(path))
    except ValueError:
        return None


def _finite(value: Any) -> float | None:
    return None if value is None or not math.isfinite(value) else float(value)


def _values(
    table: Any, front: set[str]
) -> tuple[list[tuple[str, str, str | None]], dict[str, Any]]:
    """The summary's numeric columns (name, unit, label when the results carry one), and per
    recording its rows by side."""
    names = [n for n in table.column_names if n not in front and n not in _TEXT]
    units = []
    for name in names:
        meta = table.schema.field(name).metadata or {}
        label = meta.get(b"label")
        units.append((name, meta.get(b"unit", b"").decode(), label.decode() if label else None))
    by_recording: dict[str, dict[str, dict[str, float | None]]] = {}
    for row in table.select(["recording", "side", *names]).to_pylist():
        values = {n: _finite(row[n]) for n in names}
        by_recording.setdefault(row["recording"], {})[row["side"] or ""] = values
    return units, by_recording


def _catalogue_values(known: list[tuple[str, str, str | None]]) -> list[StudyValueOut]:
    """The summary columns: ``known`` (the results' names, units and labels), then those the
    study layer's catalogue names that the results do not have yet, each with its label (the
    results', else the catalogue's) — so the app labels its axes and columns with their
    units before any recording is done."""
    from gaitscope.study import summary_value_catalogue, value_decimals, value_statistic

    catalogue = summary_value_catalogue()
    seen = {n for n, _, _ in known}
    every = [*known, *((n, u, None) for n, (_, u) in catalogue.items() if n not in seen)]
    return [
        StudyValueOut(
            name=n,
            label=label or catalogue.get(n, (n, ""))[0],
            unit=u,
            decimals=value_decimals(n, u),
            statistic=value_statistic(n),
            in_results=n in seen,
        )
        for n, u, label in every
    ]


#: The statistics whose missing values the study says why of (those the cohort plots offer
#: besides the recording-level values).
_EXPLAINED = ("value", "mean")


def _why(
    values: dict[str, dict[str, float | None]], labels: dict[str, str], warnings: Any
) -> dict[str, str]:
    """Why the recording's ``both`` row lacks a value of a column the plots offer (its
    warning naming it), by column."""
    from gaitscope.study import missing_value_reasons

    both = {n: v for n, v in values.get("both", {}).items() if n in labels}
    return missing_value_reasons(both, labels, warnings or []) if both else {}


def _study_file(state: StateDep, root_index: int, relative: str) -> tuple[Path, Path]:
    """The data root and the study file ``relative`` inside it (404 when there is none)."""
    root = data_root(state.settings, root_index)
    path = inside(root, relative)
    if not path.is_file():
        raise NotFoundError(f"{relative!r} is not a file in data root {root.name!r}")
    return root, path


@router.post("/studies/run", status_code=202)
def start_study_run(request: StudyRunRequest, state: StateDep) -> JobOut:
    """Run the study's stale and pending recordings (every one with ``force``) on a local
    Dask cluster; follow it at ``/api/jobs/{id}/events``, stop it with
    ``/api/jobs/{id}/cancel`` (the recordings not finished stay pending). One study runs at a
    time: 409 while another runs."""
    from gaitscope.study import load_study

    root, path = _study_file(state, request.root, request.path)
    load_study(path)  # a bad study file is the request's answer (400), not the job's
    work = study_run_work(root, request.root, path, request.force)
    job = state.studies.start(state.jobs, work, relative_to_root(root, path))
    return JobOut(**job.snapshot())


@router.get("/studies/run")
def current_study_run(state: StateDep) -> JobOut | None:
    """The study run now running, else the last one of this server (None before any): the
    app shows its progress and Cancel again when the study screen is left and opened again,
    or the page reloaded."""
    job = state.studies.current()
    return JobOut(**job.snapshot()) if job is not None else None


@router.post("/studies/open")
def open_study(request: StudyOpenRequest, state: StateDep) -> StudyOut:
    """Plan the study file (hashes from its cache; nothing is computed) and read the
    summary rows of the recordings analysed with their current inputs."""
    from gaitscope.study import ID_COLUMNS, STANDARD_COLUMNS, load_study, plan_study, read_summary

    root, path = _study_file(state, request.root, request.path)
    plan = plan_study(load_study(path))
    table = read_summary(plan)
    front = {*ID_COLUMNS, *(k for r in plan.recordings for k in r.task.columns)}
    units, by_recording = _values(table, front) if table is not None else ([], {})
    columns = list(dict.fromkeys(k for r in plan.recordings for k in r.task.columns))
    columns.sort(key=lambda c: c not in STANDARD_COLUMNS)  # stable: manifest order otherwise
    values = _catalogue_values(units)
    labels = {v.name: v.label for v in values if v.in_results and v.statistic in _EXPLAINED}
    return StudyOut(
        name=plan.study.name,
        root=request.root,
        path=relative_to_root(root, path),
        results=plan.out,
        counts=plan.counts(),
        columns=columns,
        values=values,
        recordings=[
            StudyRecordingOut(
                recording=r.task.rid,
                path=_relative(root, r.task.path),
                source=r.task.source,
                status=r.status,
                error=without_path(str((r.meta or {}).get("error", "")), r.task.path)
                if r.status == "failed"
                else "",
                columns=r.task.columns,
                values=shown,
                why=_why(shown, labels, (r.meta or {}).get("warnings"))
                if r.status == "done"
                else {},
            )
            for r in plan.recordings
            for shown in (by_recording.get(r.task.rid, {}) if r.status != "stale" else {},)
        ],
    )

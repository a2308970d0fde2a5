"""``/api/gait`` and ``/api/sessions/{id}/gait``: the gait registry (for the options form) and
the gait result of a processed session (summary, tables, cycles, provenance, exports)."""

from __future__ import annotations

import math
from collections.abc import Iterable
from dataclasses import asdict
from typing import TYPE_CHECKING, Annotated, Any

from fastapi import APIRouter, Query, Response

from gaitscope.exceptions import GaitScopeError
from gaitscope.server._gait_schemas import (
    GaitAlgorithmOut,
    GaitCycleOut,
    GaitEntryOut,
    GaitExportRequest,
    GaitParameterOut,
    GaitSummaryOut,
    GaitTableOut,
    GaitUnitOut,
    SummaryLineOut,
)
from gaitscope.server._scratch import scratch_folder, zip_files
from gaitscope.server._sessions import Session
from gaitscope.server.api.routes.exports import _DATA_SUFFIX, _FILE_RESPONSE, _download, _stem
from gaitscope.server.deps import SessionDep, StateDep

if TYPE_CHECKING:
    from gaitscope.gait import GaitResult

router = APIRouter(tags=["gait"])

#: The tables of a gait result the API serves by name.
TABLES = ("strides", "events", "bouts", "turns", "episodes")


def _gait(session: Session) -> GaitResult:
    gait = session.gait
    if gait is None:
        raise GaitScopeError("process the recording first: its gait analysis runs after processing")
    return gait


def _plain(values: Iterable[float]) -> list[float | None]:
    return [float(v) if math.isfinite(v) else None for v in values]


@router.get("/gait/algorithms")
def gait_algorithms() -> list[GaitAlgorithmOut]:
    """Every gait algorithm (built-in and plugins) with its typed parameters."""
    from gaitscope.gait import list_algorithms

    return [GaitAlgorithmOut(**info.to_json()) for info in list_algorithms()]


@router.get("/sessions/{session_id}/gait")
def gait_summary(session: SessionDep) -> GaitSummaryOut:
    """The summary per side, the recording's values, where each side's events come from, the
    warnings and the processed units with the number of events found on each."""
    from gaitscope.gait import summary_lines

    gait = _gait(session)
    rec = session.recording
    found: dict[str, int] = {}
    for unit in gait.events["unit"]:
        found[str(unit)] = found.get(str(unit), 0) + 1
    units = [
        GaitUnitOut(
            unit=u,
            label=spec.label,
            side=spec.side,
            segment=spec.segment,
            events=found.get(u, 0),
        )
        for u in (session.result.units if session.result else ())
        for spec in (rec.device.unit(u),)
    ]
    excluded = gait.strides["excluded"]
    return GaitSummaryOut(
        summary=GaitTableOut(**gait.summary.to_json()),
        lines=[SummaryLineOut(**asdict(line)) for line in summary_lines(gait.summary)],
        overall=GaitTableOut(**gait.overall.to_json()),
        sources=dict(gait.sources),
        warnings=gait.own_warnings(session.result),
        units=units,
        n_strides=len(gait.strides),
        n_measured=int((~excluded).sum()) if len(excluded) else 0,
        config=gait.plan.to_config().model_dump(mode="json"),
    )


@router.get("/sessions/{session_id}/gait/tables/{name}")
def gait_table(name: str, session: SessionDep) -> GaitTableOut:
    """One table of the gait result: ``strides`` (one row per stride, with why a stride is not
    measured), ``events``, ``bouts``, ``turns`` or ``episodes``."""
    if name not in TABLES:
        raise GaitScopeError(f"no gait table {name!r}; tables: {', '.join(TABLES)}")
    return GaitTableOut(**getattr(_gait(session), name).to_json())


@router.get("/sessions/{session_id}/gait/warnings")
def gait_warnings(session: SessionDep) -> list[str]:
    """What could not be measured and why, in plain sentences (the processing's own warnings,
    which the results screen shows, are not repeated)."""
    return _gait(session).own_warnings(session.result)


@router.get("/sessions/{session_id}/gait/parameters")
def gait_parameters(session: SessionDep) -> list[GaitParameterOut]:
    """Every stride parameter's unit and provenance (the algorithm and its parameters)."""
    return [GaitParameterOut(**p.to_json()) for p in _gait(session).parameters.values()]


@router.get("/sessions/{session_id}/gait/catalogue")
def gait_catalogue(session: SessionDep) -> list[GaitEntryOut]:
    """The gait catalogue entries: per side, each stride parameter and each cycle set."""
    from gaitscope.gait import gait_catalogue as catalogue

    return [GaitEntryOut(**e.describe()) for e in catalogue(_gait(session)).values()]


@router.get("/sessions/{session_id}/gait/cycles")
def gait_cycles(
    session: SessionDep,
    curves: Annotated[bool, Query(description="Also every stride's curve.")] = False,
) -> list[GaitCycleOut]:
    """Every cycle set: mean and SD at 0–100 % of the gait cycle, per side."""
    from gaitscope.gait import gait_catalogue as catalogue

    out = []
    for entry in catalogue(_gait(session)).values():
        if entry.kind != "cycle":
            continue
        cycle = _gait(session).cycles[f"{entry.side}/{entry.parameter}"]
        out.append(
            GaitCycleOut(
                id=entry.id, cycle=cycle.id, name=entry.name, label=cycle.label, side=cycle.side,
                unit=cycle.unit, n=int(cycle.values.shape[0]), percent=[float(x) for x in entry.x],
                mean=_plain(cycle.mean), sd=_plain(cycle.sd),
                curves=[_plain(row) for row in cycle.values] if curves else None,
                algorithm=cycle.algorithm, params=dict(cycle.params),
            )
        )  # fmt: skip
    return out


def _metadata(session: Session) -> dict[str, Any]:
    from gaitscope.exports import recording_metadata

    return recording_metadata(session.recording)


@router.post("/sessions/{session_id}/gait/exports/strides", response_class=Response,
             responses=_FILE_RESPONSE)  # fmt: skip
def export_strides(request: GaitExportRequest, session: SessionDep, state: StateDep) -> Response:
    """The stride table with units, provenance and the gait configuration as CSV, Parquet,
    HDF5 or MAT; a CSV with its metadata in a sidecar comes as a ZIP of NAME.csv and
    NAME.json."""
    from gaitscope.exports import csv_sidecar, data_format
    from gaitscope.gait import write_strides

    fmt = data_format("", request.format)
    gait = _gait(session)
    name = f"{_stem(session)}_strides{_DATA_SUFFIX[fmt]}"
    with scratch_folder(state.settings) as folder:
        path = write_strides(
            folder / name, gait, fmt, metadata=_metadata(session), lab_names=request.lab_names,
            csv_metadata=request.csv_metadata,
        )  # fmt: skip
        if fmt == "csv" and request.csv_metadata == "sidecar":
            zipped = zip_files([path, csv_sidecar(path)])
            return _download(zipped, f"{_stem(session)}_strides_csv.zip", "zip")
        return _download(path.read_bytes(), name, fmt)


@router.post("/sessions/{session_id}/gait/exports/summary", response_class=Response,
             responses=_FILE_RESPONSE)  # fmt: skip
def export_summary(session: SessionDep, state: StateDep) -> Response:
    """The summary per side, bouts, turns, episodes, parameters' units and provenance and the
    warnings, as JSON."""
    from gaitscope.gait import write_summary

    gait = _gait(session)
    name = f"{_stem(session)}_gait_summary.json"
    with scratch_folder(state.settings) as folder:
        path = write_summary(folder / name, gait, metadata=_metadata(session))
        return Response(
            content=path.read_bytes(),
            media_type="application/json",
            headers={"Content-Disposition": f'attachment; filename="{name}"'},
        )

"""``/api/report/normative`` and ``/api/sessions/{id}/report``: the shipped normative sets and a
session's clinical gait report (HTML or PDF) from ``gaitscope.report``."""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING

from fastapi import APIRouter, Response, UploadFile

from gaitscope.exceptions import GaitScopeError
from gaitscope.server._report_schemas import (
    NormativeSetOut,
    ReportPreviewOut,
    ReportRequest,
    ReportSessionOut,
)
from gaitscope.server.api.routes.exports import _FILE_RESPONSE, _stem
from gaitscope.server.api.routes.gait import _gait
from gaitscope.server.deps import SessionDep, StateDep

if TYPE_CHECKING:
    from gaitscope.report import NormativeSet, ReportModel
    from gaitscope.server._sessions import Session
    from gaitscope.server._state import AppState

router = APIRouter(tags=["report"])

_MEDIA = {"html": "text/html; charset=utf-8", "pdf": "application/pdf"}


def _shipped() -> dict[str, NormativeSet]:
    from gaitscope.report import DEFAULT_NORMATIVE, load_normative

    return {p.stem: load_normative(p) for p in sorted(DEFAULT_NORMATIVE.parent.glob("*.yaml"))}


def _listed(key: str, norms: NormativeSet, uploaded: bool = False) -> NormativeSetOut:
    bands = [*norms.bands, *norms.curves]
    by_age = any(b.age != (None, None) for b in bands)
    by_sex = any(b.sex != "any" for b in bands)
    return NormativeSetOut(
        id=key, name=norms.name, description=norms.description, bands=len(norms.bands),
        curves=len(norms.curves), uploaded=uploaded,
        stratified_by=[*(["age"] if by_age else []), *(["sex"] if by_sex else [])],
    )  # fmt: skip


@router.get("/report/normative")
def normative_sets(state: StateDep) -> list[NormativeSetOut]:
    """The normative sets shipped with GaitScope (the first is the default), then the ones
    uploaded while this server runs."""
    from gaitscope.report import DEFAULT_NORMATIVE

    sets = _shipped()
    order = [DEFAULT_NORMATIVE.stem, *(k for k in sets if k != DEFAULT_NORMATIVE.stem)]
    shipped = [_listed(k, sets[k]) for k in order]
    return shipped + [_listed(k, n, True) for k, n in state.normative_uploads.items()]


@router.post("/report/normative", status_code=201)
async def upload_normative(file: UploadFile, state: StateDep) -> NormativeSetOut:
    """Check an uploaded normative file (YAML) and offer it beside the shipped sets until the
    server stops (it is not saved). A bad field is a 400 naming the file, line and field."""
    from gaitscope.report import parse_normative

    name = Path(file.filename or "normative.yaml").name
    raw = await file.read()
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError:
        raise GaitScopeError(f"{name}: a normative file is UTF-8 text (YAML)") from None
    norms = parse_normative(text, name).model_copy(update={"path": name})
    key = f"upload:{Path(name).stem}"
    state.normative_uploads[key] = norms  # a file uploaded again replaces its earlier version
    return _listed(key, norms, True)


@router.get("/report/sessions")
def report_sessions(state: StateDep) -> list[ReportSessionOut]:
    """The open sessions that are processed (their gait analysed): the second session's
    choices."""
    return [
        ReportSessionOut(id=s.id, file_name=s.display_name, device=s.recording.device.id)
        for s in state.sessions.all()
        if s.gait is not None
    ]


def _model(request: ReportRequest, session: Session, state: AppState) -> ReportModel:
    from gaitscope.report import APP_MADE, build
    from gaitscope.report import Session as ReportSession

    norms = None
    if request.normative is not None:
        sets = {**_shipped(), **state.normative_uploads}
        if request.normative not in sets:
            raise GaitScopeError(
                f"normative: no set {request.normative!r}; sets: {', '.join(sets)}"
            )
        norms = sets[request.normative]
    gait = _gait(session)
    compare = None
    if request.compare_session is not None:
        if request.compare_session == session.id:
            raise GaitScopeError("compare_session: choose another session than this one")
        other = state.sessions.get(request.compare_session)
        if other.gait is None:
            raise GaitScopeError(
                f"compare_session: {other.display_name} is not processed; process it first"
            )
        compare = ReportSession(other.gait, other.result, request.compare_patient)
    return build(
        gait, session.result, patient=request.patient, normative=norms,
        anonymise=request.anonymise, compare=compare, command=APP_MADE,
    )  # fmt: skip


@router.post("/sessions/{session_id}/report", response_class=Response,
             responses=_FILE_RESPONSE)  # fmt: skip
def create_report(request: ReportRequest, session: SessionDep, state: StateDep) -> Response:
    """The clinical gait report of a processed session (and a second one beside it) as one
    self-contained HTML file or a PDF."""
    from gaitscope.report import render_html, render_pdf

    model = _model(request, session, state)
    stem = "anonymised_report" if request.anonymise else f"{_stem(session)}_report"
    body = render_pdf(model) if request.format == "pdf" else render_html(model).encode("utf-8")
    return Response(
        content=body,
        media_type=_MEDIA[request.format],
        headers={"Content-Disposition": f'attachment; filename="{stem}.{request.format}"'},
    )


@router.post("/sessions/{session_id}/report/preview")
def preview_report(
    request: ReportRequest, session: SessionDep, state: StateDep
) -> ReportPreviewOut:
    """The HTML report for the dialog's preview, with the comparison's and the gait
    analysis's warnings and the normative bands used (shown beside it)."""
    from gaitscope.report import render_html

    model = _model(request, session, state)
    warnings = [*(model.comparison.warnings if model.comparison else []),
                *model.quality.gait_warnings]  # fmt: skip
    return ReportPreviewOut(
        html=render_html(model), warnings=warnings, bands_used=model.normative.applied
    )

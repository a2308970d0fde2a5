"""Request and answer models of the report routes (`/api/report`, `/api/sessions/{id}/report`)."""

from __future__ import annotations

from typing import Literal

from pydantic import BaseModel, ConfigDict, Field

from gaitscope.report import PatientInfo


class NormativeSetOut(BaseModel):
    """One shipped normative set the report can use."""

    model_config = ConfigDict(json_schema_serialization_defaults_required=True)

    id: str = Field(description="The set's id (its file name without .yaml).")
    name: str
    description: str = ""
    bands: int = Field(description="Number of parameter bands in the set.")
    curves: int = Field(default=0, description="Number of cycle-curve bands in the set.")
    uploaded: bool = Field(default=False, description="Uploaded by the user (this run only).")
    stratified_by: list[Literal["age", "sex"]] = Field(
        default_factory=list,
        description="The patient fields some of its bands are for (a band of an age range is "
        "not applied when the patient's age is not known).",
    )


class ReportSessionOut(BaseModel):
    """An open session whose gait analysis a report can use (as the second session)."""

    id: str
    file_name: str
    device: str


class ReportRequest(BaseModel):
    """Body of ``POST /api/sessions/{id}/report``."""

    model_config = ConfigDict(extra="forbid")

    format: Literal["html", "pdf"] = Field(default="html", description="html or pdf.")
    patient: PatientInfo = Field(default_factory=PatientInfo, description="Header fields.")
    anonymise: bool = Field(default=False, description="Drop names and shift every date.")
    normative: str | None = Field(
        default=None,
        description="A shipped or uploaded normative set's id (default: the healthy-adult set).",
    )
    compare_session: str | None = Field(
        default=None, description="Another processed session to put beside this one."
    )
    compare_patient: PatientInfo | None = Field(
        default=None, description="Header fields of the second session."
    )


class ReportPreviewOut(BaseModel):
    """The HTML report of a session with what a reader of the dialog should know first."""

    html: str = Field(description="The self-contained HTML report.")
    warnings: list[str] = Field(description="The comparison's and the gait analysis's warnings.")
    bands_used: list[str] = Field(description="The normative bands (and curve bands) applied.")

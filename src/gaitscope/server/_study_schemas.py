"""Response and request models of the study routes (the front end's types come from them)."""

from __future__ import annotations

from typing import Literal

from pydantic import BaseModel, Field

from gaitscope.server.schemas import _Out


class StudyOpenRequest(BaseModel):
    """Body of ``POST /api/studies/open``: a study file inside a data root."""

    root: int = Field(ge=0)
    path: str = Field(description="The study file (study.yaml), relative to the data root.")


class StudyRunRequest(BaseModel):
    """Body of ``POST /api/studies/run``: run a study file's stale and pending recordings."""

    root: int = Field(default=0, ge=0)
    path: str = Field(description="The study file (study.yaml), relative to the data root.")
    force: bool = Field(default=False, description="Recompute every recording, up to date or not.")


class StudyValueOut(_Out):
    """A numeric column of the study's summary table, its label and its unit (from the
    results, else from the gait value catalogue: known before any recording is done) and the
    decimals it is shown with (``gaitscope.study.value_decimals``)."""

    name: str
    label: str
    unit: str
    decimals: int
    statistic: str = Field(
        description="What it holds (gaitscope.study.value_statistic): 'value' (a "
        "recording-level value), else the statistic of a stride parameter ('mean', 'n', "
        "'sd', 'cv_pct', 'median', 'si_pct')."
    )
    in_results: bool = Field(
        description="Whether the study's results have this column (False: only the "
        "catalogue names it, no recording analysed has it)."
    )


class StudyRecordingOut(_Out):
    """One recording of the study: its status, error, manifest columns and summary values."""

    recording: str = Field(description="The recording's id in the study.")
    path: str | None = Field(
        description="The file relative to the data root (None: outside it, cannot be opened)."
    )
    source: str = Field(description="Where the study lists it (manifest line or glob).")
    status: Literal["done", "stale", "failed", "pending"]
    error: str
    columns: dict[str, str] = Field(description="The manifest's columns (subject, group, …).")
    values: dict[str, dict[str, float | None]] = Field(
        description="Per side (left, right, both) the summary values, by column name."
    )
    why: dict[str, str] = Field(
        default_factory=dict,
        description="Per recording-level value or parameter mean the recording has no value "
        "of, the recording's warning that says why (gaitscope.study.missing_value_reasons), "
        "when one does.",
    )


class StudyOut(_Out):
    """A planned study: counts per status, the manifest columns, the summary's columns."""

    name: str
    root: int
    path: str
    results: str = Field(description="The output folder.")
    counts: dict[str, int]
    columns: list[str] = Field(description="The manifest columns, in manifest order.")
    values: list[StudyValueOut]
    recordings: list[StudyRecordingOut]

"""The report model: every number, flag and sentence of a clinical gait report.

The model is built from a :class:`~gaitscope.gait.GaitResult` (and the processed recording)
by :func:`gaitscope.report.build` and rendered to HTML or PDF separately, so tests check the
numbers here, not pixels. Values are plain floats in the gait layer's units (None where not
measured); JSON-friendly throughout (``model_dump(mode="json")``).
"""

from __future__ import annotations

from typing import Literal

from pydantic import BaseModel, ConfigDict, Field

from gaitscope.devices import unit_display_name
from gaitscope.gait import limit_text
from gaitscope.report._format import sig
from gaitscope.report._patient import PatientInfo

Flag = Literal["low", "high"]
Side = Literal["left", "right", "both"]


class _Model(BaseModel):
    model_config = ConfigDict(frozen=True)


class Header(_Model):
    """Who, what and with which software."""

    title: str
    patient: PatientInfo
    anonymised: bool = Field(description="Names dropped and dates shifted.")
    file_name: str | None
    sha256: str
    device_id: str
    device_label: str
    recording_format: str | None
    units: list[str]
    unit_labels: dict[str, str] = Field(
        default_factory=dict,
        description="Unit id → the name the report shows (the device description's label).",
    )
    start_time: str | None = Field(description="First sample's wall-clock time (ISO), shifted "
                                   "when anonymised.")  # fmt: skip
    duration_s: float | None
    gaitscope_version: str
    created: str = Field(description="When the report was built (ISO, UTC).")

    def unit_name(self, unit_id: str) -> str:
        """The name the report shows for a unit ("Right Shank", never "right_shank")."""
        return self.unit_labels.get(unit_id) or unit_display_name(None, unit_id)


class BandUse(_Model):
    """The normative band a value was compared with."""

    low: float | None = Field(description="Lower limit (None: one-sided or a reference).")
    high: float | None
    mean: float | None
    unit: str
    stratum: str
    source: str = Field(description="Source key; the citation is in the report's normative.")
    note: str = ""
    reference_only: bool = False

    def describe(self, decimals: int = 0) -> str:
        """The band in words ("≥ 1 m/s", "0.943–1.06", "ref. 113 steps/min"); its limits with
        at least ``decimals`` decimals, those of a value flagged against it."""
        u = f" {self.unit}" if self.unit and self.unit != "%" else self.unit
        if self.reference_only and self.mean is not None:
            return f"ref. {sig(self.mean)}{u}"
        if self.low is not None and self.high is not None:
            return f"{limit_text(self.low, decimals)}–{limit_text(self.high, decimals)}{u}"
        if self.low is not None:
            return f"≥ {limit_text(self.low, decimals)}{u}"
        return f"≤ {limit_text(self.high or 0.0, decimals)}{u}"


class SideValue(_Model):
    """One side's statistics of one parameter (the gait layer's summary row)."""

    n: int
    mean: float | None
    sd: float | None
    cv_pct: float | None
    median: float | None
    flag: Flag | None = None
    cv_flag: Flag | None = None


class SummaryRow(_Model):
    """One parameter on the summary page: per side and both, asymmetry and bands."""

    parameter: str
    label: str
    unit: str
    core: bool = Field(description="One of the summary page's headline parameters.")
    left: SideValue
    right: SideValue
    both: SideValue
    symmetry_index_pct: float | None
    symmetry_ratio: float | None
    band: BandUse | None = None
    cv_band: BandUse | None = None
    symmetry_band: BandUse | None = None
    symmetry_flag: Flag | None = None
    decimals: int = Field(description="Decimals of its means and SDs (gaitscope.gait._display).")


class OverallValue(_Model):
    """A recording-level value (strides, bouts, walking time, distance, cadence, speed)."""

    name: str
    label: str
    value: float | None
    unit: str
    decimals: int = Field(description="Decimals it is written with (gaitscope.gait._display).")


class Normative(_Model):
    """Which normative set was used, which of its bands applied and which did not, and why."""

    name: str
    path: str | None
    description: str
    citations: dict[str, str] = Field(description="Source key → citation, of the bands used.")
    applied: list[str]
    not_applied: list[str]


class CurveBandUse(_Model):
    """The normative band drawn behind a cycle curve: 101 points, 0-100 % of the cycle."""

    low: list[float]
    high: list[float]
    unit: str
    stratum: str
    source: str
    note: str = ""


class Curve(_Model):
    """A cycle-normalised curve of one side: mean ± SD over the strides (101 points)."""

    id: str
    name: str
    side: Literal["left", "right"]
    label: str
    unit: str
    n_strides: int
    mean: list[float | None]
    sd: list[float | None]
    algorithm: str
    band: CurveBandUse | None = None


class StrideSeries(_Model):
    """Stride-by-stride values of one side over the recording (variability plots)."""

    side: Literal["left", "right"]
    time_s: list[float] = Field(description="Initial contact of each stride (s).")
    stride_time: list[float | None]
    stride_length: list[float | None]
    turning: list[bool]
    excluded: list[bool]


class Interval(_Model):
    """A period of the recording (a turn, a bout, a disturbed magnetic field), seconds."""

    start_s: float
    end_s: float


class TurnRow(_Model):
    """One turn."""

    turn: int
    start_s: float
    end_s: float
    duration_s: float
    angle_deg: float | None
    direction: str
    unit: str
    algorithm: str


class BoutRow(_Model):
    """One walking bout."""

    bout: int
    start_s: float
    end_s: float
    duration_s: float
    n_strides: int
    n_steps: int | None = Field(
        default=None,
        description="Steps in the bout (of unknown side in a bout of steps); None when the "
        "other foot is not seen.",
    )
    n_left: int
    n_right: int
    n_turning: int
    cadence_spm: float | None
    gait_speed_m_s: float | None
    distance_m: float | None


class EpisodeRow(_Model):
    """An episode (freezing of gait)."""

    kind: str
    start_s: float
    end_s: float
    duration_s: float
    unit: str


class QualityItem(_Model):
    """One data-quality finding of one unit (gap, dropped/repeated samples, saturation...)."""

    unit: str
    kind: str
    message: str
    count: int


class MagneticTrace(_Model):
    """The magnetic field's norm and dip over time for one unit, with its disturbed periods."""

    unit: str
    time_s: list[float]
    norm: list[float | None]
    norm_unit: str
    dip_deg: list[float | None]
    reference_norm: float
    reference_dip_deg: float
    norm_tolerance_pct: float
    dip_tolerance_deg: float
    disturbed: list[Interval]
    disturbed_s: float


class ExclusionCount(_Model):
    """How many strides were not measured for one reason."""

    reason: str
    count: int


class Quality(_Model):
    """Data quality: per-unit findings, magnetic field, strides not measured and why."""

    items: list[QualityItem]
    signal_warnings: list[str]
    gait_warnings: list[str]
    magnetic: list[MagneticTrace]
    excluded: list[ExclusionCount]
    n_strides: int
    n_turning: int


class Methods(_Model):
    """What produced the numbers, so the report can be reproduced."""

    command: str
    calibration_set: str | None
    calibration_files: dict[str, dict[str, str]]
    orientation: dict[str, dict[str, dict[str, object]]]
    gait_config: dict[str, object]
    sources: dict[str, str] = Field(description="Side → event detector@unit.")
    parameters: list[dict[str, str]] = Field(description="Per parameter: name, unit, "
                                             "algorithm, definition.")  # fmt: skip
    frame: str | None
    versions: dict[str, str]


class ComparisonRow(_Model):
    """One parameter and side in both sessions."""

    parameter: str
    label: str
    unit: str
    side: Side
    this: float | None
    other: float | None
    difference: float | None = Field(description="This session minus the other.")
    change: float | None = Field(description="The change that counts (MDC or meaningful).")
    change_kind: str | None
    change_source: str | None
    exceeds: bool | None = Field(description="|difference| ≥ change (None: no change known).")
    decimals: int = Field(description="Decimals of the values (gaitscope.gait._display).")


class Comparison(_Model):
    """A second session beside this one."""

    header: Header
    rows: list[ComparisonRow]
    overall: list[tuple[str, str, int, float | None, float | None]] = Field(
        description="(label, unit, decimals, this, other) of the recording-level values."
    )
    curves: list[Curve]
    warnings: list[str]
    citations: dict[str, str]


class ReportModel(_Model):
    """A clinical gait report of one recording (and optionally a second session)."""

    header: Header
    summary: list[SummaryRow]
    overall: list[OverallValue]
    normative: Normative
    findings: list[str]
    curves: list[Curve]
    strides: list[StrideSeries]
    turns: list[TurnRow]
    bouts: list[BoutRow]
    episodes: list[EpisodeRow]
    quality: Quality
    methods: Methods
    comparison: Comparison | None = None
    table_decimals: dict[str, dict[str, int | None]] = Field(
        default_factory=dict,
        description="Per table (turns, bouts, episodes), each column's decimals "
        "(gaitscope.gait.Table.decimals_of).",
    )
    has_gait: bool = Field(description="Whether any stride was found.")
    has_steps: bool = Field(
        default=False,
        description="Whether, without strides, walking bouts of steps whose sides are unknown "
        "were found (a trunk unit without a gyroscope: cadence and walking time, no stride "
        "parameters).",
    )

    def row(self, parameter: str) -> SummaryRow:
        """The summary row of one parameter."""
        for r in self.summary:
            if r.parameter == parameter:
                return r
        from gaitscope.exceptions import GaitScopeError

        known = ", ".join(r.parameter for r in self.summary)
        raise GaitScopeError(f"the report has no parameter {parameter!r}; it has: {known}")

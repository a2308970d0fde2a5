"""Comparison mode: a second session's values beside this one's, their difference and
whether it exceeds the change that counts (an MDC or a meaningful change, with its source)."""

from __future__ import annotations

from gaitscope.report._model import Comparison, ComparisonRow, ReportModel, SummaryRow
from gaitscope.report._normative import NormativeSet


def _warnings(this: ReportModel, other: ReportModel) -> list[str]:
    a, b = this.header, other.header
    out = []
    if a.device_id != b.device_id:
        out.append(
            f"The sessions were recorded with different devices ({a.device_label} and "
            f"{b.device_label}): differences may come from the devices, not the patient."
        )
    ida, idb = a.patient.id, b.patient.id
    if ida and idb and ida != idb:
        out.append(f"The sessions belong to different patient ids ({ida} and {idb}).")
    elif bool(ida) != bool(idb):
        out.append("Only one session has a patient id: check that both are the same patient.")
    if a.sha256 == b.sha256 and a.sha256 != "unknown":
        out.append("Both sessions are the same recording file (identical SHA-256).")
    return out


def comparison(this: ReportModel, other: ReportModel, normative: NormativeSet) -> Comparison:
    """``other`` beside ``this``: per parameter and side, values, difference (this − other)."""
    theirs: dict[str, SummaryRow] = {r.parameter: r for r in other.summary}
    rows = []
    citations: dict[str, str] = {}
    for mine in this.summary:
        their = theirs.get(mine.parameter)
        change = next(
            (c for c in normative.changes
             if c.parameter == mine.parameter and c.statistic == "mean" and c.unit == mine.unit),
            None,
        )  # fmt: skip
        if change is not None:
            citations[change.source] = normative.citation(change.source)
        for side in ("left", "right", "both"):
            a = getattr(mine, side).mean
            b = getattr(their, side).mean if their is not None else None
            diff = a - b if a is not None and b is not None else None
            rows.append(
                ComparisonRow(
                    parameter=mine.parameter, label=mine.label, unit=mine.unit, side=side,
                    this=a, other=b, difference=diff,
                    change=change.value if change else None,
                    change_kind=change.kind_label if change else None,
                    change_source=change.source if change else None,
                    exceeds=(abs(diff) >= change.value) if change and diff is not None else None,
                    decimals=mine.decimals,
                )
            )  # fmt: skip
    other_overall = {o.name: o.value for o in other.overall}
    overall = [
        (o.label, o.unit, o.decimals, o.value, other_overall.get(o.name)) for o in this.overall
    ]
    return Comparison(
        header=other.header, rows=rows, overall=overall, curves=other.curves,
        warnings=_warnings(this, other), citations=citations,
    )  # fmt: skip

"""The report model as display text: the one place numbers are formatted, so the HTML and
the PDF show the same digits."""

from __future__ import annotations

from typing import Any

import yaml

from gaitscope.gait import cv_means_something, symmetry_means_something
from gaitscope.report._format import sig, value_text
from gaitscope.report._model import BandUse, Flag, ReportModel, SideValue, SummaryRow

FLAG_TEXT = {"low": "▼", "high": "▲"}


def _mean_sd(v: SideValue, unit: str) -> str:
    if v.n == 0 or v.mean is None:
        return "–"
    sd = f" ± {sig(v.sd, 2)}" if v.sd is not None else ""
    return f"{sig(v.mean)}{sd}"


def _percent(x: float | None, *, signed: bool) -> str:
    """A CV or SI: 2 significant digits, whole numbers from 100 % (a mean near 0), no -0.0."""
    if x is None:
        return "–"
    if abs(x) >= 100:
        return f"{x:+.0f}" if signed else f"{x:.0f}"
    if abs(x) < 0.05:
        return "0.0"
    return f"{x:+.1f}" if signed else f"{x:.2g}"


def _cell(text: str, flag: Flag | None = None) -> dict[str, Any]:
    return {"text": text + (f" {FLAG_TEXT[flag]}" if flag else ""), "flag": flag or ""}


def _band(band: BandUse | None) -> str:
    return f"{band.describe()} [{band.source}]" if band is not None else ""


def _summary_row(r: SummaryRow) -> dict[str, Any]:
    # no CV or SI where they mean nothing (gw02's turning angle: CV 7946 %), by the gait
    # layer's rule (gait._summary_lines), as the CLI and the app's Gait screen show it; the
    # model keeps the gait layer's numbers
    cv = r.both.cv_pct if cv_means_something(r.both.mean, r.both.sd) else None
    shown = symmetry_means_something(r.left.mean, r.left.sd, r.right.mean, r.right.sd)
    sym = r.symmetry_index_pct if shown else None
    labelled = (("", r.band), ("CV ", r.cv_band), ("R/L ", r.symmetry_band))
    bands = [prefix + _band(b) for prefix, b in labelled if b is not None]
    return {
        "label": r.label,
        "unit": r.unit,
        "cells": [
            _cell(_mean_sd(r.left, r.unit), r.left.flag),
            _cell(_mean_sd(r.right, r.unit), r.right.flag),
            _cell(_mean_sd(r.both, r.unit), r.both.flag),
            _cell(_percent(cv, signed=False), r.both.cv_flag),
            _cell(_percent(sym, signed=True), r.symmetry_flag),
        ],
        "n": f"{r.left.n}/{r.right.n}",
        "band": "; ".join(bands),
    }


def _seconds(x: float | None) -> str:
    if x is None:
        return "–"
    m, s = divmod(x, 60)
    return f"{int(m)} min {s:.0f} s" if m else f"{s:.1f} s"


def _header(h: Any) -> list[tuple[str, str]]:
    p = h.patient
    age = p.age_years()
    rows = [
        ("Patient id", p.id or "–"),
        ("Name", p.name or ("(removed)" if h.anonymised else "–")),
        ("Age, sex", f"{age:g} y" if age is not None else "–"),
        ("Session date", str(p.session_date) if p.session_date else "–"),
        ("Condition", p.condition or "–"),
        ("Clinician", p.clinician or ("(removed)" if h.anonymised else "–")),
        ("Notes", p.notes or "–"),
    ]
    rows[2] = ("Age, sex", f"{rows[2][1]}, {p.sex or '–'}")
    return rows


def _recording(h: Any) -> list[tuple[str, str]]:
    return [
        ("File", h.file_name or "–"),
        ("SHA-256", h.sha256),
        ("Device", f"{h.device_label} ({h.device_id})"),
        ("Units", ", ".join(h.unit_name(u) for u in h.units) or "–"),
        ("Recorded", h.start_time.replace("T", " ") if h.start_time else "–"),
        ("Duration", _seconds(h.duration_s)),
        ("GaitScope", h.gaitscope_version),
        ("Report built", h.created),
    ]


def _overall(model: ReportModel) -> list[tuple[str, str]]:
    out = []
    for o in model.overall:
        if o.value is None:
            text = "–"
        elif o.unit == "":
            text = f"{o.value:.0f}"
        elif o.unit == "s":
            text = _seconds(o.value)
        else:
            text = value_text(o.value, o.unit)
        out.append((o.label, text))
    return out


def _signed(x: float | None) -> str:
    return "–" if x is None else ("+" if x > 0 else "") + sig(x)


def _triple(values: list[float | None]) -> str:
    return " / ".join(value_text(v, "") for v in values)


def _comparison(model: ReportModel) -> dict[str, Any] | None:
    c = model.comparison
    if c is None:
        return None
    by_parameter: dict[str, dict[str, Any]] = {}
    for r in c.rows:
        by_parameter.setdefault(r.parameter, {"label": r.label, "unit": r.unit})[r.side] = r
    rows, only_here = [], []
    for p in by_parameter.values():
        sides = [p["left"], p["right"], p["both"]]
        if all(r.other is None for r in sides):
            only_here.append(p["label"])
            continue
        both = p["both"]
        rows.append({
            "label": p["label"], "unit": p["unit"] or "–",
            "this": _triple([r.this for r in sides]), "other": _triple([r.other for r in sides]),
            "difference": " / ".join(_signed(r.difference) for r in sides),
            "change": f"{both.change:g} ({both.change_kind}, {both.change_source})"
            if both.change else "",
            "exceeds": {True: "yes", False: "no", None: ""}[both.exceeds],
        })  # fmt: skip
    return {
        "patient": _header(c.header),
        "recording": _recording(c.header),
        "warnings": c.warnings,
        "rows": rows,
        "only_here": only_here,
        "overall": [
            (label, value_text(a, unit), value_text(b, unit)) for label, unit, a, b in c.overall
        ],
        "citations": c.citations,
    }


def _source(h: Any, source: str) -> str:
    """``shank_gyro@left_shank`` → ``shank_gyro on Left Shank``."""
    algorithm, _, unit = source.partition("@")
    return f"{algorithm} on {h.unit_name(unit)}" if unit else source


def view(model: ReportModel) -> dict[str, Any]:
    """Display text of every section (JSON-friendly), for the HTML and typst templates."""
    h = model.header
    q = model.quality
    m = model.methods
    return {
        "title": h.title,
        "anonymised": h.anonymised,
        "patient": _header(h),
        "recording": _recording(h),
        "has_gait": model.has_gait,
        "has_steps": model.has_steps,
        "curve_bands": any(c.band is not None for c in model.curves),
        "overall": _overall(model),
        "findings": model.findings,
        "summary_core": [_summary_row(r) for r in model.summary if r.core],
        "summary_other": [_summary_row(r) for r in model.summary if not r.core],
        "normative": {
            "name": model.normative.name,
            "path": model.normative.path or "",
            "applied": model.normative.applied,
            "not_applied": model.normative.not_applied,
            "citations": model.normative.citations,
        },
        "turns": [
            [
                str(t.turn + 1),
                f"{t.start_s:.1f}",
                f"{t.duration_s:.1f}",
                "–" if t.angle_deg is None else f"{t.angle_deg:+.0f}",
                t.direction,
                h.unit_name(t.unit),
            ]
            for t in model.turns
        ],
        "bouts": [
            [
                str(b.bout + 1),
                f"{b.start_s:.1f}",
                f"{b.duration_s:.1f}",
                str(b.n_strides),
                "–" if b.n_steps is None else str(b.n_steps),
                f"{b.n_left}/{b.n_right}" if b.n_strides else "–",  # steps: sides unknown
                str(b.n_turning) if b.n_strides else "–",
                value_text(b.cadence_spm, ""),
                value_text(b.gait_speed_m_s, ""),
                value_text(b.distance_m, ""),
            ]
            for b in model.bouts
        ],
        "episodes": [
            [e.kind, f"{e.start_s:.1f}", f"{e.duration_s:.1f}", h.unit_name(e.unit)]
            for e in model.episodes
        ],
        "quality": {
            "items": [
                [h.unit_name(i.unit), i.kind.replace("_", " "), str(i.count), i.message]
                for i in q.items
            ],
            "signal_warnings": q.signal_warnings,
            "gait_warnings": q.gait_warnings,
            "excluded": [[e.reason, str(e.count)] for e in q.excluded],
            "n_strides": q.n_strides,
            "n_turning": q.n_turning,
        },
        "methods": {
            "command": m.command,
            "calibration": m.calibration_set or "–",
            "calibration_files": [
                f"{h.unit_name(u)} {s}: {f}"
                for u, fs in m.calibration_files.items()
                for s, f in fs.items()
            ],
            "frame": m.frame or "–",
            "orientation": [
                f"{h.unit_name(unit)}: "
                + "; ".join(
                    f"{alg}" + (f" ({', '.join(f'{k}={v}' for k, v in p.items())})" if p else "")
                    for alg, p in algs.items()
                )
                for unit, algs in m.orientation.items()
            ],
            "sources": [f"{side}: {_source(h, src)}" for side, src in m.sources.items()],
            # the settings that are set (an unset one is its default when read back)
            "gait_config": yaml.safe_dump(
                {k: v for k, v in m.gait_config.items() if v is not None},
                sort_keys=False,
                width=90,
            ).strip(),
            "parameters": [
                [p["label"], p["unit"] or "–", p["algorithm"], p["description"]]
                for p in m.parameters
            ],
            "versions": ", ".join(f"{k} {v}" for k, v in m.versions.items()),
        },
        "comparison": _comparison(model),
    }

"""The report's findings: plain sentences generated from the flags, nothing else.

One sentence per parameter whose mean (per side, or both sides together), variability (CV)
or left–right symmetry lies outside the normative band; one on freezing episodes; when no
walking was found, that alone. No free text is invented: every sentence states a number of
the report, the band and its source key.
"""

from __future__ import annotations

from collections.abc import Mapping

from gaitscope._words import counted
from gaitscope.gait import PERCENT_DECIMALS, RATIO, GaitResult, decimals_beyond, value_text
from gaitscope.report._model import BandUse, OverallValue, SideValue, SummaryRow

_WORD = {"low": "below", "high": "above"}


def _band(band: BandUse, decimals: int = 0) -> str:
    return f"the band {band.describe(decimals)} ({band.stratum}; {band.source})"


def _decimals(value: float | None, band: BandUse, decimals: int) -> int:
    return decimals_beyond(value, band.low, band.high, decimals)


def _beyond(value: float | None, band: BandUse, decimals: int, unit: str) -> str:
    """A flagged value written with the decimals that keep it beyond the band's limit."""
    return value_text(value, _decimals(value, band, decimals), unit)


def _mean_sentence(row: SummaryRow) -> str | None:
    band = row.band
    if band is None:
        return None
    sides: dict[str, SideValue] = {"left": row.left, "right": row.right}
    flagged = {s: v for s, v in sides.items() if v.flag is not None}
    if row.both.flag is not None and (len(flagged) == 2 or not flagged):
        assert row.both.flag is not None
        both = _beyond(row.both.mean, band, row.decimals, row.unit)
        d = _decimals(row.both.mean, band, row.decimals)
        return f"{row.label} {both} (both sides) is {_WORD[row.both.flag]} {_band(band, d)}."
    parts = [
        f"{s} {_beyond(v.mean, band, row.decimals, row.unit)} {_WORD[v.flag]}"  # type: ignore[index]
        for s, v in flagged.items()
    ]
    if not parts:
        return None
    d = max(_decimals(v.mean, band, row.decimals) for v in flagged.values())
    return f"{row.label}: {' and '.join(parts)} {_band(band, d)}."


def findings(
    summary: list[SummaryRow], overall: list[OverallValue], gait: GaitResult, has_gait: bool,
    has_steps: bool = False, segments: Mapping[str, str] | None = None,
) -> list[str]:  # fmt: skip
    """Plain-language findings outside the normative bands (or, from steps whose sides are
    unknown, what was and was not measured; ``segments``: each unit's segment)."""
    if has_steps:
        return [_steps_sentence(overall), *_freezing(gait, segments)]
    if not has_gait and "n_strides" not in {o.name for o in overall}:  # nothing assessable
        return ["No gait could be assessed in this recording: the data checks left out the "
                "sensors needed to find steps on every unit (the data quality section says "
                "why); nothing is measured."]  # fmt: skip
    if not has_gait:
        reasons = "; ".join(gait.warnings) or "no strides were detected"
        return [f"No walking was found in this recording ({reasons}); no gait parameters."]
    out = []
    for row in summary:
        sentence = _mean_sentence(row)
        if sentence:
            out.append(sentence)
        if row.cv_band is not None and row.both.cv_flag is not None:
            cv = _beyond(row.both.cv_pct, row.cv_band, PERCENT_DECIMALS, "%")
            d = _decimals(row.both.cv_pct, row.cv_band, PERCENT_DECIMALS)
            out.append(
                f"{row.label} variability (CV {cv}) is "
                f"{_WORD[row.both.cv_flag]} {_band(row.cv_band, d)}."
            )
        if row.symmetry_band is not None and row.symmetry_flag is not None:
            out.append(_symmetry_sentence(row, row.symmetry_band))
    out.extend(_freezing(gait, segments))
    if not out:
        out.append("No parameter with a normative band lies outside it.")
    return out


def _symmetry_sentence(row: SummaryRow, band: BandUse) -> str:
    """The asymmetry outside its band, said in the statistic the band is on: the ratio R/L
    (no unit) or the signed symmetry index (%), the other in brackets."""
    ratio, si = row.symmetry_ratio, row.symmetry_index_pct
    if band.unit == "":
        d = _decimals(ratio, band, RATIO)
        return (
            f"{row.label} is asymmetric: right/left ratio {_beyond(ratio, band, RATIO, '')} "
            f"(SI {value_text(si, PERCENT_DECIMALS, '%')}) is outside {_band(band, d)}."
        )
    d = _decimals(si, band, PERCENT_DECIMALS)
    return (
        f"{row.label} is asymmetric: symmetry index {_beyond(si, band, PERCENT_DECIMALS, '%')} "
        f"(right/left ratio {value_text(ratio, RATIO, '')}) is outside {_band(band, d)}."
    )


#: Segments whose units are the legs, for the freezing sentence (Daphnet's shanks and thighs).
_LEGS = frozenset(("shank", "thigh", "foot"))


def _freezing(gait: GaitResult, segments: Mapping[str, str] | None = None) -> list[str]:
    """How many freezing-of-gait episodes, and their time (none: no sentence), said as coming
    from the legs only when a leg unit was among the units that found them (``segments``:
    each unit's segment; unknown: the units' movement)."""
    freezing = [e for e in gait.episodes.rows() if e["kind"] == "freezing"]
    if not freezing:
        return []
    total = sum(float(e["duration_s"]) for e in freezing)
    seconds = value_text(total, gait.episodes.decimals_of("duration_s") or 0, "s")
    episodes = counted(len(freezing), "possible freezing-of-gait episode")
    used = {segments.get(n, "") for e in freezing for n in str(e["unit"]).split("+")} \
        if segments is not None else set()  # fmt: skip
    if used & _LEGS:
        source = "the legs' trembling frequency"
    elif used and "" not in used:
        source = f"the {' and '.join(sorted(used))}'s trembling frequency"
    else:
        source = "the trembling frequency of the units' movement"
    return [f"{episodes}, {seconds} in all (from {source}, which turns and shuffling also "
            "raise: confirm on video or by examination)."]  # fmt: skip


def _steps_sentence(overall: list[OverallValue]) -> str:
    """Walking from steps whose sides are unknown: what was measured, and what was not."""
    got = {o.name: o for o in overall}
    bouts, steps = (int(got[n].value or 0) if n in got else 0 for n in ("n_bouts", "n_steps"))

    def text(name: str) -> str:
        o = got.get(name)
        return value_text(None, 0, "") if o is None else value_text(o.value, o.decimals, o.unit)

    return (
        f"Walking was found from steps whose sides are unknown (a trunk unit without a "
        f"gyroscope): {counted(steps, 'step')} in {counted(bouts, 'walking bout')}, "
        f"{text('walking_time_s')} of walking, cadence {text('step_cadence_spm')}. "
        "No stride parameter and no left or right value: they need the steps' sides."
    )

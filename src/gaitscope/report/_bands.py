"""Choosing the normative band of each parameter for the patient's stratum, and flags."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from gaitscope.report._model import BandUse, CurveBandUse, Flag
from gaitscope.report._normative import (
    Band,
    NormativeError,
    NormativeSet,
    Statistic,
    _Stratified,
)
from gaitscope.report._patient import PatientInfo


@dataclass
class BandChooser:
    """Picks, per (parameter, statistic), the first band whose stratum matches the patient
    (a band with limits before a reference-only one) and records what was not applied."""

    normative: NormativeSet
    patient: PatientInfo
    speed_m_s: float | None
    units: dict[str, str]
    applied: list[str] = field(default_factory=list)
    not_applied: list[str] = field(default_factory=list)
    used_sources: set[str] = field(default_factory=set)
    curve_bands: dict[str, CurveBandUse | None] = field(default_factory=dict)

    def _mismatch(self, band: _Stratified) -> str | None:
        lo, hi = band.age
        if lo is not None or hi is not None:
            age = self.patient.age_years()
            if age is None:
                return "the patient's age is not known"
            # An upper limit is a whole year of age, inclusive: 79.5 y is within 70–79 y.
            if (lo is not None and age < lo) or (hi is not None and math.floor(age) > hi):
                return f"the patient's age ({age:g} y) is outside it"
        if band.sex != "any":
            if self.patient.sex is None:
                return "the patient's sex is not known"
            if self.patient.sex != band.sex:
                return f"the patient is {self.patient.sex}"
        lo, hi = band.speed_m_s
        if lo is not None or hi is not None:
            v = self.speed_m_s
            if v is None:
                return "no gait speed was measured"
            if (lo is not None and v < lo) or (hi is not None and v > hi):
                return f"the measured gait speed ({v:.2f} m/s) is outside it"
        return None

    def choose(self, parameter: str, statistic: Statistic) -> BandUse | None:
        """The band used for one statistic of one parameter, or None."""
        candidates = [
            (i, b)
            for i, b in enumerate(self.normative.bands)
            if b.parameter == parameter and b.statistic == statistic
        ]
        matching: list[Band] = []
        for i, band in candidates:
            unit = "%" if statistic in ("cv_pct", "symmetry_index_pct") else self.units[parameter]
            if statistic == "symmetry_ratio":
                unit = ""
            if band.unit != unit:
                where = self.normative.path or self.normative.name
                raise NormativeError(
                    f"{where}: bands.{i} ({parameter}, {statistic}): unit {band.unit!r} differs "
                    f"from the gait layer's {unit!r}"
                )
            why = self._mismatch(band)
            if why is None:
                matching.append(band)
            else:
                self.not_applied.append(
                    f"{parameter} ({statistic}), {band.stratum()} [{band.source}]: {why}"
                )
        if not matching:
            return None
        band = sorted(matching, key=lambda b: b.reference_only)[0]
        low, high = band.limits
        use = BandUse(
            low=None if band.reference_only or low == float("-inf") else low,
            high=None if band.reference_only or high == float("inf") else high,
            mean=band.mean, unit=band.unit, stratum=band.stratum(), source=band.source,
            note=band.note, reference_only=band.reference_only,
        )  # fmt: skip
        self.applied.append(f"{parameter} ({statistic}): {use.describe()}, {use.stratum} "
                            f"[{band.source}]")  # fmt: skip
        self.used_sources.add(band.source)
        return use

    def choose_curve(self, name: str, unit: str, points: int) -> CurveBandUse | None:
        """The band drawn behind the cycle curve ``name`` (resampled to ``points``), or None
        (chosen once per curve: both sides share it)."""
        if name not in self.curve_bands:
            self.curve_bands[name] = self._curve_band(name, unit, points)
        return self.curve_bands[name]

    def _curve_band(self, name: str, unit: str, points: int) -> CurveBandUse | None:
        for i, band in enumerate(self.normative.curves):
            if band.curve != name:
                continue
            if band.unit != unit:
                where = self.normative.path or self.normative.name
                raise NormativeError(
                    f"{where}: curves.{i} ({name}): unit {band.unit!r} differs from the gait "
                    f"layer's {unit!r}"
                )
            why = self._mismatch(band)
            if why is not None:
                self.not_applied.append(f"{name} (curve), {band.stratum()} [{band.source}]: {why}")
                continue
            x = np.linspace(0, 1, points)
            xp = np.linspace(0, 1, len(band.mean))
            mean, sd = np.interp(x, xp, band.mean), np.interp(x, xp, band.sd)
            k = band.sd_multiple
            self.applied.append(f"{name} (curve): mean ± {k:g} SD, {band.stratum()} "
                                f"[{band.source}]")  # fmt: skip
            self.used_sources.add(band.source)
            return CurveBandUse(
                low=[float(v) for v in mean - k * sd], high=[float(v) for v in mean + k * sd],
                unit=unit, stratum=band.stratum(), source=band.source, note=band.note,
            )  # fmt: skip
        return None


def flag(value: float | None, band: BandUse | None) -> Flag | None:
    """ "low" / "high" when ``value`` is outside the band's limits, else None."""
    if value is None or band is None or band.reference_only:
        return None
    if band.low is not None and value < band.low:
        return "low"
    if band.high is not None and value > band.high:
        return "high"
    return None

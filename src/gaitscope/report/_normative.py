"""Normative bands: reference values of gait parameters from healthy people, with sources.

A normative file (YAML) lists *bands* — for one parameter (a column of the gait layer's
stride table, e.g. ``gait_speed``) and one statistic of it (``mean`` of the strides, their
``cv_pct``, or the left–right ``symmetry_ratio`` / ``symmetry_index_pct``) — each either
``mean`` ± ``sd_multiple``·``sd`` or explicit ``low`` / ``high`` limits (one may be left
out: a one-sided band) or only a published ``mean`` (a reference shown beside the value,
never flagged), optionally for a stratum (``age`` range in years, ``sex``, measured
``speed_m_s`` range), with the key of its ``source`` citation. ``curves`` gives bands of
cycle curves (mean and SD at points over 0–100 % of the cycle, drawn behind the curves).
``changes`` lists the smallest
changes between two sessions that are beyond measurement error (``mdc95``) or clinically
meaningful (``meaningful``), also with sources. Every problem is reported with the file, the
line and the field (:class:`NormativeError`).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from functools import cache
from pathlib import Path
from typing import Literal

from pydantic import BaseModel, ConfigDict, Field, ValidationError, model_validator

from gaitscope._yaml import read_user_text
from gaitscope.exceptions import GaitScopeError
from gaitscope.report._yaml_files import located_errors, parse_mapping

#: The default normative set shipped with GaitScope.
DEFAULT_NORMATIVE = Path(__file__).parent / "normative" / "healthy_adults.yaml"

Statistic = Literal["mean", "cv_pct", "symmetry_ratio", "symmetry_index_pct"]
Sex = Literal["any", "female", "male"]


class NormativeError(GaitScopeError):
    """A normative file is missing, not YAML, or has a bad field (named with its line)."""


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


class _Stratified(_Strict):
    """Who a reference value is for (age range in years, sex, measured gait speed range in
    m/s; open where None) and where it comes from."""

    age: tuple[float | None, float | None] = (None, None)
    sex: Sex = "any"
    speed_m_s: tuple[float | None, float | None] = (None, None)
    source: str = Field(min_length=1)
    note: str = ""

    def stratum(self) -> str:
        """The stratum in words ("age 70-79 y, female"; "all adults")."""
        parts = []
        lo, hi = self.age
        if lo is not None or hi is not None:
            parts.append(f"age {_range(lo, hi)} y")
        if self.sex != "any":
            parts.append(self.sex)
        lo, hi = self.speed_m_s
        if lo is not None or hi is not None:
            parts.append(f"speed {_range(lo, hi)} m/s")
        return ", ".join(parts) or "all adults"


class Band(_Stratified):
    """One reference band of one statistic of one parameter, for one stratum."""

    parameter: str = Field(min_length=1)
    statistic: Statistic = "mean"
    unit: str = Field(description="Unit of the band's values ('' for ratios, '%' for CV/SI).")
    mean: float | None = None
    sd: float | None = Field(default=None, gt=0)
    sd_multiple: float = Field(default=2.0, gt=0)
    low: float | None = None
    high: float | None = None

    @model_validator(mode="after")
    def _limits(self) -> Band:
        explicit = self.low is not None or self.high is not None
        if explicit and self.sd is not None:
            raise ValueError("give either mean and sd, or low/high limits, not both")
        if not explicit and self.mean is None:
            raise ValueError("a band needs mean (and sd), or low and/or high")
        if self.low is not None and self.high is not None and self.low >= self.high:
            raise ValueError(f"low ({self.low}) must be below high ({self.high})")
        for name, (a, b) in (("age", self.age), ("speed_m_s", self.speed_m_s)):
            if a is not None and b is not None and a > b:
                raise ValueError(f"{name}: the range [{a}, {b}] is reversed")
        return self

    @property
    def reference_only(self) -> bool:
        """A published mean without a spread: shown beside the value, never flagged."""
        return self.sd is None and self.low is None and self.high is None

    @property
    def limits(self) -> tuple[float, float]:
        """(low, high) of the band; ±inf where it is one-sided (both for a reference)."""
        if self.sd is not None and self.mean is not None:
            k = self.sd_multiple * self.sd
            return self.mean - k, self.mean + k
        low = -math.inf if self.low is None else self.low
        return low, math.inf if self.high is None else self.high


class Change(_Strict):
    """The smallest change of a parameter between sessions that counts, with its source."""

    parameter: str = Field(min_length=1)
    statistic: Statistic = "mean"
    unit: str
    value: float = Field(gt=0)
    kind: Literal["mdc95", "meaningful"]
    source: str = Field(min_length=1)
    note: str = ""

    @property
    def kind_label(self) -> str:
        """Words for :attr:`kind`."""
        return "MDC95" if self.kind == "mdc95" else "meaningful change"


class CurveBand(_Stratified):
    """A normative band of a cycle curve (``knee_flexion``): mean ± ``sd_multiple``·SD at
    evenly spaced points from 0 to 100 % of the gait cycle (resampled to the report's 101)."""

    curve: str = Field(min_length=1, description="Cycle curve name (knee_flexion, foot_pitch).")
    unit: str
    mean: list[float] = Field(min_length=2)
    sd: list[float] = Field(min_length=2)
    sd_multiple: float = Field(default=1.0, gt=0)

    @model_validator(mode="after")
    def _same_length(self) -> CurveBand:
        if len(self.mean) != len(self.sd):
            raise ValueError(f"mean has {len(self.mean)} points but sd {len(self.sd)}")
        if any(v < 0 for v in self.sd):
            raise ValueError("sd must not be negative")
        return self


class NormativeSet(_Strict):
    """A normative file: bands, changes and the citations they refer to."""

    name: str = Field(min_length=1)
    description: str = ""
    sources: dict[str, str] = Field(default_factory=dict)
    bands: list[Band] = Field(default_factory=list)
    changes: list[Change] = Field(default_factory=list)
    curves: list[CurveBand] = Field(default_factory=list)
    path: str | None = Field(default=None, exclude=True)

    @model_validator(mode="after")
    def _sources_exist(self) -> NormativeSet:
        cited = (("bands", [b.source for b in self.bands]),
                 ("changes", [c.source for c in self.changes]),
                 ("curves", [c.source for c in self.curves]))  # fmt: skip
        for kind, keys in cited:
            for i, key in enumerate(keys):
                if key not in self.sources:
                    raise _SourceError(kind, i, key, ", ".join(self.sources) or "none")
        return self

    def citation(self, key: str) -> str:
        """The full citation of a source key."""
        return self.sources.get(key, key)


class _SourceError(ValueError):
    def __init__(self, kind: str, index: int, source: str, known: str) -> None:
        self.loc = (kind, index, "source")
        super().__init__(f"source {source!r} is not among the file's sources ({known})")


def _range(lo: float | None, hi: float | None) -> str:
    if lo is None:
        return f"≤ {hi:g}"
    if hi is None:
        return f"≥ {lo:g}"
    return f"{lo:g}–{hi:g}"


def parse_normative(text: str, where: str) -> NormativeSet:
    """Validate the YAML ``text`` of a normative file; errors name ``where``, line and field."""
    expected = "a normative file is a mapping with name, sources, bands"
    data = parse_mapping(text, where, expected, NormativeError)
    try:
        return NormativeSet.model_validate(data)
    except ValidationError as exc:
        found: list[tuple[Sequence[str | int], str]] = []
        for e in exc.errors():
            error = (e.get("ctx") or {}).get("error")
            if isinstance(error, _SourceError):
                found.append((error.loc, str(error)))
            else:
                found.append((e["loc"], str(error) if error is not None else e["msg"]))
        raise NormativeError(f"{where}: {located_errors(text, found)}") from None


def load_normative(path: str | Path | None = None) -> NormativeSet:
    """Read and validate a normative file (the shipped default when ``path`` is None)."""
    if path is None:
        return default_normative()
    path = Path(path)
    text = read_user_text(path, "normative file", NormativeError)
    # a shipped set by its name (not the installation's folder, which the app's reports gave)
    shipped = path.resolve().parent == DEFAULT_NORMATIVE.resolve().parent
    shown = f"{path.name} (shipped with GaitScope)" if shipped else str(path)
    return parse_normative(text, str(path)).model_copy(update={"path": shown})


@cache
def default_normative() -> NormativeSet:
    """The shipped healthy-adult normative set."""
    text = DEFAULT_NORMATIVE.read_text(encoding="utf-8")
    return parse_normative(text, DEFAULT_NORMATIVE.name).model_copy(
        update={"path": DEFAULT_NORMATIVE.name}
    )

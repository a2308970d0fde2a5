"""The result of gait analysis: stride table, events, bouts, turns, summary, cycles."""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

from gaitscope.gait._config import GaitPlan
from gaitscope.gait._table import Table
from gaitscope.gait._types import CycleSet

if TYPE_CHECKING:
    from gaitscope.pipeline import Result


@dataclass(frozen=True)
class ParameterInfo:
    """What a stride parameter is and where it comes from (its provenance).

    Attributes
    ----------
    name, label, unit
        Column name (``stride_length``), display label and unit.
    algorithm
        The estimator that computed it.
    params
        The estimator's validated parameters.
    description
        How it is defined (events it is measured between, model used).
    circular
        Whether it is an angle wrapped to ±180° (circular statistics in the summary).
    sides_comparable
        Whether its left and right values are in one physical unit (False: an uncalibrated
        sensor's raw counts; no symmetry index or ratio in the summary).
    """

    name: str
    label: str
    unit: str
    algorithm: str
    params: dict[str, Any] = field(default_factory=dict)
    description: str = ""
    circular: bool = False
    sides_comparable: bool = True

    def to_json(self) -> dict[str, Any]:
        """Plain JSON types."""
        return {
            "name": self.name,
            "label": self.label,
            "unit": self.unit,
            "algorithm": self.algorithm,
            "params": dict(self.params),
            "description": self.description,
            "circular": self.circular,
            "sides_comparable": self.sides_comparable,
        }


class _LazyTable:
    """A table attribute of :class:`GaitResult` built on first read (``result.table(name)``)."""

    def __set_name__(self, owner: type, name: str) -> None:
        self.name = name

    def __get__(self, result: GaitResult | None, owner: type | None = None) -> Table:
        if result is None:
            raise AttributeError(f"{self.name} is a table of a GaitResult instance")
        return result.table(self.name)


#: The result's tables built when first read.
LAZY_TABLES = ("events", "bouts", "turns", "summary", "overall", "episodes")


@dataclass(frozen=True)
class GaitResult:
    """Gait analysis of one recording.

    Attributes
    ----------
    strides
        One row per stride (initial contact to the next of the same side): ``side``, ``bout``
        (−1 outside bouts), event times (s), ``turning``, ``excluded`` and ``reason`` (why a
        stride is not measured; its parameters are then NaN), then one column per parameter.
    events
        Every event every detector found: ``unit``, ``algorithm``, ``side``, ``kind``,
        ``time_s``, ``used`` (whether it is the source of that side's strides).
    bouts
        Walking bouts: ``start_s``, ``end_s``, ``duration_s``, strides per side, steps
        (``n_steps``), turning strides; where no unit gives strides, bouts of steps whose sides
        are unknown (0 strides, their steps and cadence).
    turns
        Turns: ``start_s``, ``end_s``, ``duration_s``, ``angle_deg`` (signed, positive
        clockwise seen from above), ``peak_rate_dps``, ``unit``, ``algorithm``.
    summary
        Per parameter and side (``left``, ``right``, ``both``): n, mean, SD, CV, median, and on
        the ``both`` rows the symmetry index and ratio (see :mod:`gaitscope.gait._summary`).
    overall
        Recording-level values (``name``, ``label``, ``value``, ``unit``): strides, bouts,
        walking time, distance walked, cadence, gait speed, turns; from steps whose sides are
        unknown, ``n_steps`` and ``step_cadence_spm`` instead of the stride values.
    episodes
        Episodes (e.g. freezing of gait): ``kind``, ``unit``, ``start_s``, ``end_s``,
        ``duration_s``, ``score``.
    cycles
        Cycle-normalised curves by id (``right/knee_flexion``), 101 points per stride.
    parameters
        Provenance of every stride parameter by column name.
    sources
        Side → the detector and unit its strides come from (``shank_gyro@right_shank``).
    warnings
        Sentences about what could not be measured and why.
    plan
        The resolved configuration (every algorithm and parameter).

    The tables other than :attr:`strides` (:data:`LAZY_TABLES`) are built when first read:
    ``tables`` maps each name to its :class:`Table` or to a function returning it (a result
    that is never summarised never pays for its summary).
    """

    strides: Table
    tables: Mapping[str, Table | Callable[[], Table]] = field(repr=False)
    cycles: dict[str, CycleSet]
    parameters: dict[str, ParameterInfo]
    sources: dict[str, str]
    warnings: tuple[str, ...]
    plan: GaitPlan
    _built: dict[str, Table] = field(default_factory=dict, init=False, repr=False, compare=False)

    def table(self, name: str) -> Table:
        """One of :data:`LAZY_TABLES`, built on first use (two threads reading it at once may
        both build it; they build the same table)."""
        built = self._built.get(name)
        if built is None:
            source = self.tables[name]
            built = source if isinstance(source, Table) else source()
            self._built[name] = built
        return built

    events = _LazyTable()
    bouts = _LazyTable()
    turns = _LazyTable()
    summary = _LazyTable()
    overall = _LazyTable()
    episodes = _LazyTable()

    def __getstate__(self) -> dict[str, Any]:
        """Pickled with every table built (the builders are closures)."""
        state = dict(self.__dict__)
        state["tables"] = {name: self.table(name) for name in LAZY_TABLES}
        state["_built"] = {}
        return state

    def to_json(self, *, strides: bool = True) -> dict[str, Any]:
        """JSON-friendly form: summary, overall values, bouts, turns, provenance, warnings
        (and the stride table unless ``strides`` is False)."""
        out: dict[str, Any] = {
            "summary": self.summary.to_json(),
            "overall": self.overall.to_json(),
            "bouts": self.bouts.to_json(),
            "turns": self.turns.to_json(),
            "episodes": self.episodes.to_json(),
            "parameters": {k: v.to_json() for k, v in self.parameters.items()},
            "sources": dict(self.sources),
            "warnings": list(self.warnings),
            "config": self.plan.to_config().model_dump(mode="json"),
        }
        if strides:
            out["strides"] = self.strides.to_json()
        return out

    def own_warnings(self, processed: Result | None) -> list[str]:
        """The gait analysis's own warnings, once each, without those it carries over from
        ``processed`` (a dead sensor's calibrated values set to NaN, an algorithm not run),
        which a report or a screen already shows with the processing's."""
        said: set[str] = set()
        if processed is not None:
            said = {w for u in processed.units.values() for w in u.warnings}
            said |= {m for m, _ in processed.warning_summary()}
        out: list[str] = []
        for w in self.warnings:
            if w not in said and w not in out:
                out.append(w)
        return out

    def value(self, name: str) -> float:
        """A recording-level value from :attr:`overall` (``cadence_spm``, ``distance_m``...)."""
        names = list(self.overall["name"])
        if name not in names:
            from gaitscope.exceptions import GaitScopeError

            raise GaitScopeError(f"no overall value {name!r}; known: {', '.join(names)}")
        return float(self.overall["value"][names.index(name)])

    def mean(self, parameter: str, side: str = "both") -> float:
        """The summary mean of one parameter on one side (NaN when not measured)."""
        table = self.summary
        for i in range(len(table)):
            if table["parameter"][i] == parameter and table["side"][i] == side:
                return float(table["mean"][i])
        return float("nan")

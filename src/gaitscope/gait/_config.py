"""Gait configuration: which algorithms run, with which parameters.

A :class:`GaitConfig` is what the user chooses (CLI ``--config``, later the app and
``ProcessingConfig``); everything left out takes the registry's defaults. YAML or JSON:

.. code-block:: yaml

    events:                       # per segment kind: algorithm -> parameters (replaces defaults)
      shank: {shank_gyro: {min_swing_peak_dps: 30}}
      trunk: {trunk_acc: {}}
    turns: {trunk_turns: {min_angle_deg: 60}}
    bouts: {walking_bouts: {min_bout_strides: 3}}
    parameters:                   # estimator -> parameters (the others run with defaults)
      shank_stride_length: {ankle_distance_m: 0.12}
    disabled: [arm_swing]         # estimators (or detectors) not to run
    orientation: kf               # orientation algorithm whose angles the angle parameters use

:meth:`GaitConfig.resolve` checks every name and parameter against the registry (type and
range come from the algorithms' parameter specs) and returns a :class:`GaitPlan` with nothing
left implicit.
"""

from __future__ import annotations

import json
import threading
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import yaml
from pydantic import BaseModel, ConfigDict, Field, ValidationError

from gaitscope._validation import describe
from gaitscope._yaml import load_yaml, read_user_text
from gaitscope.exceptions import GaitScopeError, ParameterError
from gaitscope.gait._registry import (
    GaitAlgorithmInfo,
    generation,
    get_algorithm,
    list_algorithms,
)

Params = dict[str, Any]


class GaitConfig(BaseModel):
    """What gait analysis runs; see the module docstring for the file format."""

    model_config = ConfigDict(extra="forbid")

    events: dict[str, dict[str, Params]] = Field(
        default_factory=dict,
        description="Segment kind -> event detector -> parameters (replaces that segment's "
        "default detectors).",
    )
    turns: dict[str, Params] = Field(default_factory=dict, description="Turn detector -> params.")
    bouts: dict[str, Params] = Field(default_factory=dict, description="Bout detector -> params.")
    parameters: dict[str, Params] = Field(
        default_factory=dict, description="Parameter estimator -> parameters (others: defaults)."
    )
    episodes: dict[str, Params] = Field(
        default_factory=dict, description="Episode detector -> parameters (others: defaults)."
    )
    disabled: list[str] = Field(default_factory=list, description="Algorithms not to run.")
    orientation: str | None = Field(
        default=None,
        description="Orientation algorithm whose angles feed the angle parameters (default: "
        "the first of kf, ekf, vqf, madgwick the unit has).",
    )

    @classmethod
    def load(cls, path: str | Path) -> GaitConfig:
        """Read a YAML or JSON file; errors name the file and the field."""
        path = Path(path)
        text = read_user_text(path, "gait configuration file")
        try:
            data = load_yaml(text) or {}
        except yaml.YAMLError as exc:
            raise GaitScopeError(f"{path}: not valid YAML/JSON ({exc})") from None
        if isinstance(data, dict) and "gait" in data:
            data = data["gait"] or {}  # a processing configuration with a gait section
        return cls.parse(data, str(path))

    @classmethod
    def parse(cls, data: Any, source: str = "gait configuration") -> GaitConfig:
        """Validate a mapping (from a file, a request or a workspace)."""
        if isinstance(data, GaitConfig):
            return data
        try:
            config = cls.model_validate(data or {})
        except ValidationError as exc:
            raise GaitScopeError(f"{source}: invalid gait configuration: {describe(exc)}") from None
        try:
            config.resolve()  # names and parameters are checked when the configuration is read
        except ParameterError as exc:  # said of the file (or the options) it came from
            message = str(exc).removeprefix("gait configuration: ")
            raise ParameterError(f"{source}: {message}") from None
        return config

    def with_params(self, params: dict[str, Params]) -> GaitConfig:
        """This configuration with ``algorithm -> {param: value}`` merged in (CLI options)."""
        return self._merged(params, given_wins=False, source="gait options")

    def with_defaults(self, params: dict[str, Params], source: str = "defaults") -> GaitConfig:
        """This configuration with ``algorithm -> {param: value}`` filled in where it sets
        nothing (a device's mounting defaults); the configuration's own values win."""
        return self._merged(params, given_wins=True, source=source)

    def _merged(self, params: dict[str, Params], *, given_wins: bool, source: str) -> GaitConfig:
        """Each algorithm's ``params`` merged into its entries (every segment whose event
        detectors it is, or may be, among)."""
        data = self.model_dump()
        for name, values in params.items():
            if not values:
                continue
            info = get_algorithm(name)
            if info.family == "events":
                places = []
                for segment in info.segments or ("body",):
                    chosen = data["events"].get(segment)
                    if chosen is None:  # the segment's default detectors keep running
                        chosen = {a.name: {} for a in _default_detectors(segment, self.disabled)}
                        if name not in chosen and given_wins:
                            continue  # a default for a detector that does not run
                        data["events"][segment] = chosen
                    if name in chosen or not given_wins:
                        places.append(chosen)
            else:
                places = [data[info.family]]
            for place in places:
                given = place.get(name, {})
                place[name] = {**values, **given} if given_wins else {**given, **values}
        return GaitConfig.parse(data, source)

    def resolve(self) -> GaitPlan:
        """Every algorithm that will run, with validated parameters (defaults filled in).

        Resolved once per distinct configuration and registry generation (an analysis
        reads, merges and resolves the same configuration several times; a registration or
        plugin reload starts a new generation)."""
        key = (generation(), json.dumps(self.model_dump(), sort_keys=True, default=repr))
        return _remembered(_PLANS, key, self._resolve)

    def _resolve(self) -> GaitPlan:
        for name in self.disabled:
            get_algorithm(name)  # raises naming the known ones
        self._check_orientation()
        events: dict[str, tuple[tuple[GaitAlgorithmInfo, Params], ...]] = {}
        known = {s for a in list_algorithms("events") for s in a.segments}
        for segment in self.events:
            if segment not in known:
                raise ParameterError(
                    f"gait configuration: events: unknown segment {segment!r}; expected one of "
                    f"{', '.join(sorted(known))}"
                )
        for segment in sorted(known):
            chosen = self.events.get(segment)
            if chosen is None:
                chosen = {a.name: {} for a in _default_detectors(segment, self.disabled)}
            events[segment] = tuple(
                (info, _validated(info, params, "events", segment))
                for info, params in ((get_algorithm(n), p) for n, p in chosen.items())
            )
        return GaitPlan(
            events=events,
            turns=self._family("turns", self.turns),
            bouts=self._family("bouts", self.bouts, single=True),
            parameters=self._family("parameters", self.parameters),
            episodes=self._family("episodes", self.episodes),
            orientation=self.orientation,
        )

    def _check_orientation(self) -> None:
        """An ``orientation`` that names no algorithm of the orientation registry is refused."""
        if self.orientation is None:
            return
        from gaitscope.orientation import list_algorithms as orientation_algorithms

        names = [a.name for a in orientation_algorithms()]
        if self.orientation not in names:
            raise ParameterError(
                f"gait configuration: orientation: {self.orientation!r} is not an orientation "
                f"algorithm; expected one of {', '.join(names)}"
            )

    def _family(
        self, family: str, given: dict[str, Params], *, single: bool = False
    ) -> tuple[tuple[GaitAlgorithmInfo, Params], ...]:
        for name in given:
            info = get_algorithm(name)
            if info.family != family:
                raise ParameterError(
                    f"gait configuration: {name!r} is a {info.family} algorithm, not {family}"
                )
        if single and given:
            names = list(given)
        else:
            names = [
                a.name
                for a in list_algorithms(family)  # type: ignore[arg-type]
                if (a.default or a.name in given) and a.name not in self.disabled
            ]
        if single and len(names) > 1:
            raise ParameterError(f"gait configuration: choose one {family} algorithm; got {names}")
        return tuple(
            (get_algorithm(n), _validated(get_algorithm(n), given.get(n), family, None))
            for n in names
        )


#: Resolved plans by (registry generation, configuration); the oldest go first.
_PLANS: dict[tuple[int, str], GaitPlan] = {}
_PLANS_LOCK = threading.Lock()
_MAX_PLANS = 64


def _remembered(
    plans: dict[tuple[int, str], GaitPlan],
    key: tuple[int, str],
    resolve: Callable[[], GaitPlan],
) -> GaitPlan:
    """``plans[key]``, resolved and kept on first use (at most ``_MAX_PLANS``, the oldest
    dropped first); ``resolve`` runs outside the lock and raises without keeping anything."""
    with _PLANS_LOCK:
        plan = plans.get(key)
    if plan is None:
        plan = resolve()
        with _PLANS_LOCK:
            if len(plans) >= _MAX_PLANS:
                plans.pop(next(iter(plans)))
            plans[key] = plan
    return plan


def plan_of_mapping(
    data: Mapping[str, Any], defaults: Mapping[str, Any] | None = None, where: str = "defaults"
) -> GaitPlan:
    """``GaitConfig.parse(data)``, with ``defaults`` under it (:meth:`GaitConfig.with_defaults`),
    resolved: cached by the two mappings and the registry's generation (an analysis of a
    short recording spent ~60 µs validating and dumping the same empty configuration). An
    invalid configuration raises every time (nothing is cached for it)."""
    key = (generation(), json.dumps([data, defaults or {}, where], sort_keys=True, default=repr))

    def resolve() -> GaitPlan:
        config = GaitConfig.parse(data)
        if defaults:
            config = config.with_defaults(dict(defaults), where)
        return config.resolve()

    return _remembered(_MAPPED, key, resolve)


#: Plans by (registry generation, configuration mapping, defaults): :func:`plan_of_mapping`.
_MAPPED: dict[tuple[int, str], GaitPlan] = {}


def _default_detectors(segment: str, disabled: list[str]) -> list[GaitAlgorithmInfo]:
    """The event detectors that run on ``segment`` units when the configuration names none."""
    return [
        a
        for a in list_algorithms("events", segment)
        if a.default and a.segments and a.name not in disabled
    ]


def _validated(
    info: GaitAlgorithmInfo, params: Params | None, family: str, segment: str | None
) -> Params:
    if info.family != family:
        raise ParameterError(
            f"gait configuration: {info.name!r} is a {info.family} algorithm, not {family}"
        )
    if segment is not None and not info.applies_to(segment):
        raise ParameterError(
            f"gait configuration: {info.name!r} ({info.label}) does not run on {segment} units; "
            f"it runs on {', '.join(info.segments)}"
        )
    return info.validate(params)


@dataclass(frozen=True)
class GaitPlan:
    """A resolved gait configuration: the algorithms that run, with every parameter."""

    events: dict[str, tuple[tuple[GaitAlgorithmInfo, Params], ...]]
    turns: tuple[tuple[GaitAlgorithmInfo, Params], ...]
    bouts: tuple[tuple[GaitAlgorithmInfo, Params], ...]
    parameters: tuple[tuple[GaitAlgorithmInfo, Params], ...]
    episodes: tuple[tuple[GaitAlgorithmInfo, Params], ...]
    orientation: str | None = None

    def to_config(self) -> GaitConfig:
        """The explicit configuration this plan came from (every default written out).

        Default algorithms that do not run are listed under ``disabled``, so that the
        configuration resolves to this plan again (event detectors are chosen per segment)."""
        running = {i.name for family in (self.turns, self.bouts, self.parameters,
                                         self.episodes) for i, _ in family}  # fmt: skip
        return GaitConfig(
            events={s: {i.name: dict(p) for i, p in chosen} for s, chosen in self.events.items()},
            turns={i.name: dict(p) for i, p in self.turns},
            bouts={i.name: dict(p) for i, p in self.bouts},
            parameters={i.name: dict(p) for i, p in self.parameters},
            episodes={i.name: dict(p) for i, p in self.episodes},
            disabled=[
                a.name
                for a in list_algorithms()
                if a.family != "events" and a.default and a.name not in running
            ],
            orientation=self.orientation,
        )

    def params_of(self, name: str) -> Params:
        """The validated parameters of the algorithm called ``name`` (empty if it does not run)."""
        every = [*self.turns, *self.bouts, *self.parameters, *self.episodes]
        every += [x for chosen in self.events.values() for x in chosen]
        for info, params in every:
            if info.name == name:
                return dict(params)
        return {}

"""The gait-algorithm registry: event detectors, bout and turn detectors, parameter estimators.

Every gait algorithm is a :class:`GaitAlgorithmInfo`: its name, the label the app shows, its
family, which body segments and sensors it needs, its typed parameters
(:class:`gaitscope.params.ParamSpec`: the CLI options, config validation and the app's forms
are generated from them), what it outputs and the function that runs it. Built-ins register
with :func:`register`; other packages add algorithms through the entry-point group
``gaitscope.gait`` (each entry point loads a :class:`GaitAlgorithmInfo`, or any object with the
same attributes and a ``run`` method). Plugins are discovered lazily, the first time the
registry is asked, and run like built-ins.

Families and what ``run`` takes and returns (types in :mod:`gaitscope.gait._types`):

``events``
    ``run(unit: GaitUnit, params) -> Events``: gait events (initial and final contacts,
    mid-swing, mid-stance, steps) of one unit.
``turns``
    ``run(unit: GaitUnit, params) -> list[Turn]``: turns of the walker from one unit.
``bouts``
    ``run(context: GaitContext, params) -> BoutOutput``: walking bouts from the strides,
    and why each stride outside them is not walking.
``parameters``
    ``run(context: GaitContext, params) -> ParameterOutput``: per-stride parameters
    (and cycle-normalised curves) added to the stride table.
``episodes``
    ``run(unit: GaitUnit, params) -> Episodes``: episodes such as freezing of gait; with
    ``multi_unit``, ``run(units: list[GaitUnit], params) -> Episodes`` once with every
    suitable unit (several sensors fused).
"""

from __future__ import annotations

import importlib
import re
import threading
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from typing import Any, Literal, get_args

from gaitscope._plugins import PluginTable
from gaitscope.exceptions import ParameterError
from gaitscope.params import ParamSpec, params_json_schema, validate_params

#: Entry-point group third-party gait algorithms register under.
ENTRY_POINT_GROUP = "gaitscope.gait"

Family = Literal["events", "turns", "bouts", "parameters", "episodes"]
FAMILIES: tuple[str, ...] = get_args(Family)
Runner = Callable[..., Any]

_NAME = re.compile(r"^[a-z][a-z0-9_]*$")
_BUILTINS: dict[str, GaitAlgorithmInfo] = {}

#: Bumped on every registration of a built-in and every (re)discovery of the plugins.
_GENERATION = [0]
_GENERATION_LOCK = threading.Lock()


def _bump_generation() -> None:
    with _GENERATION_LOCK:
        _GENERATION[0] += 1


def generation() -> int:
    """The registry's generation: a number that changes whenever an algorithm is registered
    or the plugins are (re)discovered. Caches of what the registered algorithms give (the
    resolved plans) are keyed by it: a reload may free the old algorithms' objects and reuse
    their ``id()``s for new ones, so ids cannot tell two registries apart."""
    _builtins(), _plugins()  # the lazy registrations first: they bump it
    return _GENERATION[0]


@dataclass(frozen=True)
class GaitAlgorithmInfo:
    """Everything GaitScope knows about one gait algorithm.

    Attributes
    ----------
    name
        Identifier (``"shank_gyro"``), used in configs and the CLI.
    label
        What the app shows ("Shank gyroscope events").
    family
        ``events``, ``turns``, ``bouts``, ``parameters`` or ``episodes`` (see the module).
    segments
        Segment kinds it runs on (``shank``, ``thigh``, ``trunk``, ``foot``, ``arm``); empty
        means any. Event and turn detectors run on every unit of these kinds; parameter
        estimators name the units they use.
    requires
        Sensors (of a unit of those segments) it needs: ``("gyr",)``, ``("acc",)``,
        ``("pressure",)``.
    optional
        Sensors it uses when present (``("acc",)`` for the shank's impact timing).
    params
        Typed parameters, declared once.
    outputs
        What it gives: event kinds (``initial_contact``...), turn or bout tables, or the
        names of the stride parameters it adds (``stride_length``...).
    help
        One paragraph for the app and ``gaitscope gait --help``.
    references
        Literature the method follows.
    priority
        For event detectors: which source carries a side's events when several units give
        them (higher first: shank 30, foot IMU 20, pressure 10, trunk 0).
    default
        Whether it runs when the configuration does not name algorithms for its family (or,
        for events, for its segment).
    multi_unit
        For episode detectors: ``run`` takes every suitable unit at once (a list).
    run
        The function that runs it (signature per family, see the module docstring).
    source
        ``"gaitscope"`` for built-ins, else the distribution that provided the plugin.
    """

    name: str
    label: str
    family: Family
    segments: tuple[str, ...] = ()
    requires: tuple[str, ...] = ()
    optional: tuple[str, ...] = ()
    params: tuple[ParamSpec, ...] = ()
    outputs: tuple[str, ...] = ()
    help: str = ""
    references: tuple[str, ...] = ()
    priority: int = 0
    default: bool = True
    multi_unit: bool = False
    run: Runner | None = field(default=None, compare=False, repr=False)
    source: str = "gaitscope"

    def __post_init__(self) -> None:
        if not _NAME.match(self.name):
            raise ValueError(f"gait algorithm name {self.name!r} must match {_NAME.pattern}")
        if self.family not in FAMILIES:
            raise ValueError(f"{self.name}: family must be one of {', '.join(FAMILIES)}")
        names = [p.name for p in self.params]
        if len(set(names)) != len(names):
            raise ValueError(f"{self.name}: parameter names repeat")

    def applies_to(self, segment: str) -> bool:
        """Whether it runs on ``segment`` units (always True when ``segments`` is empty)."""
        return not self.segments or segment in self.segments

    def validate(self, params: Mapping[str, Any] | None) -> dict[str, Any]:
        """``params`` checked against the specs and completed with the defaults."""
        return validate_params(self.params, params, owner=f"gait algorithm {self.name!r}")

    def to_json(self) -> dict[str, Any]:
        """What the web app renders: plain JSON types, the parameters as their JSON Schema
        (``params_schema``, which the app's options form is built from)."""
        return {
            "name": self.name,
            "label": self.label,
            "family": self.family,
            "segments": list(self.segments),
            "requires": list(self.requires),
            "optional": list(self.optional),
            "params_schema": params_json_schema(self.params),
            "outputs": list(self.outputs),
            "help": self.help,
            "references": list(self.references),
            "priority": self.priority,
            "default": self.default,
            "multi_unit": self.multi_unit,
            "source": self.source,
        }


def register(
    *,
    name: str,
    label: str,
    family: Family,
    segments: tuple[str, ...] = (),
    requires: tuple[str, ...] = (),
    optional: tuple[str, ...] = (),
    params: tuple[ParamSpec, ...] = (),
    outputs: tuple[str, ...] = (),
    help: str = "",
    references: tuple[str, ...] = (),
    priority: int = 0,
    default: bool = True,
    multi_unit: bool = False,
) -> Callable[[Runner], Runner]:
    """Decorator registering a built-in gait algorithm's ``run`` function."""

    def decorate(run: Runner) -> Runner:
        if name in _BUILTINS:
            raise ValueError(f"gait algorithm {name!r} is registered twice")
        _BUILTINS[name] = GaitAlgorithmInfo(
            name=name, label=label, family=family, segments=segments, requires=requires,
            optional=optional, params=params, outputs=outputs, help=help,
            references=references, priority=priority, default=default,
            multi_unit=multi_unit, run=run,
        )  # fmt: skip
        _bump_generation()
        return run

    return decorate


_LOADED: list[bool] = []


def _builtins() -> dict[str, GaitAlgorithmInfo]:
    if not _LOADED:  # import once (the registry is asked many times per analysis)
        modules = importlib.import_module("gaitscope.gait._builtins").MODULES
        rank = {m.__name__: k for k, m in enumerate(modules)}
        # app order, not import order (a module imported early registers early)
        ordered = sorted(
            _BUILTINS.items(), key=lambda item: rank.get(item[1].run.__module__, len(rank))
        )
        _BUILTINS.clear()
        _BUILTINS.update(ordered)
        _LOADED.append(True)
    return _BUILTINS


def _as_info(obj: Any, entry_name: str, source: str) -> GaitAlgorithmInfo:
    """Turn what a plugin entry point loaded into a :class:`GaitAlgorithmInfo`."""
    if isinstance(obj, GaitAlgorithmInfo):
        return GaitAlgorithmInfo(**{**obj.__dict__, "source": source})
    run = getattr(obj, "run", None)
    if not callable(run):
        raise TypeError("it has no callable 'run'")
    if not hasattr(obj, "family"):
        raise TypeError(f"it names no family (one of {', '.join(FAMILIES)})")
    specs = tuple(
        p if isinstance(p, ParamSpec) else ParamSpec(**p) for p in getattr(obj, "params", ())
    )
    fields = ("segments", "requires", "optional", "outputs", "references")
    return GaitAlgorithmInfo(
        name=getattr(obj, "name", entry_name),
        label=getattr(obj, "label", entry_name),
        family=obj.family,
        params=specs,
        help=getattr(obj, "help", ""),
        priority=int(getattr(obj, "priority", 0)),
        default=bool(getattr(obj, "default", True)),
        multi_unit=bool(getattr(obj, "multi_unit", False)),
        run=run,
        source=source,
        **{f: tuple(getattr(obj, f, ())) for f in fields},
    )


_PLUGINS: PluginTable[GaitAlgorithmInfo] = PluginTable(
    ENTRY_POINT_GROUP,
    "gait plugin",
    _builtins,
    _as_info,
    lambda info: info.name,
    _bump_generation,
)


def _plugins() -> dict[str, GaitAlgorithmInfo]:
    return _PLUGINS.get()


def reload_plugins() -> list[GaitAlgorithmInfo]:
    """Forget the discovered plugins and look for them again; return the ones found."""
    return _PLUGINS.reload()


def plugin_errors() -> list[str]:
    """Messages about gait plugins that could not be loaded (empty when all loaded)."""
    return _PLUGINS.errors()


def list_algorithms(
    family: Family | None = None, segment: str | None = None
) -> list[GaitAlgorithmInfo]:
    """All gait algorithms (built-ins first, then plugins), optionally of one family or for
    one segment kind."""
    every = [*_builtins().values(), *_plugins().values()]
    return [
        a
        for a in every
        if (family is None or a.family == family) and (segment is None or a.applies_to(segment))
    ]


def get_algorithm(name: str) -> GaitAlgorithmInfo:
    """The gait algorithm called ``name``; raises :class:`ParameterError` listing the known."""
    for table in (_builtins(), _plugins()):
        if name in table:
            return table[name]
    known = ", ".join([*_builtins(), *_plugins()])
    raise ParameterError(f"unknown gait algorithm {name!r}; known: {known}")


def all_specs() -> dict[str, tuple[ParamSpec, ...]]:
    """Every algorithm's parameter specs by algorithm name (the CLI builds its options here)."""
    return {a.name: a.params for a in list_algorithms() if a.params}

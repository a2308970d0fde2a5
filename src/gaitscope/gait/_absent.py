"""Parameter estimators without their units: the NaN columns they give, from a template.

A built-in estimator that names its segments (``leg_angles``: shank and thigh) measures
nothing on a recording without a unit of those segments: every column it adds is NaN, with
no cycle curve and no note. Its column names, labels, units, descriptions and flags
(``circular``, ``sides_comparable``) depend on its parameters only, so the first such run is
kept as a template and later ones fill it with NaN columns of the stride count (~20–60 µs
of Python a call saved on a lower-back recording, which lacks five estimators' units).
Plugins always run (their code is not known here).
"""

from __future__ import annotations

import threading
from typing import Any

import numpy as np

from gaitscope.gait._registry import GaitAlgorithmInfo
from gaitscope.gait._types import GaitContext, ParameterOutput, StrideColumn

Template = tuple[tuple[str, str, str, str, bool, bool], ...]

#: (name, label, unit, description, circular, sides_comparable) of each column, by
#: (estimator, its function, parameters): at most ``_MAX_TEMPLATES``, the oldest dropped
#: first, read and written under the lock.
_TEMPLATES: dict[tuple[str, Any, Any], Template] = {}
_TEMPLATES_LOCK = threading.Lock()
_MAX_TEMPLATES = 64


def _template(key: tuple[str, Any, Any]) -> Template | None:
    with _TEMPLATES_LOCK:
        return _TEMPLATES.get(key)


def _keep(key: tuple[str, Any, Any], template: Template) -> None:
    with _TEMPLATES_LOCK:
        if key not in _TEMPLATES and len(_TEMPLATES) >= _MAX_TEMPLATES:
            _TEMPLATES.pop(next(iter(_TEMPLATES)))
        _TEMPLATES[key] = template


def _params_key(params: dict[str, Any]) -> Any:
    """The parameters as a dictionary key: each name with its value's type and the value when
    every value is a plain scalar (``1`` and ``1.0`` stay apart, as in their repr; a float by
    its repr, so ``-0.0`` is not ``0.0`` and a NaN finds its own key), else the repr of the
    sorted items."""
    if all(type(v) in _SCALARS for v in params.values()):
        return tuple(
            sorted(
                (k, type(v).__name__, repr(v) if type(v) is float else v) for k, v in params.items()
            )
        )
    return repr(sorted(params.items()))


_SCALARS = frozenset((str, int, float, bool, type(None)))


def lacks_its_units(info: GaitAlgorithmInfo, ctx: GaitContext) -> bool:
    """Whether ``info`` is a built-in estimator of named segments none of ``ctx``'s units is."""
    return (
        info.source == "gaitscope"
        and bool(info.segments)
        and ctx.segments.isdisjoint(info.segments)
    )


def estimate(info: GaitAlgorithmInfo, ctx: GaitContext, params: dict[str, Any]) -> ParameterOutput:
    """``info.run(ctx, params)``, or its NaN columns from the template when it lacks its
    units (the template is made from the first real run that measured nothing)."""
    if info.run is None:
        raise TypeError(f"gait algorithm {info.name!r} has no run function")
    if not lacks_its_units(info, ctx):
        out: ParameterOutput = info.run(ctx, params)
        return out
    key = (info.name, info.run, _params_key(params))
    n = len(ctx.strides)
    template = _template(key)
    if template is not None:
        return ParameterOutput(
            tuple(StrideColumn(name, label, unit, np.full(n, np.nan), text, circular, sides)
                  for name, label, unit, text, circular, sides in template)
        )  # fmt: skip
    out = info.run(ctx, params)
    if (
        n > 0
        and not out.cycles
        and not out.notes
        and all(c.values.shape == (n,) and np.isnan(c.values).all() for c in out.columns)
    ):
        _keep(key, tuple((c.name, c.label, c.unit, c.description, c.circular,
                          c.sides_comparable) for c in out.columns))  # fmt: skip
    return out

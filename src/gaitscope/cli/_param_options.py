"""CLI options generated from :class:`~gaitscope.params.ParamSpec` declarations.

A command decorated with :func:`with_param_options` gets one ``--name`` option per spec, with
the spec's label, help, range and default in ``--help``; the values the user gave reach the
command as ``params={group: {name: value}}`` (validation and defaults stay with the specs).
"""

from __future__ import annotations

import functools
import inspect
from collections.abc import Callable, Sequence
from typing import Annotated, Any

import typer

from gaitscope.params import ParamSpec

_PY_TYPES: dict[str, type] = {"float": float, "int": int, "choice": str, "bool": bool}


def _option_name(spec: ParamSpec) -> str:
    return "--" + spec.name.replace("_", "-")


def with_param_options(
    **groups: Sequence[ParamSpec],
) -> Callable[[Callable[..., None]], Callable[..., None]]:
    """Add one CLI option per ParamSpec; the command receives ``params={group: {name: value}}``.

    Only the options the user gave are passed on (validation and defaults come from the specs
    in the fits), so ``--help`` shows each parameter's label, help, range and default.
    """

    def decorate(func: Callable[..., None]) -> Callable[..., None]:
        base = inspect.signature(func, eval_str=True)
        fixed = [p for p in base.parameters.values() if p.name != "params"]
        owner: dict[str, list[str]] = {}
        extra = []
        for group, specs in groups.items():
            for spec in specs:
                owner.setdefault(spec.name, []).append(group)
                if len(owner[spec.name]) > 1:
                    continue  # shared by two fits (e.g. rotation_deg): one option feeds both
                unit = f" {spec.unit}" if spec.unit and spec.unit != "raw" else ""
                help_text = (
                    f"{spec.label}: {spec.help} [{spec.range_text()}; default {spec.default}{unit}]"
                )
                option = typer.Option(
                    _option_name(spec), help=help_text, rich_help_panel="Algorithm"
                )
                optional: Any = _PY_TYPES[spec.type] | None
                annotation = Annotated[optional, option]
                extra.append(
                    inspect.Parameter(
                        spec.name,
                        inspect.Parameter.KEYWORD_ONLY,
                        default=None,
                        annotation=annotation,
                    )
                )

        @functools.wraps(func)
        def wrapper(**kwargs: Any) -> None:
            params: dict[str, dict[str, Any]] = {group: {} for group in groups}
            for name, group_names in owner.items():
                value = kwargs.pop(name, None)
                if value is not None:
                    for group in group_names:
                        params[group][name] = value
            func(**kwargs, params=params)

        wrapper.__signature__ = base.replace(parameters=fixed + extra)  # type: ignore[attr-defined]
        wrapper.__annotations__ = {}
        return wrapper

    return decorate

"""The JSON Schema derived from :class:`~gaitscope.params.ParamSpec`, as typed models.

This is the contract the web app builds its forms and instant checks from: the API serves
:class:`ParamsSchema` (an algorithm's or a parameter group's parameters, as the JSON Schema of
their values), and ``openapi-typescript`` generates the front end's type from these models.
Only the keywords GaitScope uses are declared: ``type``, ``title`` (the label),
``description`` (the help), ``default``, the inclusive bounds ``minimum``/``maximum``
(``ParamSpec`` has no exclusive ones), ``enum`` (a choice's values) and ``x-unit`` (the unit;
absent when dimensionless), and ``x-below`` (the lower bound of a range names its upper one:
``min_stride_s`` → ``max_stride_s``). An absent keyword is left out, never written as ``null``.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any, Literal

from pydantic import BaseModel, ConfigDict, Field

if TYPE_CHECKING:
    from collections.abc import Iterable, Sequence

    from gaitscope.params._spec import ParamSpec

#: A parameter's value as configs, requests and the CLI carry it.
ParamValue = float | int | bool | str
JsonType = Literal["number", "integer", "boolean", "string"]

#: JSON Schema ``type`` of each ParamSpec type.
JSON_TYPES: dict[str, JsonType] = {
    "float": "number",
    "int": "integer",
    "bool": "boolean",
    "choice": "string",
}


def range_pairs(names: Iterable[str]) -> dict[str, str]:
    """The two bounds of each range among ``names``: ``min_X`` → ``max_X`` when both are there
    (what ``check_pairs`` refuses crossed; :class:`ParamsSchema` gives it as ``x-below``)."""
    names = list(names)
    return {n: f"max_{n[4:]}" for n in names if n.startswith("min_") and f"max_{n[4:]}" in names}


class _Schema(BaseModel):
    # keywords by their JSON Schema names ("x-unit"); absent ones are left out
    model_config = ConfigDict(
        frozen=True, extra="forbid", validate_by_name=True, serialize_by_alias=True
    )


def _absent(value: Any) -> bool:
    return value is None


def _optional(description: str, alias: str | None = None) -> Any:
    """A keyword that is left out of the JSON when absent."""
    return Field(default=None, alias=alias, description=description, exclude_if=_absent)


class ParamSchema(_Schema):
    """The JSON Schema of one parameter's value (``ParamSpec.json_schema()``)."""

    type: JsonType
    title: str = Field(description="The label a form shows.")
    description: str | None = _optional("What it does (absent: no help).")
    default: ParamValue
    minimum: float | None = _optional("Inclusive lower bound.")
    maximum: float | None = _optional("Inclusive upper bound.")
    enum: list[str] | None = _optional("A choice's values.")
    x_unit: str | None = _optional("Unit of the value (absent: dimensionless).", alias="x-unit")
    x_below: str | None = _optional(
        "The parameter this one must be below: the two bounds of one range (min_X, max_X).",
        alias="x-below",
    )

    @classmethod
    def of(cls, spec: ParamSpec) -> ParamSchema:
        """The schema of ``spec``'s values."""
        return cls(
            type=JSON_TYPES[spec.type],
            title=spec.label,
            description=spec.help or None,
            default=spec.default,
            minimum=spec.min,
            maximum=spec.max,
            enum=list(spec.choices) if spec.type == "choice" and spec.choices else None,
            x_unit=spec.unit or None,
        )


class ParamsSchema(_Schema):
    """The JSON Schema of a parameter set (``params_json_schema(specs)``): an object with one
    property per parameter, in the declared order, each optional (defaults fill in), no
    others."""

    title: str | None = _optional("What the set is (absent: untitled).")
    type: Literal["object"]
    properties: dict[str, ParamSchema]
    additionalProperties: Literal[False]  # noqa: N815  (the JSON Schema keyword)

    @classmethod
    def of(cls, specs: Sequence[ParamSpec], title: str = "") -> ParamsSchema:
        """The schema of a set of ``specs``' values."""
        pairs = range_pairs(s.name for s in specs)
        return cls(
            title=title or None,
            type="object",
            properties={
                s.name: ParamSchema.of(s).model_copy(update={"x_below": pairs.get(s.name)})
                for s in specs
            },
            additionalProperties=False,
        )

"""Typed parameter specifications: the one place a tunable parameter is declared.

Every algorithm (orientation filters, calibration fits, detectors) declares its parameters
as :class:`ParamSpec` objects. The CLI builds its options from them, the web app its form
controls (``GET /api/algorithms`` serves their JSON Schema), configuration files are validated
against them, and the documentation tables are generated from them — no parameter list is
written twice.

``ParamSpec`` is the source; every other form is derived from it: the JSON Schema of a value
(:meth:`ParamSpec.json_schema`, of a parameter set :func:`params_json_schema`; typed as
:class:`ParamSchema` and :class:`ParamsSchema`), which the API serves and the web app builds
its forms and instant checks from, and the CLI's options.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from typing import Any, Literal

from pydantic import BaseModel, ConfigDict, Field, model_validator
from pydantic.json_schema import SkipJsonSchema
from typing_extensions import TypeAliasType

from gaitscope._words import word_for
from gaitscope.exceptions import ParameterError
from gaitscope.params._schema import ParamSchema, ParamsSchema, ParamValue, range_pairs

ParamType = Literal["float", "int", "bool", "choice"]


class ParamSpec(BaseModel):
    """One tunable parameter.

    Attributes
    ----------
    name
        Identifier used in code, configs and the CLI (``alpha`` → ``--alpha``).
    label
        What the GUI shows ("KF Alpha", "Lower Freq. Limit").
    type
        ``float``, ``int``, ``bool`` or ``choice``.
    default
        Default value.
    min, max
        Inclusive range for numbers (None: unbounded).
    unit
        Unit of the value ("Hz", "deg/s", "" for dimensionless).
    help
        One or two sentences on what the parameter does and when to change it.
    choices
        Allowed values for ``choice`` parameters.
    log_scale
        Whether a GUI slider should move logarithmically (gains spanning decades).
    """

    # every field is in the JSON form, so the API's schema marks them all as present
    model_config = ConfigDict(
        frozen=True, extra="forbid", json_schema_serialization_defaults_required=True
    )

    name: str = Field(pattern=r"^[a-z][a-z0-9_]*$", description="Identifier in configs and CLI.")
    label: str = Field(description="What the GUI shows.")
    type: ParamType = "float"
    default: ParamValue
    min: float | None = Field(default=None, description="Inclusive lower bound (None: none).")
    max: float | None = Field(default=None, description="Inclusive upper bound (None: none).")
    unit: str = Field(default="", description="Unit of the value ('' when dimensionless).")
    help: str = Field(default="", description="What the parameter does, when to change it.")
    choices: tuple[str, ...] | None = Field(default=None, description="Values of a choice.")
    log_scale: bool = Field(default=False, description="A slider should move logarithmically.")

    @model_validator(mode="after")
    def _consistent(self) -> ParamSpec:
        if self.type == "choice" and not self.choices:
            raise ValueError(f"{self.name}: a choice parameter needs choices")
        if self.min is not None and self.max is not None and self.min > self.max:
            raise ValueError(f"{self.name}: min > max")
        self.check(self.default, owner="(default)")
        return self

    def json_schema(self) -> dict[str, Any]:
        """The JSON Schema of a value of this parameter: type, inclusive bounds (``minimum``,
        ``maximum``; ParamSpec has no exclusive ones), choices (``enum``), default, label
        (``title``), help (``description``), and the unit as ``x-unit``
        (:class:`~gaitscope.params.ParamSchema`, what the API serves)."""
        return ParamSchema.of(self).model_dump(mode="json")

    def range_text(self) -> str:
        """Human-readable allowed range ("0.01 to 100 Hz")."""
        unit = f" {self.unit}" if self.unit else ""
        if self.type == "choice":
            return "one of " + ", ".join(self.choices or ())
        if self.type == "bool":
            return "true or false"
        lo = "-inf" if self.min is None else f"{self.min:g}"
        hi = "inf" if self.max is None else f"{self.max:g}"
        return f"{lo} to {hi}{unit}"

    def expected_text(self) -> str:
        """What a refusal says was expected, in plain words: "a number from 0 to 0.6 m",
        "a whole number from 2 to 512 samples", "a number of at least 0 s", "one of NED, ENU",
        "true or false"."""
        if self.type in ("choice", "bool"):
            return self.range_text()
        kind = "a whole number" if self.type == "int" else "a number"
        unit = f" {self.unit}" if self.unit else ""
        if self.min is not None and self.max is not None:
            return f"{kind} from {self.min:g} to {self.max:g}{unit}"
        if self.min is not None:
            return f"{kind} of at least {self.min:g}{unit}"
        if self.max is not None:
            return f"{kind} of at most {self.max:g}{unit}"
        return f"{kind} (in {self.unit})" if self.unit else kind

    def check(self, value: Any, owner: str) -> Any:
        """Return ``value`` converted to the parameter's type; raise naming the problem."""

        def fail(reason: str) -> ParameterError:
            return ParameterError(
                f"{owner}: parameter {self.name!r} ({self.label}) {reason}; expected "
                f"{self.expected_text()}"
            )

        if self.type == "bool":
            if isinstance(value, bool):
                return value
            word = value.strip().lower() if isinstance(value, str) else None
            if word in {"true", "false", "1", "0", "yes", "no"}:
                return word in {"true", "1", "yes"}
            raise fail(f"is {shown(value)}")
        if self.type == "choice":
            if value not in (self.choices or ()):
                raise fail(f"is {shown(value)}")
            return value
        if isinstance(value, bool):
            raise fail(f"is {shown(value)}")
        if isinstance(value, str) and not value.strip():
            raise fail("is empty")
        try:
            number = float(value)
        except (TypeError, ValueError):
            raise fail(f"is {shown(value)}, not a number") from None
        except OverflowError:  # an integer beyond float's range
            raise fail(f"is {shown(value)}, far beyond any parameter's range") from None
        # text that reads as a number is shown as typed ("is -1", not "is '-1'")
        given = cut(value.strip()) if isinstance(value, str) else shown(value)
        if not math.isfinite(number):
            raise fail(f"is {given}")
        if self.type == "int":
            if number != int(number):
                raise fail(f"is {given}, not a whole number")
            number = int(number)
        if self.min is not None and number < self.min:
            raise fail(f"is {given}, below the minimum")
        if self.max is not None and number > self.max:
            raise fail(f"is {given}, above the maximum")
        return number


ParamSpecs = TypeAliasType("ParamSpecs", SkipJsonSchema[tuple[ParamSpec, ...]])
"""A model field holding parameter specs that stay out of its JSON form (give it
``Field(exclude=True)``; the form serves :class:`ParamsSchema` instead). An alias type,
because FastAPI collects every model named in a served model's field annotations, excluded
ones too, and would publish an unreferenced ``ParamSpec`` component in the API schema; it does
not look inside an alias."""


def shown(value: Any, keep: int = 60) -> str:
    """``repr(value)`` for a message, shortened (a request may send megabytes or an integer
    with more digits than Python prints)."""
    try:
        text = repr(value)
    except ValueError:  # int beyond sys.get_int_max_str_digits()
        return f"an integer of about {value.bit_length() * 0.30103:.0f} digits"
    return cut(text, keep)


def cut(text: str, keep: int = 60) -> str:
    """``text``, or its first ``keep`` characters and its length when longer."""
    return text if len(text) <= keep else f"{text[:keep]}… ({len(text)} characters)"


def validate_params(
    specs: Sequence[ParamSpec], given: Mapping[str, Any] | None, owner: str
) -> dict[str, Any]:
    """Check ``given`` against ``specs`` and fill in defaults.

    Parameters
    ----------
    specs
        The declared parameters.
    given
        Values supplied by the user (may be partial).
    owner
        Name used in messages ("algorithm 'kf' on right_shank").

    Raises
    ------
    ParameterError
        For an unknown name, a wrong type or a value out of range.
    """
    given = dict(given or {})
    by_name = {s.name: s for s in specs}
    unknown = sorted(set(given) - set(by_name))
    if unknown:
        known = ", ".join(by_name) or "none"
        raise ParameterError(
            f"{owner}: unknown {word_for(len(unknown), 'parameter')} {', '.join(unknown)}; known: "
            f"{known}"
        )
    values = {s.name: s.check(given.get(s.name, s.default), owner) for s in specs}
    check_pairs(by_name, values, owner, given=set(given))
    return values


def check_pairs(
    specs: Mapping[str, ParamSpec], values: Mapping[str, Any], owner: str,
    given: set[str] | None = None,
) -> None:  # fmt: skip
    """Every ``min_X`` below its ``max_X`` (the two bounds of one range, e.g. a walking bout's
    ``min_stride_s`` and ``max_stride_s``), whatever the algorithm: a range whose bounds cross
    would accept nothing. Raises :class:`ParameterError` naming both and their values, and
    which of them is the default (``given``: the names the user set)."""
    for name, upper in range_pairs(specs).items():
        spec = specs[name]
        lo, hi = values.get(name), values.get(upper)
        if isinstance(lo, int | float) and isinstance(hi, int | float) and not lo < hi:
            unit = f" {spec.unit}" if spec.unit else ""

            def origin(key: str) -> str:
                return "" if given is None or key in given else ", the default"

            raise ParameterError(
                f"{owner}: parameter {name!r} ({lo:g}{unit}{origin(name)}) must be below "
                f"{upper!r} ({hi:g}{unit}{origin(upper)}): the range they bound would hold "
                "nothing"
            )


def params_json_schema(specs: Sequence[ParamSpec], title: str = "") -> dict[str, Any]:
    """The JSON Schema of a parameter set: an object with one property per spec (each
    :meth:`ParamSpec.json_schema`), every one optional (defaults fill in), no others
    (:class:`~gaitscope.params.ParamsSchema`, what the API serves)."""
    return ParamsSchema.of(specs, title).model_dump(mode="json")


def defaults(specs: Sequence[ParamSpec]) -> dict[str, Any]:
    """Default value of each parameter."""
    return {s.name: s.default for s in specs}

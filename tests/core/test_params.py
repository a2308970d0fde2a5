"""ParamSpec is the source of every other form of a parameter: its JSON Schema, the API's
description, the web app's checks (``tests/core/param_cases.json`` runs in vitest too)."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import pytest

from gaitscope.exceptions import ParameterError
from gaitscope.params import ParamSpec, ParamsSchema, params_json_schema

PARAM_CASES = json.loads((Path(__file__).parent / "param_cases.json").read_text(encoding="utf-8"))


@pytest.mark.parametrize(
    "case", PARAM_CASES["cases"], ids=[f"{c['spec']}:{c['input']!r}" for c in PARAM_CASES["cases"]]
)
def test_a_typed_value_is_checked_as_the_app_checks_it(case: dict[str, Any]) -> None:
    """The shared table (web/src/lib/params.test.ts runs it against checkParam)."""
    spec = ParamSpec(**PARAM_CASES["specs"][case["spec"]]["spec"])
    if "ok" in case:
        value = spec.check(case["input"], owner="test")
        assert value == case["ok"] and isinstance(value, bool) == isinstance(case["ok"], bool)
        return
    with pytest.raises(ParameterError) as raised:
        spec.check(case["input"], owner="test")
    assert str(raised.value) == f"test: parameter {spec.name!r} ({spec.label}) {case['error']}"


@pytest.mark.parametrize("name", list(PARAM_CASES["specs"]))
def test_the_shared_cases_schema_is_the_spec_s(name: str) -> None:
    """The schema each case's form is built from in vitest is what the API serves for it."""
    entry = PARAM_CASES["specs"][name]
    spec = ParamSpec(**entry["spec"])
    assert spec.json_schema() == entry["schema"]
    served = ParamsSchema.of([spec]).model_dump(mode="json")["properties"][spec.name]
    assert served == entry["schema"]


def test_an_absent_keyword_is_left_out_not_null() -> None:
    text = ParamsSchema.of(
        [ParamSpec(name="n", label="N", type="int", default=3)]
    ).model_dump_json()
    assert text == (
        '{"type":"object","properties":{"n":{"type":"integer","title":"N","default":3}},'
        '"additionalProperties":false}'
    )


def test_a_number_s_schema_has_its_type_bounds_unit_default_and_help() -> None:
    spec = ParamSpec(
        name="cutoff", label="Cut-off", default=0.2, min=0.001, max=50.0, unit="Hz", help="High."
    )
    assert spec.json_schema() == {
        "title": "Cut-off",
        "type": "number",
        "minimum": 0.001,
        "maximum": 50.0,
        "default": 0.2,
        "description": "High.",
        "x-unit": "Hz",
    }


def test_integers_booleans_and_choices_map_to_their_json_types() -> None:
    whole = ParamSpec(name="n", label="N", type="int", default=3, min=1)
    assert whole.json_schema() == {"title": "N", "type": "integer", "minimum": 1, "default": 3}
    flag = ParamSpec(name="on", label="On", type="bool", default=True)
    assert flag.json_schema() == {"title": "On", "type": "boolean", "default": True}
    pick = ParamSpec(
        name="frame", label="Frame", type="choice", default="NED", choices=("NED", "ENU")
    )
    assert pick.json_schema() == {
        "title": "Frame",
        "type": "string",
        "enum": ["NED", "ENU"],
        "default": "NED",
    }


def test_a_parameter_set_is_an_object_of_optional_properties_and_nothing_else() -> None:
    a = ParamSpec(name="alpha", label="Alpha", default=1.0)
    b = ParamSpec(name="beta", label="Beta", type="int", default=2)
    schema = params_json_schema((a, b), title="KF")
    assert schema == {
        "title": "KF",
        "type": "object",
        "properties": {
            "alpha": {"title": "Alpha", "type": "number", "default": 1.0},
            "beta": {"title": "Beta", "type": "integer", "default": 2},
        },
        "additionalProperties": False,
    }


def test_the_lower_bound_of_a_range_names_its_upper_one_in_the_schema() -> None:
    lo = ParamSpec(name="min_stride_s", label="Shortest stride", default=0.5, unit="s")
    hi = ParamSpec(name="max_stride_s", label="Longest stride", default=3.0, unit="s")
    alone = ParamSpec(name="min_gap_s", label="Gap", default=1.0, unit="s")  # no max_gap_s
    props = params_json_schema((lo, alone, hi))["properties"]
    assert props["min_stride_s"]["x-below"] == "max_stride_s"
    assert "x-below" not in props["max_stride_s"] and "x-below" not in props["min_gap_s"]


def test_a_min_above_its_max_is_refused_naming_both() -> None:
    from gaitscope.params import validate_params

    specs = [
        ParamSpec(name="min_step_s", label="Shortest step", default=0.3, min=0.1, max=2, unit="s"),
        ParamSpec(name="max_step_s", label="Longest step", default=1.0, min=0.1, max=2, unit="s"),
        ParamSpec(name="min_rms_g", label="Least motion", default=0.05, unit="g"),  # no pair
    ]
    assert validate_params(specs, {"min_step_s": 0.5}, "t")["max_step_s"] == 1.0
    for lo, hi in [(1.5, 1.0), (0.8, 0.8)]:  # crossed, and a range of one point
        with pytest.raises(ParameterError) as raised:
            validate_params(specs, {"min_step_s": lo, "max_step_s": hi}, "t")
        assert str(raised.value).startswith(
            f"t: parameter 'min_step_s' ({lo:g} s) must be below 'max_step_s' ({hi:g} s)"
        )
    # only the maximum given, below the default minimum: the message says which is the default
    with pytest.raises(ParameterError) as raised:
        validate_params(specs, {"max_step_s": 0.2}, "t")
    assert str(raised.value).startswith(
        "t: parameter 'min_step_s' (0.3 s, the default) must be below 'max_step_s' (0.2 s)"
    )


def test_every_registry_s_defaults_keep_min_below_max() -> None:
    from gaitscope.gait import list_algorithms as gait_algorithms
    from gaitscope.orientation import list_algorithms as orientation_algorithms
    from gaitscope.params import validate_params

    for info in [*gait_algorithms(), *orientation_algorithms()]:
        validate_params(info.params, {}, info.name)  # raises on crossed defaults

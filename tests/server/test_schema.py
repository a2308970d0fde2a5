"""The API's schema is the library's models: requests and answers carry ``ProcessingConfig``,
``Layout``, ``SpikeEdit`` and ``AlgorithmInfo`` themselves (parameters as their JSON Schema),
so the web app's TypeScript types (generated from this schema) are never written by hand."""

from __future__ import annotations

import json
import re
from typing import Any

import pytest

from gaitscope.layout import Figure, Layout
from gaitscope.pipeline import ProcessingConfig, SpikeEdit


@pytest.fixture(scope="module")
def components() -> dict[str, Any]:
    from gaitscope.server.openapi import schema

    return schema()["components"]["schemas"]


def _ref(name: str) -> dict[str, str]:
    return {"$ref": f"#/components/schemas/{name}"}


def test_parameters_are_served_as_their_json_schema(components) -> None:
    assert "ParamSpecOut" not in components and "AlgorithmOut" not in components
    keywords = set(components["ParamSchema"]["properties"])
    assert keywords == {"type", "title", "description", "default", "minimum", "maximum", "enum"} | {
        "x-unit",
        "x-below",
    }
    algorithm = components["AlgorithmInfo"]
    assert algorithm["properties"]["params_schema"]["$ref"] == _ref("ParamsSchema")["$ref"]
    assert not {"params", "apply", "estimate", "estimate_angle"} & set(algorithm["properties"])
    assert set(algorithm["required"]) == set(algorithm["properties"])  # all in every answer
    gait = components["GaitAlgorithmOut"]["properties"]
    group = components["ParamGroupOut"]["properties"]
    for props in (gait, group):
        assert props["params_schema"]["$ref"] == _ref("ParamsSchema")["$ref"]
        assert "params" not in props
    # no answer carries a ParamSpec: the forms read the schema only
    assert "ParamSpec" not in components
    assert _ref("ParamSpec")["$ref"] not in json.dumps(components)


def test_every_component_of_the_served_schema_is_referenced() -> None:
    """Each component is reached from a route (directly or through other components): none is
    published for nothing (FastAPI collects models from excluded fields too)."""
    from gaitscope.server.openapi import schema

    served = schema()
    components = served["components"]["schemas"]
    refs = re.compile(r'"#/components/schemas/([^"]+)"')
    reached: set[str] = set()
    todo = set(refs.findall(json.dumps(served["paths"])))
    while todo:
        name = todo.pop()
        reached.add(name)
        todo |= set(refs.findall(json.dumps(components[name]))) - reached
    assert sorted(set(components) - reached) == []


@pytest.mark.parametrize(
    ("model", "field", "schema"),
    [
        ("CatalogueRequest", "config", "ProcessingConfig-Input"),
        ("FigureExportRequest", "layout", "Layout-Input"),
        ("WorkspaceSaveRequest", "layout", "Layout-Input"),
    ],
)
def test_requests_carry_the_library_s_models(components, model, field, schema) -> None:
    assert components[model]["properties"][field]["$ref"] == f"#/components/schemas/{schema}"


def test_a_workspace_s_session_carries_its_layout_and_configuration_typed(components) -> None:
    session = components["SessionOut"]["properties"]
    assert session["workspace_layout"]["anyOf"][0] == _ref("Layout-Output")
    assert session["workspace_config"]["anyOf"][0] == _ref("ProcessingConfig-Output")
    spikes = components["ProcessingConfig-Output"]["properties"]["spikes"]
    assert spikes["items"] == _ref("SpikeEdit-Output")


@pytest.mark.parametrize(
    ("model", "name"),
    [(ProcessingConfig, "ProcessingConfig"), (SpikeEdit, "SpikeEdit"), (Layout, "Layout")],
)
def test_what_the_library_gives_back_has_every_field(components, model, name) -> None:
    out = components[f"{name}-Output"]
    assert set(out["properties"]) == set(model.model_fields)
    assert set(out["required"]) == set(model.model_fields)


def test_a_figure_given_back_always_has_its_number(components) -> None:
    """In a request a figure's number may be left out (the layout numbers it)."""
    assert components["Figure-Output"]["properties"]["number"] == {
        "title": "Number",
        "type": "integer",
    }
    assert "number" not in components["Figure-Input"].get("required", [])
    layout = Layout.parse({"figures": [{"rows": 1, "cols": 2}, {}]})
    assert [f["number"] for f in layout.model_dump(mode="json")["figures"]] == [1, 2]
    assert Figure.model_fields.keys() == {"number", "rows", "cols", "cells"}

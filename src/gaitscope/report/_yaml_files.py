"""Reading the report's YAML files (normative sets, patient sidecars) with errors that name
the file, the line and the field."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import yaml

from gaitscope._yaml import load_yaml
from gaitscope.exceptions import GaitScopeError


def node_line(text: str, loc: Sequence[str | int]) -> int | None:
    """The 1-based line of the YAML node at ``loc`` (mapping keys and list indices), or of
    the deepest existing node on that path; None when the text does not parse."""
    try:
        node = yaml.compose(text, Loader=getattr(yaml, "CSafeLoader", yaml.SafeLoader))
    except yaml.YAMLError:
        return None
    if node is None:
        return None
    line = int(node.start_mark.line) + 1
    for part in loc:
        child = None
        if isinstance(node, yaml.MappingNode):
            for key, value in node.value:
                if key.value == str(part):
                    child, line = value, int(key.start_mark.line) + 1
                    break
        elif (
            isinstance(node, yaml.SequenceNode)
            and isinstance(part, int)
            and 0 <= part < len(node.value)
        ):
            child = node.value[part]
            line = int(child.start_mark.line) + 1
        if child is None:
            break
        node = child
    return line


def located_errors(text: str, errors: Sequence[tuple[Sequence[str | int], str]]) -> str:
    """``"line 12, bands.3.sd: Input should be greater than 0"`` per (location, message),
    joined by semicolons (the line left out where the text does not say)."""
    items = []
    for loc, message in errors:
        line = node_line(text, loc)
        field = ".".join(str(p) for p in loc) or "(top level)"
        items.append(f"line {line}, {field}: {message}" if line else f"{field}: {message}")
    return "; ".join(items)


def parse_mapping(
    text: str, where: str, expected: str, error: type[GaitScopeError]
) -> dict[str, Any]:
    """The YAML mapping in ``text`` (empty for an empty file); ``error`` with the line when it
    is not YAML, with ``expected`` when it is not a mapping."""
    try:
        data = load_yaml(text)
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        line = f", line {mark.line + 1}" if mark is not None else ""
        problem = getattr(exc, "problem", None) or exc
        raise error(f"{where}{line}: not valid YAML ({problem})") from None
    if data is None:
        return {}
    if not isinstance(data, dict):
        raise error(f"{where}: {expected}")
    return data

"""The parameter tables of ``docs/orientation.md``, generated from the registry.

    .venv/bin/python -m gaitscope.orientation._docs     # print every table

A test checks that the document contains each table exactly as generated, so the document and
the parameter specs cannot drift apart.
"""

from __future__ import annotations

from gaitscope.orientation._registry import AlgorithmInfo, list_algorithms


def _value(value: object) -> str:
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        return f"{value:g}"
    return str(value)


def parameter_table(info: AlgorithmInfo) -> str:
    """Markdown table of one algorithm's parameters (and its segment defaults)."""
    if not info.params:
        return f"`{info.name}` has no parameters."
    lines = [
        f"| `{info.name}` parameter | label | default | range | description |",
        "|---|---|---|---|---|",
    ]
    for p in info.params:
        unit = f" {p.unit}" if p.unit and p.type in ("float", "int") else ""
        lines.append(
            f"| `{p.name}` | {p.label} | {_value(p.default)}{unit} | {p.range_text()} | {p.help} |"
        )
    for segment, values in info.segment_defaults.items():
        shown = ", ".join(f"`{k}` {_value(v)}" for k, v in values.items())
        lines.append(f"\nDefaults on `{segment}` units: {shown}.")
    return "\n".join(lines)


def render() -> str:
    """Every built-in algorithm's table, in registry order."""
    return "\n\n".join(
        f"### {a.name}\n\n{parameter_table(a)}"
        for a in list_algorithms()
        if a.source == "gaitscope"
    )


if __name__ == "__main__":
    print(render())

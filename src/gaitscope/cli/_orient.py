"""``gaitscope algorithms``: orientation algorithms (built-in and plugin) and parameters."""

from __future__ import annotations

from typing import Annotated

import typer
from rich.markup import escape

from gaitscope.cli._app import app, console, err_console, print_json, print_table
from gaitscope.exceptions import ParameterError


@app.command()
def algorithms(
    name: Annotated[str | None, typer.Argument(help="Show one algorithm's parameters.")] = None,
    kind: Annotated[
        str | None, typer.Option("--kind", help="Only 'angle' or 'orientation' algorithms.")
    ] = None,
    segment: Annotated[
        str | None,
        typer.Option("--segment", help="Only those suited to a segment (arm, trunk...)."),
    ] = None,
    as_json: Annotated[bool, typer.Option("--json", help="Print one JSON object.")] = False,
) -> None:
    """List the orientation algorithms, or describe one with its typed parameters."""
    from gaitscope.orientation import get_algorithm, list_algorithms, plugin_errors

    if kind not in (None, "angle", "orientation"):
        raise ParameterError(f"--kind must be 'angle' or 'orientation'; got {kind!r}")
    infos = [get_algorithm(name)] if name else list_algorithms(kind, segment)  # type: ignore[arg-type]
    if as_json:
        print_json({"algorithms": [a.to_json() for a in infos], "plugin_errors": plugin_errors()})
        return
    if name:
        info = infos[0]
        console.print(
            f"[bold]{escape(info.name)}[/bold] ({escape(info.label)}, {escape(info.kind)}): "
            f"{escape(info.help)}",
            markup=True,
        )
        print_table(
            ("parameter", "label", "default", "range", "help"),
            [(p.name, p.label, str(p.default), p.range_text(), p.help) for p in info.params],
        )
        for seg, values in info.segment_defaults.items():
            shown = ", ".join(f"{k} {v:g}" for k, v in values.items())
            console.print(f"defaults on {seg}: {shown}")
        return
    rows = [
        (
            a.name,
            a.label,
            a.kind,
            ", ".join(a.requires) + (f" (+{', '.join(a.optional)})" if a.optional else ""),
            ", ".join(a.outputs),
            a.source,
        )
        for a in infos
    ]
    print_table(("name", "label", "kind", "needs", "outputs", "source"), rows)
    for message in plugin_errors():
        err_console.print(
            f"[yellow]warning:[/yellow] {escape(message)}", highlight=False, markup=True
        )

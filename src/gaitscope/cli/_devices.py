"""``gaitscope devices …``: list, propose (``new``) and check device descriptions.

``gaitscope devices [FILES] [--json]`` lists them (as before); ``gaitscope devices new`` and
``gaitscope devices check`` are subcommands. Not ``gaitscope device`` (singular), which talks
to a GaitWatch over its serial port.
"""

from __future__ import annotations

import re
from pathlib import Path
from typing import Annotated, Any

import typer
from rich.markup import escape
from typer.core import TyperGroup

from gaitscope._words import counted
from gaitscope.cli._app import app, console, print_json, print_table
from gaitscope.devices import list_devices


class _ListByDefault(TyperGroup):
    """A group whose default command is ``list``: any other first word is its argument."""

    def parse_args(self, ctx: Any, args: list[str]) -> list[str]:
        if not args or (args[0] not in self.commands and args[0] not in ("--help", "-h")):
            args = ["list", *args]
        return super().parse_args(ctx, args)


devices_app = typer.Typer(
    name="devices",
    cls=_ListByDefault,
    help=(
        "Device descriptions: list them (the default), propose one for a new IMU from a sample "
        "file (new), check what one reads from a sample (check)."
    ),
)
app.add_typer(devices_app)
JsonOption = Annotated[bool, typer.Option("--json", help="Print one JSON object.")]


@devices_app.command("list")
def list_command(
    extra: Annotated[
        list[Path] | None, typer.Argument(help="Extra device YAML files to check.")
    ] = None,
    as_json: JsonOption = False,
) -> None:
    """List the known device descriptions (built-in ones and the files given)."""
    specs = list_devices(list(extra or []))
    if as_json:
        print_json({"devices": [d.model_dump(mode="json") for d in specs]})
        return
    print_table(
        ("id", "name", "format", "units"),
        [(d.id, d.name, d.format.kind, ", ".join(d.unit_ids)) for d in specs],
    )


def _default_id(out: Path) -> str:
    text = re.sub(r"[^a-z0-9_-]+", "-", out.stem.lower()).strip("-_")
    return text if text[:1].isalpha() else f"imu-{text}" if text else "my-imu"


def _print_columns(found: Any) -> None:
    layout = found.text or found.binary
    console.print(
        f"[bold]{escape(str(found.path))}[/bold]: {escape(found.kind)} sample, "
        f"{found.n_rows:d} rows sniffed",
        markup=True,
    )
    if found.text is not None:
        t = found.text
        delim = {"\t": "tab", "whitespace": "whitespace"}.get(t.delimiter, repr(t.delimiter))
        console.print(
            f"delimiter {delim}, {counted(t.skip_rows, 'line')} before the header, "
            + (f"{counted(t.header_rows, 'header row')}" if t.column_names else "no column names")
            + f", {t.line_ending} line ends"
            + (", gzip" if t.compression == "gzip" else ""),
            highlight=False,
        )
    elif layout is not None:
        console.print(
            f"{layout.frame_bytes}-byte frames after {layout.header_bytes} header bytes",
            highlight=False,
        )
    rows = []
    for c in found.columns:
        g = c.guess
        what = (
            f"time ({g.time_unit}" + (f", wraps at {g.wrap})" if g.wrap else ")")
            if g.role == "time"
            else " ".join(str(p) for p in (g.side, g.segment, g.sensor, g.axis) if p)
            if g.role == "sensor"
            else "?"
        )
        rng = f"{c.stats.min:g} … {c.stats.max:g}" if c.stats else ""
        rows.append((c.position, c.name or "", c.dtype, rng, what, g.reason))
    print_table(("#", "column", "type", "range", "guess", "why"), rows)


@devices_app.command("new")
def new_command(
    sample: Annotated[Path, typer.Argument(help="A sample file of the new IMU.")],
    out: Annotated[Path, typer.Option("--out", "-o", help="Description to write (.yaml).")],
    device_id: Annotated[
        str | None, typer.Option("--id", help="Its id (default: from the file name).")
    ] = None,
    name: Annotated[str | None, typer.Option("--name", help="Its human name.")] = None,
    rate: Annotated[
        float | None,
        typer.Option("--rate", help="Sampling rate in Hz (when the file counts samples)."),
    ] = None,
    frame: Annotated[
        str | None,
        typer.Option(
            "--frame",
            help="Binary sample: the little-endian frame, NAME:TYPE,... (i1 u1 i2 u2 i4 u4 f4 f8).",
        ),
    ] = None,
    header_bytes: Annotated[
        int, typer.Option("--header-bytes", help="Binary sample: bytes before the first frame.")
    ] = 0,
    force: Annotated[bool, typer.Option("--force", help="Overwrite an existing file.")] = False,
    as_json: JsonOption = False,
) -> None:
    """Propose a description from a sample's sniffed columns (check and edit it after)."""
    from gaitscope._io import write_text_atomic
    from gaitscope.describe.propose import propose_device
    from gaitscope.describe.sniff import sniff_file

    found = sniff_file(sample, frame=frame, header_bytes=header_bytes)
    proposal = propose_device(
        found, device_id=device_id or _default_id(out), name=name, sampling_rate_hz=rate
    )
    write_text_atomic(out, proposal.yaml, overwrite=force)
    if as_json:
        print_json({"sniff": found.model_dump(mode="json"), "edits": list(proposal.edits)})
        return
    _print_columns(found)
    for w in found.warnings:
        console.print(f"[yellow]•[/yellow] {escape(w)}", highlight=False, markup=True)
    console.print(f"wrote {out}", highlight=False)
    if proposal.edits:
        console.print("edit by hand (listed at the top of the file too):")
        for e in proposal.edits:
            console.print(f"  - {e}", highlight=False)
    console.print(f"then: gaitscope devices check {out} {sample}", highlight=False)


@devices_app.command("check")
def check_command(
    description: Annotated[str, typer.Argument(help="Device YAML file (or built-in id).")],
    sample: Annotated[Path, typer.Argument(help="A sample file to read with it.")],
    as_json: JsonOption = False,
) -> None:
    """Report what a description reads from a sample: units, sensors, rate, warnings."""
    from gaitscope.describe.check import check_device

    report = check_device(description, sample)
    if as_json:
        print_json(report.model_dump(mode="json"))
        return
    console.print(
        f"[bold]{escape(str(report.sample))}[/bold] read as [cyan]{escape(report.name)}[/cyan] "
        f"({escape(report.format)}): "
        f"{report.fs:g} Hz, {report.n_samples:d} samples, {report.duration_s:.2f} s"
        + (f", started {escape(str(report.start_time))}" if report.start_time else ""),
        highlight=False,
        markup=True,
    )
    rows = []
    for s in report.sensors:
        for k, a in enumerate(s.axes):
            rng = "no valid value" if a.min is None else f"{a.min:g} … {a.max:g}"
            if a.n_invalid:
                rng += f" ({a.n_invalid} invalid)"
            rows.append((
                f"{s.unit_label} ({s.segment})" if k == 0 else "",
                s.sensor if k == 0 else "",
                a.axis,
                a.channel,
                f"{a.sign:+d}",
                rng,
                f"{s.raw_unit} → {s.calibrated_unit} ({s.calibration})" if k == 0 else "",
            ))  # fmt: skip
    headers = ("unit", "sensor", "axis", "channel", "sign", "raw min … max", "raw → unit")
    print_table(headers, rows)
    for w in report.warnings:
        console.print(
            f"[yellow]warning[/yellow] {escape(w)}", highlight=False, soft_wrap=True, markup=True
        )
    for h in report.hints:
        console.print(
            f"[magenta]check[/magenta] {escape(h)}", highlight=False, soft_wrap=True, markup=True
        )
    if not report.warnings and not report.hints:
        console.print("[green]no quality warnings, no unit hints[/green]", markup=True)

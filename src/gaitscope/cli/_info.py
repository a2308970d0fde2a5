"""``gaitscope info``."""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING, Annotated

import typer
from rich.markup import escape

from gaitscope._words import counted
from gaitscope.cli._app import app, console, delayed_progress, print_json, print_table

if TYPE_CHECKING:
    from gaitscope.recording import Recording

DeviceOption = Annotated[
    str | None,
    typer.Option("--device", "-d", help="Device id or YAML description (detected if omitted)."),
]
RecordingOption = Annotated[
    int,
    typer.Option("--recording", help="Which recording of a card image holding several (0-based)."),
]
CsvMetadataOption = Annotated[
    str,
    typer.Option(
        "--csv-metadata",
        help="CSV: metadata in a sidecar NAME.json (sidecar) or a first comment line (embed).",
    ),
]


def load(file: Path, device: str | None, recording: int = 0, quiet: bool = False) -> Recording:
    """Read a recording with a progress bar when it takes long."""
    from gaitscope.readers import read

    with delayed_progress(f"Reading {file.name}", enabled=not quiet):
        return read(file, device, recording=recording)


def _print_summary(rec: Recording) -> None:
    s = rec.summary()
    console.print(f"[bold]{escape(str(s['file']))}[/bold]", markup=True)
    console.print(
        f"device [cyan]{escape(rec.device.name)}[/cyan] ({escape(s['format'])}), {s['fs']:g} Hz, "
        f"{s['n_samples']:d} samples, {s['duration_s']:.2f} s"
        + (f", started {escape(str(s['start_time']))}" if s["start_time"] else ""),
        markup=True,
    )
    if rec.metadata.prefix or rec.metadata.file_id is not None:
        console.print(
            f"file prefix {rec.metadata.prefix!r}, file number {rec.metadata.file_id}",
        )
    rows = [
        (unit["label"], sensor["id"], " ".join(sensor["axes"]), sensor["raw_unit"], sensor["unit"])
        for unit in s["units"]
        for sensor in unit["sensors"]
    ]
    print_table(("unit", "sensor", "axes", "raw unit", "unit"), rows)
    if rec.warnings:
        console.print(
            f"[yellow]{escape(counted(len(rec.warnings), 'warning'))}:[/yellow]", markup=True
        )
        for w in rec.warnings:
            console.print(
                f"  [yellow]•[/yellow] [bold]{escape(w.kind)}[/bold]: {escape(w.message)}",
                markup=True,
            )
    else:
        console.print("[green]no quality warnings[/green]", markup=True)


@app.command()
def info(
    file: Annotated[Path, typer.Argument(help="Recording to describe.")],
    device: DeviceOption = None,
    recording: RecordingOption = 0,
    as_json: Annotated[bool, typer.Option("--json", help="Print one JSON object.")] = False,
) -> None:
    """Describe a recording: device, rate, duration, units, sensors and quality warnings."""
    rec = load(file, device, recording, quiet=as_json)
    if as_json:
        from gaitscope.readers import list_sd_recordings

        summary = rec.summary()
        if rec.metadata.format == "gaitwatch-sd":
            summary["recordings_on_card"] = [h.to_dict() for h in list_sd_recordings(file)]
        print_json(summary)
    else:
        _print_summary(rec)
        if rec.metadata.header.get("recordings_on_card", 1) > 1:
            console.print(
                f"the card holds {rec.metadata.header['recordings_on_card']} recordings; "
                "choose one with --recording N"
            )

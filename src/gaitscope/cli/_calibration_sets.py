"""``gaitscope calibration list|show|import-lab``: the calibration sets."""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING, Annotated, Any

import typer
from rich.markup import escape

from gaitscope.cli._app import app, console, format_value, print_json, print_table
from gaitscope.exceptions import CalibrationError

if TYPE_CHECKING:
    from gaitscope.calibration import CalibrationSet

calibration_app = typer.Typer(help="List and show calibration sets.", no_args_is_help=True)
app.add_typer(calibration_app, name="calibration")

JsonOption = Annotated[bool, typer.Option("--json", help="Print one JSON object.")]
ForceOption = Annotated[bool, typer.Option("--force", help="Overwrite existing calibrations.")]


RootsOption = Annotated[
    list[Path] | None,
    typer.Option("--calibration", "-c", help="Extra folder holding calibration sets (repeatable)."),
]


@calibration_app.command("list")
def calibration_list(
    device: Annotated[
        str | None, typer.Option("--device", "-d", help="Only sets for this device id.")
    ] = None,
    roots: RootsOption = None,
    as_json: JsonOption = False,
) -> None:
    """List the calibration sets: explicit folders, the user folder, then the shipped ones."""
    from gaitscope.calibration import list_sets, user_root

    sets = list_sets(device, roots=roots)
    if as_json:
        print_json({"sets": [s.summary() for s in sets], "user_folder": str(user_root())})
        return
    print_table(
        ("id", "device", "origin", "entries", "label", "path"),
        [(s.id, s.device, s.origin, str(len(s.files)), s.label, str(s.path)) for s in sets],
    )
    console.print(f"user folder: {user_root()}", highlight=False)


def _entry_summary(cal_set: CalibrationSet, unit: str, sensor: str) -> dict[str, Any]:
    out: dict[str, Any] = {
        "unit": unit,
        "sensor": sensor,
        "file": str(cal_set.files[(unit, sensor)]),
    }
    try:
        cal = cal_set.get(unit, sensor)
    except CalibrationError as exc:
        out["error"] = str(exc)
        return out
    out.update(cal.to_dict())
    return out


@calibration_app.command("show")
def calibration_show(
    set_id: Annotated[str, typer.Argument(help="Set id or folder.")],
    unit: Annotated[str | None, typer.Option("--unit", "-u", help="Only this unit.")] = None,
    sensor: Annotated[str | None, typer.Option("--sensor", "-s", help="Only this sensor.")] = None,
    roots: RootsOption = None,
    as_json: JsonOption = False,
) -> None:
    """Show the parameters and quality of a set's calibrations."""
    from gaitscope.calibration import load_set

    cal_set = load_set(set_id, roots=roots)
    every = cal_set.keys()
    keys = [
        k for k in every if (unit is None or k[0] == unit) and (sensor is None or k[1] == sensor)
    ]
    if unit is not None and not keys:
        have = ", ".join(f"{u}/{s}" for u, s in every)
        what = unit + (f"/{sensor}" if sensor else "")
        raise CalibrationError(f"set {cal_set.id!r} has nothing for {what}; it has: {have}")
    entries = [_entry_summary(cal_set, u, s) for u, s in keys]
    if as_json:
        print_json({**cal_set.summary(), "entries": entries})
        return
    console.print(
        f"[bold]{escape(cal_set.id)}[/bold] ({escape(cal_set.device)}, {escape(cal_set.origin)}): "
        f"{escape(cal_set.label)}",
        markup=True,
    )
    if cal_set.description:
        console.print(cal_set.description, highlight=False)
    for entry in entries:
        model = str(entry.get("model", "?"))
        console.print(
            f"[bold]{escape(entry['unit'])} {escape(entry['sensor'])}[/bold]: {escape(model)}",
            markup=True,
        )
        if "error" in entry:
            console.print(f"  [red]{escape(entry['error'])}[/red]", markup=True)
            continue
        console.print(
            f"  axes {', '.join(entry['axes'])}, {entry['raw_unit']} → {entry['physical_unit']}"
        )
        for key, value in entry["parameters"].items():
            text = format_value(value)
            console.print(f"  {key}: {text if len(text) < 200 else text[:200] + '…'}")
        q = entry.get("quality")
        if q:
            console.print(f"  quality: {q['verdict']} — {q['summary']}")
        if entry.get("created") or entry.get("source"):
            console.print(
                f"  {entry.get('created') or ''} {entry.get('source') or ''}".rstrip(),
                highlight=False,
            )


@calibration_app.command("import-lab")
def calibration_import_lab(
    folder: Annotated[Path, typer.Argument(help="Folder with the lab's *CalParams.mat files.")],
    out: Annotated[Path, typer.Option("--out", "-o", help="Calibration set folder to write.")],
    device: Annotated[
        str, typer.Option("--device", "-d", help="Device id of the files.")
    ] = "gaitwatch",
    force: ForceOption = False,
) -> None:
    """Migrate the lab's MATLAB calibration parameter files into a calibration set."""
    from gaitscope.calibration import import_lab_folder

    for path in import_lab_folder(folder, out, force=force, device=device):
        console.print(f"wrote {path}")

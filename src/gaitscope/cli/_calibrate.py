"""``gaitscope calibrate <procedure>``: one unit of a calibration recording; writes the files.

One command per calibration procedure of the registry
(:func:`gaitscope.calibration.procedures.procedures`): its help, its ``--axis`` (per-axis
procedures), its field options (the magnetometer) and its algorithm options (``--window-s``,
``--rotation-deg``…, generated from the procedure's :class:`~gaitscope.params.ParamSpec`
groups). The fit runs exactly as in the web app (the procedure's ``run``), and the files are
written through the library's save planning: nothing is written when the procedure refuses the
data, an existing calibration is replaced only with ``--force``, a poor one is saved only with
``--accept-poor``.
"""

from __future__ import annotations

import inspect
from pathlib import Path
from typing import Annotated, Any

import typer
from rich.markup import escape

from gaitscope.calibration import (
    OverwriteNotConfirmedError,
    PoorCalibrationError,
    plan_save,
    reference_field,
    set_target,
    user_root,
    write_plan,
)
from gaitscope.calibration.procedures import (
    CalibrationProcedure,
    FitReport,
    procedure_inputs,
    procedures,
)
from gaitscope.cli._app import LAZY_GROUPS, console, format_value, print_json
from gaitscope.cli._info import DeviceOption, RecordingOption, load
from gaitscope.cli._param_options import with_param_options
from gaitscope.constants import MUNICH_FIELD_GAUSS
from gaitscope.exceptions import CalibrationError
from gaitscope.recording import Recording

# Loaded by `gaitscope calibrate ...` only (cli._app.LAZY_GROUPS, which holds its help line).
calibrate_app = typer.Typer(
    help=LAZY_GROUPS["calibrate"].help, no_args_is_help=True, add_completion=False
)

#: Longest set name (``check_name``).
MAX_SET_NAME = 64

# -- options -----------------------------------------------------------------------------------
FileArgument = Annotated[Path, typer.Argument(help="The calibration recording.")]
UnitOption = Annotated[str, typer.Option("--unit", "-u", help="Unit id (e.g. left_shank, trunk).")]
OutOption = Annotated[
    Path | None,
    typer.Option(
        "--out",
        "-o",
        help="Calibration set folder to write into (default: <user folder>/<device>-<prefix>).",
    ),
]
ForceOption = Annotated[bool, typer.Option("--force", help="Overwrite an existing calibration.")]
AcceptPoorOption = Annotated[
    bool,
    typer.Option("--accept-poor", help="Save the calibration even if its verdict is poor."),
]
JsonOption = Annotated[bool, typer.Option("--json", help="Print one JSON object.")]
AxisOption = Annotated[
    str | None,
    typer.Option("--axis", "-a", help="Only this axis (default: every axis of the sensor)."),
]
FieldGaussOption = Annotated[
    float | None,
    typer.Option(
        "--field-gauss",
        help=f"Local field intensity in gauss (default {MUNICH_FIELD_GAUSS}, the lab's).",
    ),
]
LatOption = Annotated[float | None, typer.Option("--lat", help="Latitude (°) for the IGRF field.")]
LonOption = Annotated[float | None, typer.Option("--lon", help="Longitude (°, east positive).")]
AltOption = Annotated[float, typer.Option("--alt", help="Altitude above the ellipsoid (km).")]
DateOption = Annotated[
    str | None,
    typer.Option("--date", help="Date of the session, YYYY-MM-DD (default: the recording's)."),
]


def _parameter(name: str, annotation: Any, default: Any = inspect.Parameter.empty) -> Any:
    return inspect.Parameter(
        name, inspect.Parameter.POSITIONAL_OR_KEYWORD, default=default, annotation=annotation
    )


def _signature(proc: CalibrationProcedure) -> inspect.Signature:
    """The command's options: the recording, the unit, the axis and field when the procedure
    takes them, where to write; ``params`` receives the generated algorithm options."""
    params = [_parameter("file", FileArgument), _parameter("unit", UnitOption)]
    if proc.per_axis:
        params.append(_parameter("axis", AxisOption, None))
    if proc.uses_field:
        params += [
            _parameter("field_gauss", FieldGaussOption, None),
            _parameter("lat", LatOption, None),
            _parameter("lon", LonOption, None),
            _parameter("alt", AltOption, 0.0),
            _parameter("date", DateOption, None),
        ]
    params += [
        _parameter("device", DeviceOption, None),
        _parameter("recording", RecordingOption, 0),
        _parameter("out", OutOption, None),
        _parameter("force", ForceOption, False),
        _parameter("accept_poor", AcceptPoorOption, False),
        _parameter("as_json", JsonOption, False),
        inspect.Parameter("params", inspect.Parameter.KEYWORD_ONLY, annotation=dict),
    ]
    return inspect.Signature(params)


def default_out(rec: Recording, file: Path) -> Path:
    """``<user folder>/<device>-<file prefix>``: where a new set goes without ``--out``."""
    name = rec.metadata.prefix or file.stem
    safe = (
        "".join(c if c.isalnum() or c in "-_" else "-" for c in name).strip("-").lower()
        or "session"
    )
    return user_root() / f"{rec.device.id}-{safe}"[:MAX_SET_NAME]


def _print(report: FitReport, written: list[Path], as_json: bool, file: Path) -> None:
    if as_json:
        print_json(
            {
                "file": str(file),
                "unit": report.unit,
                "procedure": report.procedure,
                "verdict": {"level": report.verdict.level, "headline": report.verdict.headline},
                "calibrations": [{"sensor": s, **c.to_dict()} for s, c in report.calibrations],
                "written": [str(p) for p in written],
            }
        )
        return
    for sensor, cal in report.calibrations:
        q = cal.quality
        colour = {"good": "green", "acceptable": "yellow", "poor": "red"}.get(
            q.verdict if q else "", "white"
        )
        console.print(
            f"[bold]{escape(report.unit)} {escape(sensor)}[/bold]: {escape(cal.model)} calibration",
            markup=True,
        )
        for key, value in cal.parameters().items():
            console.print(f"  {key}: {format_value(value)}")
        if q is not None:
            console.print(
                f"  quality: [{colour}]{escape(q.verdict)}[/] — {escape(q.summary)}", markup=True
            )
            if q.standard_errors:
                console.print(f"  standard errors: {format_value(q.standard_errors)}")
            if q.condition_number is not None:
                console.print(f"  condition number: {q.condition_number:.3g}")
            for warning in q.warnings:
                console.print(f"  [yellow]•[/yellow] {escape(warning)}", markup=True)
    for path in written:
        console.print(f"wrote {path}")


def _calibrate(proc: CalibrationProcedure, **options: Any) -> None:
    """Run ``proc`` on the recording, plan the save, write, report."""
    file: Path = options["file"]
    as_json: bool = options["as_json"]
    rec = load(file, options["device"], options["recording"], quiet=as_json)
    inputs = procedure_inputs(
        rec, options["unit"], proc, axis=options.get("axis"), source=file.name
    )
    field = None
    if proc.uses_field:
        field = reference_field(
            options["field_gauss"],
            options["lat"],
            options["lon"],
            options["alt"],
            options["date"],
            recording_date=inputs.recording_date,
        )
    report = proc.run(inputs, options["params"], field=field)
    if report.refusal is not None:
        raise CalibrationError(report.refusal)
    target = set_target(options["out"] or default_out(rec, file), rec.device.id)
    plan = plan_save(target, [(inputs.unit, s, c) for s, c in report.calibrations])
    try:
        written = write_plan(plan, overwrite=options["force"], accept_poor=options["accept_poor"])
    except OverwriteNotConfirmedError as exc:
        raise CalibrationError(f"{exc}; pass --force to overwrite") from None
    except PoorCalibrationError as exc:
        raise CalibrationError(
            f"{report.unit}: {report.verdict.headline}. {exc}; pass --accept-poor to save it"
        ) from None
    _print(report, written, as_json, file)


def _command(proc: CalibrationProcedure) -> None:
    def command(**options: Any) -> None:
        _calibrate(proc, **options)

    command.__signature__ = _signature(proc)  # type: ignore[attr-defined]
    command.__doc__ = proc.help
    command.__name__ = f"calibrate_{proc.name}"
    groups = {g.name: g.params for g in proc.param_groups}
    calibrate_app.command(proc.name)(with_param_options(**groups)(command))


for _proc in procedures():
    _command(_proc)

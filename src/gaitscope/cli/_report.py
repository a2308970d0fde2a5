"""``gaitscope report``: a clinical gait report (PDF or HTML) of a recording."""

from __future__ import annotations

import shlex
from pathlib import Path
from typing import TYPE_CHECKING, Annotated

import typer
from rich.markup import escape

from gaitscope.cli._app import app, check_outputs, console, err_console
from gaitscope.cli._info import DeviceOption, load
from gaitscope.cli._process import _config as processing_config
from gaitscope.cli._process import run_with_progress
from gaitscope.exceptions import GaitScopeError

if TYPE_CHECKING:
    from gaitscope.gait import GaitConfig, GaitResult
    from gaitscope.pipeline import ProcessingConfig, Result


#: How the recordings are processed and analysed (shared with ``report normative build``).
GaitConfigOption = Annotated[
    Path | None, typer.Option("--config", "-c", help="Gait configuration (YAML/JSON).")
]
ProcessingOption = Annotated[
    Path | None, typer.Option("--processing", help="Processing configuration (YAML/JSON).")
]
CalibrationOption = Annotated[
    str | None, typer.Option("--calibration", help="Calibration set id or folder.")
]


def _analyse(
    file: Path, device: str | None, processing: ProcessingConfig, gait: GaitConfig
) -> tuple[GaitResult, Result]:
    from gaitscope.gait import analyse

    processed = run_with_progress(load(file, device), processing)
    return analyse(processed, gait), processed


#: What an anonymised report's command writes for the files that can name the patient or
#: date the recording (the recordings, the patient files, the report itself).
_ANONYMOUS = {"--compare": "OTHER_RECORDING", "--patient": "PATIENT.yaml",
              "--compare-patient": "OTHER_PATIENT.yaml"}  # fmt: skip


def _command(
    argv: dict[str, str | Path | None], file: Path, out: Path, anonymise: bool = False
) -> str:
    """The command that rebuilds the report; anonymised, without the recordings' and patient
    files' names (a GaitWatch file's name holds its date and time) and with the settings
    files by name only (their folders can name the patient)."""
    parts = ["gaitscope", "report", "RECORDING" if anonymise else str(file)]
    for option, value in argv.items():
        if value is None:
            continue
        if anonymise:
            parts += [option, _ANONYMOUS.get(option, Path(str(value)).name)]
        else:
            parts += [option, str(value)]
    if anonymise:
        parts += ["--anonymise", "-o", f"report{Path(out).suffix}"]
    else:
        parts += ["-o", str(out)]
    return shlex.join(parts)


@app.command("report")
def report_command(
    file: Annotated[Path, typer.Argument(help="Recording to report on.")],
    out: Annotated[Path, typer.Option("--out", "-o", help="The report: .pdf or .html.")],
    compare: Annotated[
        Path | None, typer.Option("--compare", help="A second session to put beside this one.")
    ] = None,
    normative: Annotated[
        Path | None,
        typer.Option("--normative", help="Normative bands (YAML; default: GaitScope's "
                     "healthy-adult set)."),
    ] = None,
    patient: Annotated[
        Path | None, typer.Option("--patient", help="Patient and session fields (YAML).")
    ] = None,
    compare_patient: Annotated[
        Path | None,
        typer.Option("--compare-patient", help="Patient and session fields of --compare."),
    ] = None,
    anonymise: Annotated[
        bool, typer.Option("--anonymise", help="Drop names and shift every date.")
    ] = False,
    config: GaitConfigOption = None,
    processing: ProcessingOption = None,
    calibration: CalibrationOption = None,
    device: DeviceOption = None,
    force: Annotated[bool, typer.Option("--force", help="Overwrite an existing report.")] = False,
) -> None:  # fmt: skip
    """A clinical gait report (PDF or HTML): parameters against normative bands.

    Also the cycle curves, variability, turns, bouts, data quality and methods.

    `--compare` puts a second session beside the first.

    `gaitscope report normative build RECORDINGS... -o lab.yaml` builds normative bands."""
    from gaitscope.gait import GaitConfig
    from gaitscope.report import (
        Session,
        build,
        load_normative,
        load_patient,
        report_format,
        write_report,
    )

    # Everything the user gave is checked before the recordings are read.
    report_format(out)
    check_outputs(
        out, inputs=(file, compare, normative, patient, compare_patient, config, processing, device)
    )
    if out.exists() and not force:
        raise GaitScopeError(f"{out} exists; pass --force to overwrite it")
    if compare_patient is not None and compare is None:
        raise GaitScopeError("--compare-patient needs --compare (the second session)")
    for path in (file, compare):
        if path is not None and not path.is_file():
            raise GaitScopeError(f"{path}: recording not found")
    norms = load_normative(normative)
    info = load_patient(patient) if patient else None
    other_info = load_patient(compare_patient) if compare_patient else None
    gait_cfg = GaitConfig.load(config) if config else GaitConfig()
    proc_cfg = processing_config(processing, calibration, None)

    gait, processed = _analyse(file, device, proc_cfg, gait_cfg)
    session = None
    if compare is not None:
        other_gait, other_processed = _analyse(compare, device, proc_cfg, gait_cfg)
        session = Session(other_gait, other_processed, other_info)
    options: dict[str, str | Path | None] = {
        "--compare": compare, "--normative": normative, "--patient": patient,
        "--compare-patient": compare_patient, "--config": config, "--processing": processing,
        "--calibration": calibration, "--device": device,
    }  # fmt: skip
    command = _command(options, file, out, anonymise)
    model = build(
        gait, processed, patient=info, normative=norms, anonymise=anonymise, compare=session,
        command=command,
    )  # fmt: skip
    write_report(model, out, overwrite=True)
    console.print(f"wrote {out}")
    warnings = [*model.quality.gait_warnings]
    if model.comparison is not None:
        warnings += model.comparison.warnings
    for warning in warnings:
        err_console.print(
            f"[yellow]warning:[/yellow] {escape(warning)}",
            highlight=False,
            soft_wrap=True,
            markup=True,
        )

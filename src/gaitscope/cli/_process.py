"""``gaitscope signals`` and what ``gaitscope process`` (:mod:`gaitscope.cli._process_command`)
and ``gaitscope gait`` share: the configuration, the progress bar, the warnings."""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING, Annotated

import typer
from rich.markup import escape
from rich.progress import BarColumn, Progress, TimeElapsedColumn

from gaitscope.cli._app import (
    app,
    err_console,
    plain_column,
    print_json,
    print_table,
)
from gaitscope.cli._info import DeviceOption, RecordingOption, load

if TYPE_CHECKING:
    from gaitscope.pipeline import ProcessingConfig, Result
    from gaitscope.recording import Recording


def _split(text: str | None) -> list[str] | None:
    return [s.strip() for s in text.split(",") if s.strip()] if text else None


def run_with_progress(rec: Recording, config: ProcessingConfig, quiet: bool = False) -> Result:
    """Process with a rich progress bar (fraction and stage text)."""
    from gaitscope.pipeline import process

    if quiet:
        return process(rec, config)
    with Progress(
        plain_column("{task.description:<40}"),
        BarColumn(),
        plain_column("{task.percentage:>3.0f}%"),
        TimeElapsedColumn(),
        console=err_console,
        transient=True,
        disable=not err_console.is_terminal,  # no stray blank line in logs and pipes
    ) as bar:
        task = bar.add_task("Processing", total=1.0)

        def report(fraction: float, stage: str) -> None:
            bar.update(task, completed=fraction, description=stage)

        return process(rec, config, progress=report)


def print_warnings(result: Result, limit: int = 4) -> None:
    """Each distinct signal warning once on stderr, naming (some of) the signals it concerns."""
    for message, ids in result.warning_summary():
        which = ""
        if ids:
            shown = ", ".join(ids[:limit])
            more = f" and {len(ids) - limit} more" if len(ids) > limit else ""
            which = f" [{shown}{more}]"
        warn(f"{message}{which}")


#: Reader warnings the processing restates for every sensor they concern (a dead channel's
#: calibrated values are set to NaN, and that is said): not printed twice.
RESTATED_KINDS = frozenset({"dead_channel"})


def print_recording_warnings(rec: Recording) -> None:
    """The reader's quality warnings (a truncated card, gaps) on stderr, one ``warning:
    recording (KIND): …`` line each, before the analysis's own warnings (dead channels are
    the processing's to say: :data:`RESTATED_KINDS`)."""
    for w in rec.warnings:
        if w.kind not in RESTATED_KINDS:
            warn(f"recording ({w.kind}): {w.message}")


def warn(message: str) -> None:
    """``warning: MESSAGE`` on stderr (the word in yellow on a terminal), never wrapped."""
    err_console.print(
        f"[yellow]warning:[/yellow] {escape(message)}",
        highlight=False,
        soft_wrap=True,
        markup=True,
    )


def _config(config: Path | None, calibration: str | None, units: str | None) -> ProcessingConfig:
    from gaitscope.pipeline import ProcessingConfig

    cfg = ProcessingConfig.load(config) if config else ProcessingConfig()
    update: dict[str, object] = {}
    if calibration:
        update["calibration_set"] = calibration
    if units:
        update["units"] = _split(units)
    return cfg.model_copy(update=update) if update else cfg


@app.command()
def signals(
    file: Annotated[Path, typer.Argument(help="Recording.")],
    config: Annotated[
        Path | None, typer.Option("--config", "-c", help="Processing configuration.")
    ] = None,
    units: Annotated[str | None, typer.Option("--units", help="Comma-separated unit ids.")] = None,
    device: DeviceOption = None,
    recording: RecordingOption = 0,
    as_json: Annotated[bool, typer.Option("--json", help="Print one JSON object.")] = False,
) -> None:
    """List the signal catalogue: id, display name, group and unit."""
    rec = load(file, device, recording, quiet=as_json)
    result = run_with_progress(rec, _config(config, None, units), quiet=as_json)
    if as_json:
        print_json({"signals": result.catalogue()})
        return
    rows = [(s.id, s.name, s.group, s.unit) for s in result.signals.values()]
    print_table(("id", "name", "group", "unit"), rows)

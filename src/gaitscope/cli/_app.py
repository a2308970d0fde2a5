"""The typer application object and what every command shares: console, errors, progress."""

from __future__ import annotations

import contextlib
import json
import sys
import threading
from collections.abc import Iterator
from typing import Any

import typer
from rich.console import Console
from rich.progress import BarColumn, Progress, SpinnerColumn, TextColumn, TimeElapsedColumn

app = typer.Typer(
    name="gaitscope",
    help="GaitScope: read, calibrate, orient and analyse body-worn IMU gait recordings.",
    no_args_is_help=True,
    pretty_exceptions_enable=False,
    add_completion=False,
)
console = Console()
err_console = Console(stderr=True)

#: Seconds a read may take before a progress bar appears.
PROGRESS_DELAY_S = 1.0


def print_json(obj: Any) -> None:
    """Print exactly one JSON object on stdout."""
    sys.stdout.write(json.dumps(obj, indent=2, default=str) + "\n")


@contextlib.contextmanager
def delayed_progress(description: str, enabled: bool = True) -> Iterator[None]:
    """Show an indeterminate progress bar if the block runs longer than PROGRESS_DELAY_S
    (on a terminal only: in logs and pipes it would leave a blank line)."""
    if not enabled or not err_console.is_terminal:
        yield
        return
    progress = Progress(
        SpinnerColumn(),
        TextColumn("{task.description}"),
        BarColumn(),
        TimeElapsedColumn(),
        console=err_console,
        transient=True,
    )
    started = threading.Event()

    def start() -> None:
        progress.start()
        progress.add_task(description, total=None)
        started.set()

    timer = threading.Timer(PROGRESS_DELAY_S, start)
    timer.daemon = True
    timer.start()
    try:
        yield
    finally:
        timer.cancel()
        if started.is_set():
            progress.stop()


def format_value(value: Any) -> str:
    """Short text for a parameter value (floats to 6 significant digits, nested lists/dicts)."""
    if isinstance(value, float):
        return f"{value:.6g}"
    if isinstance(value, dict):
        return "{" + ", ".join(f"{k}: {format_value(v)}" for k, v in value.items()) + "}"
    if isinstance(value, list):
        return "[" + ", ".join(format_value(v) for v in value) + "]"
    return str(value)

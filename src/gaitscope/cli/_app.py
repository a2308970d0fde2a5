"""The typer application object and what every command shares: console, errors, progress.

Command modules import only typer, rich and the parameter declarations at their top; the
numerical packages (numba, SciPy, the orientation registry) load inside the command that
needs them, so ``gaitscope --help`` never pays for them (docs/architecture.md). What the
commands print from files and messages is escaped: brackets in it are not rich markup.
"""

from __future__ import annotations

import contextlib
import errno
import gc
import importlib
import json
import sys
import threading
from collections.abc import Iterable, Iterator, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import typer
from rich.console import Console
from rich.markup import escape
from rich.progress import BarColumn, Progress, SpinnerColumn, TextColumn, TimeElapsedColumn
from rich.table import Table
from rich.text import Text
from typer.core import TyperGroup

from gaitscope.exceptions import GaitScopeError

#: The module that registers each of the light commands and groups on :data:`app` when it
#: is imported, in the order ``gaitscope --help`` lists them (commands, then groups, as typer
#: does). A module is imported when its command runs (``gaitscope process`` loads none of
#: them) or when the commands are listed; each command's help is its own (its docstring).
COMMAND_MODULES = {
    "info": "gaitscope.cli._info",
    "convert": "gaitscope.cli._convert",
    "open": "gaitscope.cli._open",
    "algorithms": "gaitscope.cli._orient",
    "signals": "gaitscope.cli._process",
    "report": "gaitscope.cli._report",
    "simulate": "gaitscope.cli._simulate",
    "calibration": "gaitscope.cli._calibration_sets",
    "device": "gaitscope.cli._device",
    "devices": "gaitscope.cli._devices",
    "study": "gaitscope.cli._study",
}


@dataclass(frozen=True)
class LazyGroup:
    """A command (group) imported only when it is run (or its own ``--help`` is shown):
    ``module.attribute`` is a Typer holding it."""

    module: str
    attribute: str
    help: str


#: Commands whose options are generated from the numerical packages' declarations (the
#: calibration fits' and the gait registry's ParamSpecs import numba): ``gaitscope --help``
#: lists them from here.
LAZY_GROUPS = {
    "calibrate": LazyGroup(
        "gaitscope.cli._calibrate",
        "calibrate_app",
        "Calibrate one sensor of one unit from a calibration recording; writes the file.",
    ),
    "process": LazyGroup(
        "gaitscope.cli._process_command",
        "process_app",
        "Calibrate, orient and export: data (CSV/Parquet/HDF5/MAT) and figures (from a layout).",
    ),
    "gait": LazyGroup(
        "gaitscope.cli._gait",
        "gait_app",
        "Gait events, strides and parameters: the summary per side (and the stride table).",
    ),
}


class OneShot:
    """Whether the process ends when its command does: the console script says so
    (:func:`gaitscope.cli.main`, ``run(one_shot=True)``). Only then does a command change
    process-wide settings for its own speed — glibc's allocator (:mod:`gaitscope._heap`),
    NumPy's huge pages (:mod:`gaitscope._pages`), numba's LLVM-lock events
    (:mod:`gaitscope._numba_lock_events`): a server, a notebook or a test that calls
    :func:`gaitscope.cli.run` keeps its own."""

    active = False


class _Collection:
    """The cyclic garbage collector, paused while a command's modules load.

    Loading ``gaitscope process`` (numba, the orientation registry, its typer options) makes
    ≈ 0.3 million objects and no garbage, yet triggered ≈ 130 collections, one of them of
    every generation: 0.05-0.07 s of the serial start-up, for nothing freed. The console
    script (:func:`gaitscope.cli.main`) pauses the collector;
    :meth:`GaitScopeGroup.resolve_command` freezes what exists (``gc.freeze``: the modules,
    classes and options, alive until the process ends, are never scanned again) and resumes
    collecting once the command is loaded, before it runs (a server or a study collects its
    own garbage as usual). Collections during the command scan only what it makes.
    """

    paused = False

    @classmethod
    def pause(cls) -> None:
        if gc.isenabled():
            gc.disable()
            cls.paused = True

    @classmethod
    def resume(cls) -> None:
        if cls.paused:
            cls.paused = False
            gc.freeze()  # what loading made lives as long as the process: never scanned
            gc.enable()


def fail(message: str, code: int = 2) -> typer.Exit:
    """Print ``error: message`` (one line, nothing else) and return the Exit to raise.

    The message is printed as it is: brackets in it (``time [s]``) are not rich markup."""
    err_console.print(
        f"[bold red]error:[/bold red] {escape(message)}", highlight=False, markup=True
    )
    return typer.Exit(code)


class GaitScopeGroup(TyperGroup):
    """The root group: user errors become one message and exit 2, Ctrl-C exits 130, the
    commands of :data:`COMMAND_MODULES` are imported when run or listed, and the groups of
    :data:`LAZY_GROUPS` when run."""

    def __init__(self, **attrs: Any) -> None:
        super().__init__(**attrs)
        self._imported: set[str] = set()  # command modules whose commands are in the group

    def _register(self, modules: Iterable[str]) -> None:
        """Import command modules and add what they registered on :data:`app`."""
        pending = [m for m in modules if m not in self._imported]
        if not pending:
            return
        for module in pending:
            importlib.import_module(module)
        self._imported.update(pending)
        registered = typer.main.get_command(app)  # a group: the root has a callback
        assert isinstance(registered, TyperGroup)
        for name, command in registered.commands.items():
            self.commands.setdefault(name, command)

    def list_commands(self, ctx: Any) -> list[str]:
        self._register(COMMAND_MODULES.values())
        listed = [*COMMAND_MODULES, *LAZY_GROUPS]
        return [
            *(n for n in listed if n in self.commands or n in LAZY_GROUPS),
            *(n for n in super().list_commands(ctx) if n not in listed),
        ]

    def get_command(self, ctx: Any, cmd_name: str) -> Any:
        if cmd_name in COMMAND_MODULES and cmd_name not in self.commands:
            self._register([COMMAND_MODULES[cmd_name]])
        command = super().get_command(ctx, cmd_name)
        if command is None and cmd_name in LAZY_GROUPS:  # listed by --help: a stand-in
            return TyperGroup(name=cmd_name, help=LAZY_GROUPS[cmd_name].help)
        return command

    def resolve_command(self, ctx: Any, args: list[str]) -> Any:
        if args and not {args[0]} & {*self.commands, *COMMAND_MODULES, *LAZY_GROUPS}:
            # not a command: every command loaded, so the error suggests any of them
            self._register(COMMAND_MODULES.values())
        if args[:2] == ["report", "normative"] and not Path("normative").exists():
            # `gaitscope report FILE` is a command, so its `normative` group is routed here
            from gaitscope.cli._report_normative import normative_app

            return "report normative", typer.main.get_command(normative_app), args[2:]
        lazy = LAZY_GROUPS.get(args[0]) if args else None
        if lazy is not None and args[0] not in self.commands:
            group = getattr(importlib.import_module(lazy.module), lazy.attribute)
            self.add_command(typer.main.get_command(group), args[0])
        resolved = super().resolve_command(ctx, args)
        _Collection.resume()  # the command is loaded: it runs with the collector on
        return resolved

    def invoke(self, ctx: Any) -> Any:
        try:
            return super().invoke(ctx)
        except GaitScopeError as exc:
            raise fail(str(exc)) from exc
        except KeyboardInterrupt as exc:
            err_console.print("interrupted", highlight=False)
            raise typer.Exit(130) from exc
        except OSError as exc:
            # An output the system refused that no library check caught: still one message
            # naming the file. Broken pipes are click's; errors without a file are bugs.
            if exc.errno == errno.EPIPE or exc.filename is None:
                raise
            raise fail(f"{exc.filename}: {exc.strerror or exc}") from exc


app = typer.Typer(
    name="gaitscope",
    help="GaitScope: read, calibrate, orient and analyse body-worn IMU gait recordings.",
    cls=GaitScopeGroup,
    no_args_is_help=True,
    pretty_exceptions_enable=False,
    add_completion=False,
)
# Soft wrap: long messages (paths, warnings) are never broken into lines by rich, which in a
# pipe would cut them at 80 columns. No emoji codes: ``:smile:`` in a file name, a unit label
# or a message is printed as it is, not as 😄 (and rich's table of 3,600 emoji names, 4 ms of
# every command's start-up, is never loaded). No markup by default: a file name, a CSV header
# (``acc [m/s^2]``) or a message is printed as it is; a styled line passes ``markup=True`` and
# escapes every value it inserts (tests/cli/test_markup.py checks both).
console = Console(soft_wrap=True, emoji=False, markup=False)
err_console = Console(stderr=True, soft_wrap=True, emoji=False, markup=False)


def check_outputs(*targets: Path | None, inputs: Sequence[Path | str | None] = ()) -> None:
    """Refuse, before any work, outputs that cannot be written (a folder given as a file, a
    parent that is a file, a read-only folder, a name too long) or that are one of the
    command's ``inputs`` (even with ``--force``): one message naming it."""
    from gaitscope._io import check_output, refuse_overwriting_inputs

    for target in targets:
        if target is not None:
            check_output(target)
    refuse_overwriting_inputs(targets, inputs)


def print_table(
    headers: Sequence[str], rows: Sequence[Sequence[Any]], *, title: str | None = None
) -> None:
    """A rich table on a terminal; in a pipe or file, one tab-separated line per row (a
    ``# title`` line, then the header), never wrapped or cut, so ``cut -f1`` or a
    spreadsheet reads it. A cell of None is empty."""
    cells = [["" if c is None else str(c) for c in row] for row in rows]
    if console.is_terminal:
        table = Table(*headers, title=title, title_justify="left")
        for row in cells:
            table.add_row(*(Text(cell) for cell in row))  # text, not markup
        console.print(table)
        return
    lines = [] if title is None else [f"# {title}"]
    for row in (list(headers), *cells):
        lines.append("\t".join(" ".join(c.split()) for c in row))  # no tab or newline inside
    sys.stdout.write("".join(line + "\n" for line in lines))


#: Seconds a read may take before a progress bar appears.
PROGRESS_DELAY_S = 1.0


def print_json(obj: Any) -> None:
    """Print exactly one JSON object on stdout."""
    sys.stdout.write(json.dumps(obj, indent=2, default=str) + "\n")


def plain_column(text_format: str) -> TextColumn:
    """A progress bar's text column that prints its text as it is: a stage or file name such
    as ``walk [draft].sd`` is not rich markup."""
    return TextColumn(text_format, markup=False)


@contextlib.contextmanager
def delayed_progress(description: str, enabled: bool = True) -> Iterator[None]:
    """Show an indeterminate progress bar if the block runs longer than PROGRESS_DELAY_S
    (on a terminal only: in logs and pipes it would leave a blank line)."""
    if not enabled or not err_console.is_terminal:
        yield
        return
    progress = Progress(
        SpinnerColumn(),
        plain_column("{task.description}"),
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

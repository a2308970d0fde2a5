"""The ``gaitscope`` command line.

Every command lives in its own module and registers itself on :data:`app` when that module
is imported: when the command runs or the commands are listed
(:data:`~gaitscope.cli._app.COMMAND_MODULES`; the groups of
:data:`~gaitscope.cli._app.LAZY_GROUPS` when they are run). User errors
(:class:`~gaitscope.exceptions.GaitScopeError`, and files the system refuses to write) are
printed as one message and exit with status 2, Ctrl-C exits with 130; nothing the user did
wrong shows a traceback.
"""

from __future__ import annotations

import os
import sys
from typing import Annotated

import typer

from gaitscope._version import __version__

# One OpenBLAS thread, chosen before any command module imports NumPy.
from gaitscope.cli import _blas_threads  # noqa: F401
from gaitscope.cli._app import OneShot, _Collection, app


def _version(value: bool) -> None:
    if value:
        typer.echo(f"gaitscope {__version__}")
        raise typer.Exit()


@app.callback()
def _root(
    version: Annotated[
        bool, typer.Option("--version", callback=_version, is_eager=True, help="Show the version.")
    ] = False,
) -> None:
    """GaitScope: read, calibrate, orient and analyse body-worn IMU gait recordings."""


def run(argv: list[str] | None = None, *, one_shot: bool = False) -> int:
    """Run the CLI with ``argv`` and return the exit status (0 ok, 2 user error, 130 Ctrl-C).

    ``one_shot``: the process ends when the command does (the console script), so the
    command may tune process-wide settings for its speed (:class:`~gaitscope.cli._app.OneShot`);
    from then on for the rest of the process."""
    if one_shot:
        OneShot.active = True
    try:
        app(args=argv, prog_name="gaitscope")
    except SystemExit as exc:  # click's own handling: usage errors exit 2
        return exc.code if isinstance(exc.code, int) else (0 if exc.code is None else 1)
    finally:
        _Collection.resume()
    return 0


def main() -> None:
    """Console-script entry point.

    Ends the process without Python's teardown once the command is done and its output is
    flushed (as mypy does): freeing a one-hour recording's gigabyte of arrays object by
    object took 0.4 s, which the operating system does at no cost when the process ends.
    Every file the command writes is complete and closed (atomically renamed) by then.

    The garbage collector is paused while the command's modules load and what they made is
    then frozen (never scanned again): :class:`~gaitscope.cli._app._Collection`. Only here,
    in a process of its own: :func:`run` in a longer-lived process changes nothing.
    """
    _Collection.pause()  # until the command's modules are loaded (resolve_command)
    code = run(one_shot=True)
    try:
        sys.stdout.flush()
        sys.stderr.flush()
    except (BrokenPipeError, ValueError):  # output closed by the reader (e.g. `| head`)
        pass
    os._exit(code)


__all__ = ["app", "main", "run"]

"""``gaitscope study run`` and ``gaitscope study status``: a whole cohort in one command."""

from __future__ import annotations

import time
from pathlib import Path
from typing import TYPE_CHECKING, Annotated, Any

import typer
from rich.markup import escape
from rich.progress import (
    BarColumn,
    MofNCompleteColumn,
    Progress,
    ProgressColumn,
    TimeElapsedColumn,
    TimeRemainingColumn,
)
from rich.text import Text

from gaitscope.cli._app import app, console, err_console, plain_column, print_json, print_table
from gaitscope.exceptions import GaitScopeError

if TYPE_CHECKING:
    from rich.progress import Task as RichTask

study_app = typer.Typer(
    name="study",
    help="Studies: analyse a cohort's recordings (study.yaml) on this machine or on Dask.",
    no_args_is_help=True,
)
app.add_typer(study_app, name="study")

StudyFile = Annotated[Path, typer.Argument(help="The study file (study.yaml).")]
OutOption = Annotated[
    str | None,
    typer.Option("--out", "-o", help="Output folder or fsspec URL (default: the study's)."),
]


class HoursPerMinute(ProgressColumn):
    """Throughput: recording-hours analysed per minute of wall time."""

    def render(self, task: RichTask) -> Text:
        hours = float(task.fields.get("hours", 0.0))
        minutes = (task.elapsed or 0.0) / 60.0
        rate = hours / minutes if minutes > 0 else 0.0
        return Text(f"{rate:.2f} rec-h/min", style="progress.data.speed")


def _counts_line(counts: dict[str, int]) -> str:
    return ", ".join(f"{n} {status}" for status, n in counts.items())


@study_app.command("run")
def run_command(
    file: StudyFile,
    workers: Annotated[
        int | None,
        typer.Option("--workers", "-w", help="Worker processes of the local cluster "
                     "(default: the CPU count)."),
    ] = None,
    scheduler: Annotated[
        str | None,
        typer.Option("--scheduler", help="Address of an existing Dask scheduler "
                     "(tcp://host:8786) instead of a local cluster."),
    ] = None,
    out: OutOption = None,
    force: Annotated[
        bool, typer.Option("--force", help="Recompute every recording, up to date or not.")
    ] = False,
) -> None:  # fmt: skip
    """Analyse every stale or pending recording; exit 1 when some failed (see failures.csv)."""
    if workers is not None and scheduler is not None:
        raise GaitScopeError("--workers is for the local cluster; with --scheduler the "
                             "cluster's own workers run the study: give one of them")  # fmt: skip
    if workers is not None and workers < 1:
        raise GaitScopeError(f"--workers must be at least 1; got {workers}")
    if scheduler is not None and "://" not in scheduler and ":" not in scheduler:
        raise GaitScopeError(
            f"--scheduler {scheduler!r}: expected an address such as tcp://host:8786"
        )
    import contextlib

    from gaitscope.study import load_study, open_client

    stack = contextlib.ExitStack()
    # A scheduler given by address is reached before any work (a clear error within seconds).
    client = stack.enter_context(open_client(scheduler=scheduler)) if scheduler else None
    with stack:
        study = load_study(file)
        _run(study, out, workers, scheduler, force, client)


def _run(
    study: Any, out: str | None, workers: int | None, scheduler: str | None, force: bool,
    client: Any,
) -> None:  # fmt: skip
    from gaitscope.study import plan_study, run_study

    plan = plan_study(study, out)
    console.print(
        f"study [cyan]{escape(plan.study.name)}[/cyan]: {len(plan.recordings):d} recordings "
        f"({escape(_counts_line(plan.counts()))}); results in {escape(str(plan.out))}",
        highlight=False,
        soft_wrap=True,
        markup=True,
    )
    progress = Progress(
        plain_column("{task.description}"),
        BarColumn(),
        MofNCompleteColumn(),
        HoursPerMinute(),
        plain_column("ETA"),
        TimeRemainingColumn(),
        TimeElapsedColumn(),
        console=err_console,
        disable=not err_console.is_terminal,
    )
    state: dict[str, Any] = {"task": None, "failed": 0}

    def on_start(tasks: list[Any], dashboard: str | None) -> None:
        if not tasks:
            console.print("every recording is up to date (--force recomputes them)")
            return
        where = f"the Dask cluster at {scheduler}" if scheduler else "a local Dask cluster"
        console.print(
            f"analysing {len(tasks)} recording(s) on {where}", highlight=False, soft_wrap=True
        )
        if dashboard:
            console.print(f"Dask dashboard: {dashboard}", highlight=False, soft_wrap=True)
        progress.start()
        state["task"] = progress.add_task("Recordings", total=len(tasks), hours=0.0)

    def on_done(outcome: dict[str, Any]) -> None:
        if outcome.get("status") != "done":
            state["failed"] += 1
        task = state["task"]
        hours = (outcome.get("duration_s") or 0.0) / 3600.0
        fields = progress.tasks[task].fields if task is not None else {}
        progress.update(task, advance=1, hours=fields.get("hours", 0.0) + hours)

    started = time.perf_counter()
    try:
        report = run_study(
            plan, client=client, workers=workers, force=force,
            on_start=on_start, on_done=on_done,
        )  # fmt: skip
    finally:
        progress.stop()
    _print_report(report, time.perf_counter() - started)
    if report.failed:
        raise typer.Exit(1)


def _print_report(report: Any, seconds: float) -> None:
    hours = sum((o.get("duration_s") or 0.0) for o in report.outcomes) / 3600.0
    done = sum(o.get("status") == "done" for o in report.outcomes)
    if report.outcomes:
        rate = hours / (seconds / 60.0) if seconds > 0 else 0.0
        console.print(
            f"analysed {done} of {len(report.submitted)} recording(s) ({hours:.2f} recording-h) "
            f"in {seconds:.1f} s: {rate:.2f} recording-h/min",
            highlight=False,
            soft_wrap=True,
        )
    console.print(f"now: {_counts_line(report.plan.counts())}", highlight=False, soft_wrap=True)
    for name in report.results.get("written", []):
        console.print(f"wrote {report.plan.out}/{name}", highlight=False, soft_wrap=True)
    if report.failed:
        err_console.print(
            f"[yellow]{report.failed:d} recording(s) failed[/yellow]; the list and the errors "
            f"are in {escape(str(report.results['failures_file']))}",
            highlight=False,
            soft_wrap=True,
            markup=True,
        )


@study_app.command("status")
def status_command(
    file: StudyFile,
    out: OutOption = None,
    as_json: Annotated[bool, typer.Option("--json", help="Print one JSON object.")] = False,
    show_all: Annotated[
        bool, typer.Option("--list", help="List every recording with its status.")
    ] = False,
) -> None:
    """Done / stale / failed / pending counts of the study's recordings."""
    from gaitscope.study import load_study, plan_study

    plan = plan_study(load_study(file), out)
    counts = plan.counts()
    if as_json:
        print_json(
            {
                "study": str(plan.study.path),
                "out": plan.out,
                "counts": counts,
                "recordings": [
                    {
                        "recording": r.task.rid,
                        "path": r.task.path,
                        "status": r.status,
                        "error": (r.meta or {}).get("error", "") if r.status == "failed" else "",
                    }
                    for r in plan.recordings
                ],
                "planning_s": plan.seconds,
                "hashed": plan.hashed,
            }
        )
        return
    console.print(
        f"study [cyan]{escape(plan.study.name)}[/cyan]: {len(plan.recordings):d} recordings; "
        f"{escape(_counts_line(counts))} (results in {escape(str(plan.out))})",
        highlight=False,
        soft_wrap=True,
        markup=True,
    )
    if show_all:
        rows = [
            (r.task.rid, r.status, r.task.path,
             (r.meta or {}).get("error", "") if r.status == "failed" else "")
            for r in plan.recordings
        ]  # fmt: skip
        print_table(("recording", "status", "path", "error"), rows)

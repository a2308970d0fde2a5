"""The download progress bar of ``gaitscope device download`` (on a terminal only)."""

from __future__ import annotations

import contextlib
from collections.abc import Iterator
from typing import TYPE_CHECKING

from rich.progress import (
    BarColumn,
    DownloadColumn,
    Progress,
    TaskID,
    TimeRemainingColumn,
    TransferSpeedColumn,
)

from gaitscope.cli._app import err_console, plain_column

if TYPE_CHECKING:
    from gaitscope.device import DownloadProgress, ProgressCallback


@contextlib.contextmanager
def download_progress() -> Iterator[ProgressCallback | None]:
    """A callback drawing one bar per recording (blocks, bytes, speed, time left), or None
    when stderr is not a terminal (logs and pipes get the summary lines only)."""
    if not err_console.is_terminal:
        yield None
        return
    bar = Progress(
        plain_column("{task.description:<28}"),
        BarColumn(),
        plain_column("{task.fields[blocks]}"),
        DownloadColumn(binary_units=False),
        TransferSpeedColumn(),
        TimeRemainingColumn(),
        console=err_console,
    )
    tasks: dict[int, TaskID] = {}

    def update(p: DownloadProgress) -> None:
        if p.recording not in tasks:
            tasks[p.recording] = bar.add_task(p.name, total=p.bytes_total, blocks="")
        label = {"download": p.name, "verify": f"{p.name}: verifying", "done": f"{p.name}: done"}
        bar.update(
            tasks[p.recording],
            completed=p.bytes_done,
            description=label[p.phase],
            blocks=f"{p.blocks_done}/{p.blocks_total} blocks",
        )

    with bar:
        yield update

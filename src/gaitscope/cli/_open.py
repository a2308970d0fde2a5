"""``gaitscope open``: the web app, served locally, opened in the browser."""

from __future__ import annotations

import threading
import webbrowser
from pathlib import Path
from typing import Annotated

import typer
from rich.markup import escape

from gaitscope.cli._app import app, console, err_console

#: Accepted values of --upload-limit, in MB: 1 kB to 1 TB.
UPLOAD_LIMIT_MB = (0.001, 1e6)


@app.command("open")
def open_app(
    file: Annotated[
        Path | None, typer.Argument(help="A recording or a workspace (.gaitscope.json) to open.")
    ] = None,
    port: Annotated[
        int, typer.Option("--port", "-p", min=0, max=65535, help="TCP port (0: a free one).")
    ] = 0,
    no_browser: Annotated[
        bool, typer.Option("--no-browser", help="Print the URL but do not open a browser.")
    ] = False,
    data_root: Annotated[
        list[Path] | None,
        typer.Option(
            "--data-root",
            help="Folder the file browser may read (repeatable; default: the file's folder, "
            "else the current folder).",
        ),
    ] = None,
    host: Annotated[
        str,
        typer.Option(
            "--host", help="Address to listen on; anything but 127.0.0.1 requires a token."
        ),
    ] = "127.0.0.1",
    workspace_dir: Annotated[
        Path | None, typer.Option("--workspace-dir", help="Where workspaces and uploads go.")
    ] = None,
    calibration_dir: Annotated[
        Path | None, typer.Option("--calibration-dir", help="Extra folder of calibration sets.")
    ] = None,
    device_file: Annotated[
        list[Path] | None, typer.Option("--device-file", help="Extra device description (YAML).")
    ] = None,
    upload_limit_mb: Annotated[
        float, typer.Option("--upload-limit", help="Largest accepted upload, in MB.")
    ] = 512,
    memory_budget_mb: Annotated[
        float | None,
        typer.Option(
            "--memory-budget",
            help="MB the loaded recordings and results may take (default: a quarter of the "
            "RAM); beyond it the oldest are closed.",
        ),
    ] = None,
) -> None:
    """Start the GaitScope web app on this computer and open it in the browser (Ctrl-C stops)."""
    from gaitscope.exceptions import GaitScopeError
    from gaitscope.server import Settings, create_app, new_token
    from gaitscope.server._serve import bind, serve_forever, url_of
    from gaitscope.server.config import LOOPBACK_HOSTS

    if file is not None and not file.exists():
        raise GaitScopeError(f"{file}: no such file")
    roots = list(data_root or [])
    if not roots:
        roots = [file.resolve().parent if file is not None else Path.cwd()]
    for r in roots:
        if not r.is_dir():
            raise GaitScopeError(f"--data-root {r}: not a folder")
    if not UPLOAD_LIMIT_MB[0] <= upload_limit_mb <= UPLOAD_LIMIT_MB[1]:  # also refuses nan
        low, high = UPLOAD_LIMIT_MB
        raise GaitScopeError(
            f"--upload-limit must be a number of MB from {low:g} to {high:.0f}; "
            f"got {upload_limit_mb:g}"
        )
    if memory_budget_mb is not None and not 1 <= memory_budget_mb < 1e9:
        raise GaitScopeError("--memory-budget must be a number of MB, at least 1")
    token = None
    if host not in LOOPBACK_HOSTS:
        token = new_token()
        err_console.print(
            f"[bold yellow]warning:[/bold yellow] serving on {escape(host)}: anyone who can reach "
            "this address and has the URL with its token can read your data folders. Use it only "
            "on a trusted network.",
            highlight=False,
            markup=True,
        )
    extra = {"workspace_dir": workspace_dir} if workspace_dir is not None else {}
    settings = Settings(
        data_roots=roots,
        calibration_dir=calibration_dir,
        device_files=list(device_file or []),
        upload_limit_bytes=int(upload_limit_mb * 1e6),
        memory_budget_bytes=None if memory_budget_mb is None else int(memory_budget_mb * 1e6),
        host=host,
        port=port,
        token=token,
        initial_path=file,
        **extra,
    )
    application = create_app(settings)
    sock = bind(host, port)
    url = url_of(settings, sock)
    console.print(
        f"GaitScope is running at [bold]{escape(url)}[/bold] (Ctrl-C to stop)",
        highlight=False,
        markup=True,
    )
    if not no_browser:
        threading.Timer(0.5, lambda: webbrowser.open(url)).start()
    try:
        serve_forever(application, sock)
    except KeyboardInterrupt:  # uvicorn stops on Ctrl-C, then re-raises it: the usual way out
        console.print("GaitScope stopped")
    finally:
        sock.close()

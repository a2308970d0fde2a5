"""``gaitscope process``: calibrate, orient and export a recording.

Its options include every orientation algorithm's parameters (``--kf.alpha``), generated from
the registry's ParamSpecs, whose modules import numba: the command is in
:data:`~gaitscope.cli._app.LAZY_GROUPS` and this module loads only when it runs.
"""

from __future__ import annotations

import importlib
import threading
from pathlib import Path
from typing import TYPE_CHECKING, Annotated, Any

import typer

from gaitscope._heap import keep_freed_memory
from gaitscope._numba_lock_events import drop_llvm_lock_events
from gaitscope._pages import use_small_pages
from gaitscope.cli._app import OneShot, check_outputs, console
from gaitscope.cli._info import CsvMetadataOption, DeviceOption, RecordingOption, load
from gaitscope.cli._param_options import with_namespaced_param_options
from gaitscope.cli._process import (
    _config,
    _split,
    print_recording_warnings,
    print_warnings,
    run_with_progress,
)
from gaitscope.exceptions import GaitScopeError
from gaitscope.orientation import list_algorithms

if TYPE_CHECKING:
    from gaitscope.layout import Layout

#: The command, on its own Typer (imported by the root group when ``gaitscope process`` runs).
process_app = typer.Typer()

#: Libraries the data writers import, loaded in the background when the format is known
#: (Parquet: pyarrow's writer engine, ``ENGINE_MODULE`` of
#: :mod:`gaitscope.exports._parquet_writer`, not imported here: ``process --help`` loads no
#: writer).
_WRITER_MODULES = {"parquet": "pyarrow._parquet", "h5": "h5py", "mat": "scipy.io"}


def _orientation_options() -> dict[str, Any]:
    """Every orientation algorithm's parameters as ``--algorithm.parameter`` options, one help
    panel per algorithm (``--kf.alpha 500``: on every unit that runs the KF)."""
    algorithms = [a for a in list_algorithms() if a.params]
    return {
        "groups": {a.name: a.params for a in algorithms},
        "titles": {a.name: f"Orientation: {a.label} ({a.name})" for a in algorithms},
    }


def _import_in_background(module: str) -> None:
    """Import the writer's library while the recording is read and processed: those run
    mostly in numba kernels that release the GIL (a third of a second for pyarrow). Started
    once the command's own modules are imported (the readers' too): beside those imports it
    took turns with them for the GIL and the import lock, and overlapped nothing."""
    importlib.import_module("gaitscope.readers")
    threading.Thread(target=importlib.import_module, args=(module,), daemon=True).start()


def _tell(text: str) -> None:
    """One line on stdout as it is: no markup, and no highlighting (rich's highlighter
    compiles its patterns on first use, 0.02 s of every run)."""
    console.print(text, highlight=False)


def _load_layout(path: Path) -> Layout:
    from gaitscope.layout import Layout

    return Layout.load(path)


@process_app.command("process")
@with_namespaced_param_options(**_orientation_options())
def process_command(
    file: Annotated[Path, typer.Argument(help="Recording to process.")],
    config: Annotated[
        Path | None, typer.Option("--config", "-c", help="Processing configuration (YAML/JSON).")
    ] = None,
    calibration: Annotated[
        str | None, typer.Option("--calibration", help="Calibration set id or folder.")
    ] = None,
    units: Annotated[
        str | None, typer.Option("--units", help="Comma-separated unit ids (default: all).")
    ] = None,
    signals: Annotated[
        str | None,
        typer.Option("--signals", help="Comma-separated signal ids to export (default: all)."),
    ] = None,
    out: Annotated[
        Path | None, typer.Option("--out", "-o", help="Data output: .csv, .parquet, .h5 or .mat.")
    ] = None,
    precision: Annotated[
        str | None,
        typer.Option(
            "--precision",
            help="Storage of floating-point signals: float32 or float64 "
            "(default: float32 in Parquet and HDF5, float64 in CSV and MAT).",
        ),
    ] = None,
    csv_metadata: CsvMetadataOption = "sidecar",
    csv_headers: Annotated[
        str,
        typer.Option(
            "--csv-headers",
            help="CSV: column headers are display names (names) or signal ids (ids), with units.",
        ),
    ] = "names",
    layout: Annotated[Path | None, typer.Option("--layout", help="Figure layout JSON.")] = None,
    figures: Annotated[
        Path | None,
        typer.Option("--figures", help="Folder (or .pdf file) for the rendered figures."),
    ] = None,
    fmt: Annotated[
        str, typer.Option("--format", help="Figure format: png, svg, pdf, eps, tiff or jpg.")
    ] = "png",
    dpi: Annotated[float, typer.Option("--dpi", help="Figure resolution.")] = 150,
    workspace: Annotated[
        Path | None, typer.Option("--workspace", help="Also save a workspace JSON.")
    ] = None,
    device: DeviceOption = None,
    recording: RecordingOption = 0,
    force: Annotated[bool, typer.Option("--force", help="Overwrite existing outputs.")] = False,
    *,
    params: dict[str, dict[str, Any]],
) -> None:  # fmt: skip
    """Calibrate, orient and export: data (CSV/Parquet/HDF5/MAT) and figures (from a layout);
    ``--ALGORITHM.PARAMETER`` sets an orientation parameter on every unit that runs it."""
    if OneShot.active:  # the process ends with the command: its settings may be tuned
        # One recording's arrays, touched once before the process ends: ordinary pages, not
        # NumPy's huge pages (their compaction and zeroing on first touch cost 0.3-0.5 s).
        use_small_pages()
        # Freed arrays' memory reused by the next ones, on any thread (before the read's
        # threads start): not unmapped and faulted in again, 45,000 page faults of an hour.
        keep_freed_memory()
        # Its ≈ 24 cached kernels load with ≈ 4,400 calls into LLVM: without numba's lock
        # events around each (compile timers nobody reads here), 0.03-0.05 s of CPU less.
        drop_llvm_lock_events()
    # The figures' renderer, the layout and the workspace load only when asked for: a data
    # export does not pay for their imports.
    from gaitscope.exports import (
        WriteOptions,
        csv_sidecar,
        data_format,
        figure_format,
        refuse_existing,
        storage_precision,
        write_table,
    )

    data_fmt = data_format(out) if out else None
    WriteOptions(csv_metadata=csv_metadata, csv_headers=csv_headers)  # checked before reading
    if data_fmt is not None:
        precision = storage_precision(data_fmt, precision)
    fig_fmt = figure_format(fmt)
    if figures is not None and layout is None:
        raise GaitScopeError("--figures needs --layout (the figure layout JSON)")
    # A folder of figures is checked through a file in it (render_layout names them).
    figure_file = figures if figures is None or figures.suffix else figures / f"figure.{fig_fmt}"
    inputs = (file, config, layout, device)  # never overwritten, even with --force
    check_outputs(out, figure_file, workspace, inputs=inputs)
    if out is not None and data_fmt is not None:
        sidecar = refuse_existing(out, data_fmt, csv_metadata, force)  # before any work
        check_outputs(sidecar, inputs=inputs)
    the_layout = _load_layout(layout) if layout else None
    cfg = _config(config, calibration, units)  # imports the pipeline
    if data_fmt in _WRITER_MODULES:
        _import_in_background(_WRITER_MODULES[data_fmt])
    rec = load(file, device, recording)
    cfg = cfg.with_algorithm_params(params, rec.device, rec.units)
    result = run_with_progress(rec, cfg)
    ids = _split(signals)
    if ids:
        result.select(ids)  # unknown ids are an error even before anything is written
    print_recording_warnings(rec)  # an error above is the one message printed
    print_warnings(result)
    if the_layout is not None:
        the_layout.check_signals(result.signals)
    if out is not None:
        table = result.table(ids)
        names = result.lab_names(ids) if data_fmt == "mat" else None
        write_table(
            out, table, data_fmt, mat_names=names, overwrite=force, precision=precision,
            csv_metadata=csv_metadata, csv_headers=csv_headers,
        )  # fmt: skip
        _tell(f"wrote {out} ({len(table.columns)} signals x {rec.n_samples} samples)")
        if data_fmt == "csv" and csv_metadata == "sidecar":
            sidecar = csv_sidecar(out)
            _tell(f"wrote {sidecar} (metadata and column descriptions)")
    if the_layout is not None and figures is not None:
        from gaitscope.exports import render_layout

        def lookup(sid: str) -> tuple[Any, Any, str, str]:
            s = result.signal(sid)
            return s.time, s.values, s.name, s.unit

        written = render_layout(
            the_layout, lookup, figures, fig_fmt, dpi=dpi, title=file.name, overwrite=force
        )
        for w in written:
            _tell(f"wrote {w}")
    if workspace is not None:
        from gaitscope.layout import Layout
        from gaitscope.workspace import Workspace

        ws = Workspace.create(rec, result.plan.to_config(), the_layout or Layout.default())
        ws.save(workspace, overwrite=force)
        _tell(f"wrote {workspace}")
    if out is None and figures is None and workspace is None:
        _tell(f"processed {len(result.plan.units)} unit(s): {len(result.signals)} signals")

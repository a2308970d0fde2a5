"""``gaitscope convert``: raw data with units and metadata to CSV, Parquet, HDF5 or MAT."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from gaitscope.cli._app import app, check_outputs, console
from gaitscope.cli._info import DeviceOption, RecordingOption, load


@app.command()
def convert(
    file: Annotated[Path, typer.Argument(help="Recording to convert.")],
    out: Annotated[Path, typer.Option("--out", "-o", help="Output: .csv, .parquet, .h5 or .mat.")],
    device: DeviceOption = None,
    recording: RecordingOption = 0,
    force: Annotated[bool, typer.Option("--force", help="Overwrite an existing output.")] = False,
) -> None:
    """Write the raw data of every unit and sensor, with units and metadata."""
    from gaitscope.exports import data_format, raw_table, write_table

    fmt = data_format(out)
    check_outputs(out, inputs=(file, device))
    rec = load(file, device, recording)
    table = raw_table(rec)
    write_table(out, table, fmt, overwrite=force)
    console.print(
        f"wrote {out} ({fmt}, {len(table.columns)} signals x {rec.n_samples} samples)",
    )

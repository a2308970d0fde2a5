"""``gaitscope gait``: gait analysis of a recording (summary per side, stride table).

Its options come from the gait registry's ParamSpecs, whose modules import numba: the command
is in :data:`~gaitscope.cli._app.LAZY_GROUPS` and this module loads only when it runs.
"""

from __future__ import annotations

from pathlib import Path
from typing import Annotated, Any

import numpy as np
import typer

from gaitscope.cli._app import check_outputs, console, print_json, print_table
from gaitscope.cli._info import CsvMetadataOption, DeviceOption, RecordingOption, load
from gaitscope.cli._param_options import with_namespaced_param_options
from gaitscope.cli._process import _config as processing_config
from gaitscope.cli._process import print_recording_warnings, run_with_progress, warn
from gaitscope.gait import (
    MISSING,
    GaitConfig,
    GaitResult,
    analyse,
    gait_config,
    list_algorithms,
    mean_sd_text,
    number_text,
    signed_text,
    summary_lines,
    value_text,
    write_strides,
)

#: The command, on its own Typer (imported by the root group when ``gaitscope gait`` runs).
gait_app = typer.Typer()


def _print_summary(result: GaitResult) -> None:
    # every number as gait._display writes it (the report and the app write the same)
    rows = []
    for line in (line for line in summary_lines(result.summary) if line.measured):
        cells = [
            mean_sd_text(s.mean, s.sd, line.decimals) if s is not None and s.n else MISSING
            for s in (line.left, line.right, line.both)
        ]
        cv = line.both.cv_pct if line.both is not None else None
        si = signed_text(line.symmetry_index_pct, line.percent_decimals)
        rows.append([line.label, line.unit, *cells, number_text(cv, line.percent_decimals), si])
    if not rows:
        console.print(_no_rows_line(result), highlight=False)
    overall = "; ".join(
        f"{r['label']} {value_text(r['value'], r['decimals'], r['unit'])}"
        for r in result.overall.rows()
        if r["value"] is not None
    )
    if rows:
        print_table(["parameter", "unit", "left", "right", "both", "CV %", "SI %"], rows)
        console.print(
            "Mean ± SD over the measured straight-walking strides; CV of both sides; SI: "
            f"symmetry index 100·(R − L)/(0.5·(|R| + |L|)); {MISSING}: not measured, or a mean "
            "within one SD of zero (CV and SI mean nothing there), or not defined (an angle "
            "wrapped to ±180°, the arm-leg phase: its circular mean ± SD; no SI for two "
            "insoles' raw counts); parameters no stride measured are not listed.",
            highlight=False,
        )
    console.print(overall, highlight=False)
    for side, source in result.sources.items():
        console.print(f"{side}: events from {source}", highlight=False)
    for text in _episode_lines(result):
        console.print(text, highlight=False)


def _no_rows_line(result: GaitResult) -> str:
    """Why the summary has no row: no stride measured, or every measured stride turning
    (the statistics are of straight walking)."""
    st = result.strides
    measured = ~np.asarray(st["excluded"], dtype=bool) if len(st) else np.zeros(0, dtype=bool)
    turning = np.asarray(st["turning"], dtype=bool) if len(st) else measured
    if measured.any() and not (measured & ~turning).any():
        n = int(measured.sum())
        return (f"No straight-walking stride: all {n} measured strides are turning (the "
                "statistics are of straight walking; the stride table lists them).")  # fmt: skip
    return "No stride parameter measured."


def _episode_lines(result: GaitResult) -> list[str]:
    """One line per kind of episode (freezing of gait): how many, their total and longest
    duration and when the longest started."""
    table = result.episodes

    def seconds(value: float, column: str) -> str:
        return value_text(value, table.decimals_of(column) or 0, "s")

    lines = []
    for kind in dict.fromkeys(str(k) for k in table["kind"]):
        rows = [r for r in table.rows() if r["kind"] == kind]
        longest = max(rows, key=lambda r: float(r["duration_s"]))
        total = sum(float(r["duration_s"]) for r in rows)
        name = "freezing-of-gait" if kind == "freezing" else kind
        lines.append(
            f"{len(rows)} {name} episode{'s' if len(rows) != 1 else ''}, "
            f"{seconds(total, 'duration_s')} in all (longest "
            f"{seconds(longest['duration_s'], 'duration_s')} from "
            f"{seconds(longest['start_s'], 'start_s')}; --json lists them)"
        )
    return lines


def _algorithm_options() -> dict[str, Any]:
    """Every gait algorithm's parameters as ``--algorithm.parameter`` options, one help panel
    per algorithm (names repeat across algorithms: ``swing_filter_hz`` of shank and foot)."""
    algorithms = [a for a in list_algorithms() if a.params]
    return {
        "groups": {a.name: a.params for a in algorithms},
        "titles": {a.name: f"{a.label} ({a.name})" for a in algorithms},
    }


@gait_app.command("gait")
@with_namespaced_param_options(**_algorithm_options())
def gait_command(
    file: Annotated[Path, typer.Argument(help="Recording to analyse.")],
    config: Annotated[
        Path | None,
        typer.Option("--config", "-c", help="Gait configuration (YAML/JSON; a 'gait' section "
                     "of a processing configuration also works)."),
    ] = None,
    processing: Annotated[
        Path | None,
        typer.Option("--processing", help="Processing configuration (YAML/JSON); its 'gait' "
                     "section is used unless --config is given."),
    ] = None,
    calibration: Annotated[
        str | None, typer.Option("--calibration", help="Calibration set id or folder.")
    ] = None,
    out: Annotated[
        Path | None,
        typer.Option("--out", "-o", help="Stride table: .csv, .parquet, .h5 or .mat."),
    ] = None,
    as_json: Annotated[bool, typer.Option("--json", help="Print one JSON object.")] = False,
    csv_metadata: CsvMetadataOption = "sidecar",
    device: DeviceOption = None,
    recording: RecordingOption = 0,
    force: Annotated[bool, typer.Option("--force", help="Overwrite an existing --out.")] = False,
    *,
    params: dict[str, dict[str, Any]],
) -> None:  # fmt: skip
    """Gait events, strides and parameters: the summary per side (and the stride table)."""
    from gaitscope.exports import WriteOptions, data_format, recording_metadata, refuse_existing

    WriteOptions(csv_metadata=csv_metadata)  # checked before reading
    sidecar = None
    inputs = (file, config, processing, device)  # never overwritten, even with --force
    check_outputs(out, inputs=inputs)  # a folder, a name too long: before asking if it exists
    # the format from the suffix, or one message naming the expected ones
    if out is not None:
        sidecar = refuse_existing(out, data_format(out), csv_metadata, force)
        check_outputs(sidecar, inputs=inputs)
    proc = processing_config(processing, calibration, None)
    where = str(processing) if processing else "processing configuration"  # named in errors
    cfg = GaitConfig.load(config) if config else gait_config(proc, where=where)
    cfg = cfg.with_params(params)
    rec = load(file, device, recording, quiet=as_json)
    result = analyse(run_with_progress(rec, proc, as_json), cfg)
    if out is not None:
        if len(result.strides) == 0:
            warn(
                f"no stride was found, so {out} holds the stride table's header only (bouts of "
                "steps whose sides are unknown have no strides; --json gives their values)"
            )
        elif not (~np.asarray(result.strides["excluded"], dtype=bool)).any():
            warn(
                f"no stride was measured, so {out} holds only strides left out, each with its "
                "reason"
            )
        write_strides(
            out, result, metadata=recording_metadata(rec), overwrite=force,
            csv_metadata=csv_metadata,
        )  # fmt: skip
    if as_json:
        recording_warnings = [w.to_dict() for w in rec.warnings]
        print_json(
            result.to_json(strides=False)
            | {"file": str(file), "recording_warnings": recording_warnings}
        )
    else:
        _print_summary(result)
        if out is not None:
            console.print(f"wrote {out} ({len(result.strides)} strides)")
        if sidecar is not None:
            console.print(f"wrote {sidecar} (metadata and column descriptions)")
    print_recording_warnings(rec)
    for warning in result.warnings:
        warn(str(warning))

"""``gaitscope simulate``: write a synthetic recording in a device's native format, with truth."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer
from rich.markup import escape

from gaitscope.cli._app import app, check_outputs, console, delayed_progress
from gaitscope.cli._param_options import param_options
from gaitscope.cli._process import warn
from gaitscope.exceptions import ParameterError
from gaitscope.simulate import SIMULATION_PARAMS

_PARAM_NAMES = ", ".join(s.name for s in SIMULATION_PARAMS)
_SET_HELP = (
    "A simulation parameter as NAME=VALUE (repeatable), validated against its declaration; "
    "the options of the Simulation panel take precedence. See docs/simulator.md."
)
#: The short names these options always had.
_ALIASES = {
    "duration_s": ("--duration",),
    "cadence_spm": ("--cadence",),
    "speed_m_s": ("--speed",),
    "walkway_m": ("--walkway",),
}
#: ``--duration`` is always given (its default), so it overrides a preset's, as it always did.
_DURATION = next(s for s in SIMULATION_PARAMS if s.name == "duration_s")


def _parse_sets(items: list[str]) -> dict[str, str]:
    out: dict[str, str] = {}
    for item in items:
        name, sep, value = item.partition("=")
        if not sep or not name.strip():
            raise ParameterError(
                f"--set {item!r}: expected NAME=VALUE (parameters: {_PARAM_NAMES})"
            )
        out[name.strip()] = value.strip()
    return out


@app.command("simulate")
@param_options({"simulation": SIMULATION_PARAMS}, panel="Simulation", aliases=_ALIASES)
def simulate_command(
    out: Annotated[
        Path, typer.Option("--out", "-o", help="File to write (.mat, .img/.sd/.bin, .csv).")
    ],
    device: Annotated[
        str, typer.Option("--device", "-d", help="gaitwatch, ecnsole or a device YAML file.")
    ] = "gaitwatch",
    fmt: Annotated[
        str | None,
        typer.Option("--format", "-f", help="mat, mat73, sd or csv (default: from the extension)."),
    ] = None,
    seed: Annotated[int, typer.Option("--seed", help="Seed of every random draw.")] = 0,
    with_calibration: Annotated[
        bool,
        typer.Option(
            "--with-calibration",
            help="Start with calibration maneuvers (static poses, known turns, random rotations).",
        ),
    ] = False,
    randomize_calibration: Annotated[
        bool,
        typer.Option(
            "--randomize-calibration",
            help="Draw lab-like calibration parameters instead of the device's default set.",
        ),
    ] = False,
    sets: Annotated[list[str] | None, typer.Option("--set", help=_SET_HELP)] = None,
    no_truth: Annotated[
        bool, typer.Option("--no-truth", help="Do not write the .truth.npz/.truth.json files.")
    ] = False,
    force: Annotated[bool, typer.Option("--force", help="Overwrite existing files.")] = False,
    params: dict[str, dict[str, object]] | None = None,
) -> None:
    """Simulate a recording (walking with turns, optional calibration part) with ground truth."""
    given: dict[str, object] = {**_parse_sets(sets or []), **(params or {}).get("simulation", {})}
    given.setdefault("duration_s", _DURATION.default)
    duration = _DURATION.check(given["duration_s"], owner="simulate")
    from gaitscope.devices import load_device

    spec = load_device(device)
    from gaitscope.simulate import format_for, simulate

    file_format = format_for(out, spec, fmt)
    targets = (
        [out] if no_truth else [out, out.with_suffix(".truth.npz"), out.with_suffix(".truth.json")]
    )
    check_outputs(*targets)
    if not force:
        existing = [str(p) for p in targets if p.exists()]
        if existing:
            raise ParameterError(
                f"{', '.join(existing)}: already exists; pass --force to overwrite"
            )
    with delayed_progress(f"Simulating {duration:g} s of {spec.name}"):
        sim = simulate(
            spec,
            seed=seed,
            with_calibration=with_calibration,
            randomize_calibration=randomize_calibration,
            **given,  # type: ignore[arg-type]
        )
        written = sim.write(out, file_format, truth=not no_truth)
    truth = sim.truth
    n_strides = sum(len(s) for s in truth.strides.values())
    console.print(
        f"simulated [cyan]{escape(spec.name)}[/cyan]: {sim.n_samples:d} samples at {sim.fs:g} Hz "
        f"({sim.n_samples / sim.fs:.1f} s), {n_strides:d} strides, "
        f"{len(truth.mag_spikes):d} magnetometer spike(s), seed {seed:d}"
        + (", with a calibration part" if with_calibration else ""),
        markup=True,
    )
    unplaced = truth.unplaced_stops()
    if unplaced is not None:
        warn(unplaced)
    for path in written:
        console.print(f"wrote {path}")

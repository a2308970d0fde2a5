"""``gaitscope report normative build``: a normative set from healthy people's recordings."""

from __future__ import annotations

import shlex
import sys
from pathlib import Path
from typing import Annotated

import typer

from gaitscope.cli._app import check_outputs, console
from gaitscope.cli._info import DeviceOption
from gaitscope.cli._process import _config as processing_config
from gaitscope.cli._report import CalibrationOption, GaitConfigOption, ProcessingOption
from gaitscope.exceptions import GaitScopeError

normative_app = typer.Typer(
    name="normative",
    help="Normative sets for the report: build one from healthy recordings.",
    no_args_is_help=True,
)


@normative_app.callback()
def _normative() -> None:
    """Normative sets for the report: build one from healthy recordings."""


def _range(text: str | None, option: str) -> tuple[float | None, float | None]:
    """``65:`` / ``:80`` / ``65:80`` → (65, None) / (None, 80) / (65, 80)."""
    if text is None:
        return (None, None)
    lo, sep, hi = text.partition(":")
    try:
        if not sep:
            raise ValueError
        return (float(lo) if lo.strip() else None, float(hi) if hi.strip() else None)
    except ValueError:
        raise GaitScopeError(
            f"{option}: expected LOW:HIGH (either may be empty), got {text!r}"
        ) from None


def _command_lines(argv: list[str]) -> str:
    """The command that built the file, one option per line (shell continuation lines)."""
    if argv[:3] != ["report", "normative", "build"]:
        return "."
    lines = ["gaitscope report normative build"]
    for arg in argv[3:]:
        if arg.startswith("-") or len(lines) == 1 or not lines[-1].lstrip().startswith("-"):
            lines.append(shlex.quote(arg))
        else:
            lines[-1] += " " + shlex.quote(arg)
    return ":\n" + " \\\n".join(f"  {line}" for line in lines)


@normative_app.command("build")
def build_command(
    recordings: Annotated[
        list[Path], typer.Argument(help="Healthy recordings, one per subject.")
    ],
    out: Annotated[Path, typer.Option("--out", "-o", help="The normative file (.yaml).")],
    source: Annotated[
        str, typer.Option("--source", help="Citation of the data (who, what, licence).")
    ],
    name: Annotated[str, typer.Option("--name", help="Name of the set.")] = "Lab norms",
    source_key: Annotated[str, typer.Option("--source-key", help="Key of the source.")] = "lab",
    description: Annotated[str, typer.Option("--description", help="What the set is.")] = "",
    age: Annotated[
        str | None, typer.Option("--age", help="Age stratum in years, LOW:HIGH (65: for ≥ 65).")
    ] = None,
    sex: Annotated[str, typer.Option("--sex", help="Sex stratum: any, female, male.")] = "any",
    speed: Annotated[
        str | None, typer.Option("--speed", help="Measured gait speed stratum, m/s, LOW:HIGH.")
    ] = None,
    sd_multiple: Annotated[
        float, typer.Option("--sd-multiple", help="k of the parameter bands mean ± k·SD.")
    ] = 2.0,
    curve_sd_multiple: Annotated[
        float, typer.Option("--curve-sd-multiple", help="k of the curve bands mean ± k·SD.")
    ] = 1.0,
    config: GaitConfigOption = None,
    processing: ProcessingOption = None,
    calibration: CalibrationOption = None,
    device: DeviceOption = None,
    force: Annotated[bool, typer.Option("--force", help="Overwrite an existing file.")] = False,
) -> None:  # fmt: skip
    """Cycle-curve and parameter bands (between-subject mean ± k·SD) from healthy recordings,
    one per subject, with n, the stratum given here and the source written into the file."""
    from gaitscope._io import write_text_atomic
    from gaitscope.cli._report import _analyse
    from gaitscope.gait import GaitConfig
    from gaitscope.report import Subject, build_normative, normative_yaml

    if out.suffix.lower() not in (".yaml", ".yml"):
        raise GaitScopeError(f"{out}: a normative file is .yaml or .yml")
    check_outputs(out, inputs=(*recordings, config, processing, device))
    if out.exists() and not force:
        raise GaitScopeError(f"{out} exists; pass --force to overwrite it")
    if sex not in ("any", "female", "male"):
        raise GaitScopeError(f"--sex: expected any, female or male, got {sex!r}")
    age_range, speed_range = _range(age, "--age"), _range(speed, "--speed")
    for path in recordings:
        if not path.is_file():
            raise GaitScopeError(f"{path}: recording not found")
    gait_cfg = GaitConfig.load(config) if config else GaitConfig()
    proc_cfg = processing_config(processing, calibration, None)
    subjects = []
    for path in recordings:
        gait, _ = _analyse(path, device, proc_cfg, gait_cfg)
        subjects.append(Subject(path.name, gait))
    norms = build_normative(
        subjects, source=source, name=name, source_key=source_key, description=description,
        sex=sex, sd_multiple=sd_multiple, curve_sd_multiple=curve_sd_multiple,  # type: ignore[arg-type]
        age=age_range, speed_m_s=speed_range,
    )  # fmt: skip
    header = "Normative set built by GaitScope" + _command_lines(sys.argv[1:])
    write_text_atomic(out, normative_yaml(norms, header))
    console.print(
        f"wrote {out}: {len(norms.curves)} curve bands, {len(norms.bands)} parameter bands "
        f"from {len(subjects)} recordings"
    )

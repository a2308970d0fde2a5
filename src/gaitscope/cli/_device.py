"""``gaitscope device …``: talk to a GaitWatch over its USB-serial port.

Not ``gaitscope devices`` (plural), which lists and writes device *descriptions*.
"""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING, Annotated

import typer

from gaitscope.cli._app import app, console, err_console, print_json, print_table

if TYPE_CHECKING:
    from gaitscope.device import DeviceInfo, DownloadResult, GaitWatch
    from gaitscope.device._download import SaveFormat

device_app = typer.Typer(
    name="device",
    help=(
        "Talk to a GaitWatch over its USB-serial port: list ports, show the clock, setup and "
        "recordings, download, set the clock and the setup, or simulate one."
    ),
    no_args_is_help=True,
)
app.add_typer(device_app)

PortOption = Annotated[
    str,
    typer.Option(
        "--port",
        "-p",
        help="Serial port (/dev/ttyUSB0, COM3) or pyserial URL (socket://host:port).",
    ),
]
BaudOption = Annotated[
    int, typer.Option("--baud", help="Line rate: 512000, or 57600 for older firmware.")
]
TimeoutOption = Annotated[
    float, typer.Option("--timeout", help="Seconds to wait for each reply or block.")
]
JsonOption = Annotated[bool, typer.Option("--json", help="Print one JSON object.")]
_BAUD = 512_000
_TIMEOUT = 10.0


def _open(port: str, baud: int, timeout: float) -> GaitWatch:
    from gaitscope.device import open_device

    return open_device(port, baudrate=baud, timeout_s=timeout)


def _offset_text(offset: int | None) -> str:
    if offset is None:
        return "unknown (the device's clock bytes are no valid date)"
    if offset == 0:
        return "0 s (in step with this computer)"
    return f"{offset:+d} s ({'ahead of' if offset > 0 else 'behind'} this computer)"


@device_app.command("list")
def list_command(
    probe: Annotated[
        bool,
        typer.Option(
            "--probe", help="Also ask every port for the GaitWatch clock (sends bytes to each)."
        ),
    ] = False,
    as_json: JsonOption = False,
) -> None:
    """List the serial ports; the likely GaitWatch is marked, with the reason."""
    from gaitscope.device import list_ports

    ports = list_ports(probe_ports=probe)
    if as_json:
        print_json({"ports": [p.to_dict() for p in ports]})
        return
    if not ports:
        err_console.print("no serial ports found (is the GaitWatch plugged in and switched on?)")
        return
    rows = [
        (p.device, "yes" if p.likely_gaitwatch else "", p.description, p.hwid, p.reason)
        for p in ports
    ]
    print_table(
        ("port", "GaitWatch?", "description", "hardware id", "why"), rows, title="serial ports"
    )


def _print_info(info: DeviceInfo) -> None:
    c = info.clock
    print_table(
        ("field", "value"),
        [
            ("device clock", c.device.time.isoformat(sep=" ") if c.device.time else "invalid"),
            ("this computer", c.host.replace(microsecond=0).isoformat(sep=" ")),
            ("offset", _offset_text(c.offset_s)),
        ],
        title=f"GaitWatch on {info.port}: clock",
    )
    s = info.setup
    print_table(
        ("field", "value"),
        [
            ("file number", s.file_number),
            ("file prefix", s.prefix),
            ("sampling rate", f"{s.samp_freq} Hz"),
            ("trigger interval", f"{s.trig_int} ticks ({s.trig_int_s:.3f} s)"),
            ("trigger duration", f"{s.trig_dur} ticks ({s.trig_dur_s:.3f} s)"),
            ("recording mode", s.rec_mode),
            ("Mag / ACC / IMU settings", f"{list(s.mag_set)} {list(s.acc_set)} {list(s.imu_set)}"),
            ("channels", ", ".join(s.channel_names)),
        ],
        title="setup (next recording)",
    )
    d = info.directory
    rows = [
        (
            r.index,
            r.stem,
            r.header.start_time.isoformat(sep=" ") if r.header.start_time else "",
            f"{r.duration_s:.1f}",
            f"{r.header.samp_freq}",
            r.header.n_channels,
            r.n_samples,
            f"{r.first_block}-{r.last_block}",
            f"{r.n_bytes / 1e6:.2f}",
        )
        for r in d.recordings
    ]
    print_table(
        ("#", "name", "start", "duration (s)", "rate (Hz)", "channels", "samples", "blocks", "MB"),
        rows,
        title=f"recordings ({d.header.n_files} of at most {d.header.max_files}; "
        f"{d.header.next_free_block} of {d.header.max_blocks} blocks used)",
    )


@device_app.command("info")
def info_command(
    port: PortOption,
    baud: BaudOption = _BAUD,
    timeout: TimeoutOption = _TIMEOUT,
    as_json: JsonOption = False,
) -> None:
    """Show the device's clock (and its offset), its setup and the recordings on its card."""
    with _open(port, baud, timeout) as gw:
        info = gw.info()
    if as_json:
        print_json(info.to_dict())
    else:
        _print_info(info)


def _report_done(result: DownloadResult) -> None:
    paths = ", ".join(str(p) for p in result.paths)
    if result.skipped:
        console.print(f"{result.recording.stem}: already downloaded ({paths})", soft_wrap=True)
        return
    resumed = f", {result.blocks_resumed} kept from before" if result.blocks_resumed else ""
    retried = f", {result.recoveries} retried" if result.recoveries else ""
    console.print(
        f"downloaded {result.recording.stem}: {result.blocks_fetched} blocks{resumed}{retried} "
        f"in {result.elapsed_s:.1f} s; verified; wrote {paths}",
        soft_wrap=True,
    )


@device_app.command("download")
def download_command(
    port: PortOption,
    out: Annotated[Path, typer.Option("--out", "-o", help="Folder for the downloaded files.")],
    recording: Annotated[
        int | None, typer.Option("--recording", "-r", help="Which recording (0-based).")
    ] = None,
    all_recordings: Annotated[
        bool, typer.Option("--all", help="Download every recording on the card.")
    ] = False,
    fmt: Annotated[
        str,
        typer.Option(
            "--format", "-f", help="mat (the lab's layout), img (raw card image) or both."
        ),
    ] = "both",
    force: Annotated[
        bool, typer.Option("--force", help="Overwrite existing files of other recordings.")
    ] = False,
    baud: BaudOption = _BAUD,
    timeout: TimeoutOption = _TIMEOUT,
) -> None:
    """Download recordings (verified, resumable: run it again after an interruption)."""
    from gaitscope.cli._device_progress import download_progress
    from gaitscope.exceptions import ParameterError

    choices: dict[str, tuple[SaveFormat, ...]] = {
        "both": ("mat", "img"),
        "mat": ("mat",),
        "img": ("img",),
    }
    formats = choices.get(fmt)
    if formats is None:
        raise ParameterError(f"--format {fmt!r}: expected mat, img or both")
    if all_recordings and recording is not None:
        raise ParameterError("give --recording N or --all, not both")
    with _open(port, baud, timeout) as gw:
        directory = gw.read_directory()
        if all_recordings:
            wanted = [r.index for r in directory.recordings]
        elif recording is not None:
            wanted = [directory.recording(recording).index]
        elif len(directory.recordings) == 1:
            wanted = [0]
        else:
            raise ParameterError(
                f"the card holds {len(directory.recordings)} recordings; choose one with "
                "--recording N (gaitscope device info lists them) or take all with --all"
            )
        with download_progress() as progress:
            for index in wanted:  # each reported as soon as it is done
                result = gw.download(
                    index, out, formats=formats, overwrite=force, progress=progress
                )
                _report_done(result)


@device_app.command("set-clock")
def set_clock_command(
    port: PortOption, baud: BaudOption = _BAUD, timeout: TimeoutOption = _TIMEOUT
) -> None:
    """Set the device's clock from this computer's (local time), showing the offset."""
    with _open(port, baud, timeout) as gw:
        change = gw.set_clock()
    console.print(f"before: offset {_offset_text(change.before.offset_s)}")
    console.print(f"set to {change.sent.isoformat(sep=' ')}")
    console.print(f"after:  offset {_offset_text(change.after.offset_s)}")


@device_app.command("setup")
def setup_command(
    port: PortOption,
    write: Annotated[
        Path | None,
        typer.Option("--write", help="Setup YAML to send (checked first, read back after)."),
    ] = None,
    baud: BaudOption = _BAUD,
    timeout: TimeoutOption = _TIMEOUT,
) -> None:
    """Print the setup as YAML (save it, edit it, send it back with --write)."""
    from gaitscope.device import DeviceSetup, SetupRefusedError

    if write is not None:
        if not write.is_file():
            raise SetupRefusedError(f"{write}: no such setup file")
        setup = DeviceSetup.from_yaml(write.read_text(encoding="utf-8"), str(write))
        with _open(port, baud, timeout) as gw:
            stored = gw.write_setup(setup)
        err_console.print(f"setup written to {port} and read back unchanged")
        typer.echo(stored.to_yaml(), nl=False)
        return
    with _open(port, baud, timeout) as gw:
        typer.echo(gw.read_setup().to_yaml(), nl=False)


# the simulator's command registers itself on device_app
from gaitscope.cli import _device_simulate  # noqa: E402, F401

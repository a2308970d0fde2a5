"""The commands' modules load when their command runs or the commands are listed
(``gaitscope.cli._app.COMMAND_MODULES``): ``gaitscope process`` imports no other command's
module, and ``gaitscope --help`` still lists every command, in order, with its own help."""

from __future__ import annotations

import importlib
import pkgutil
import re
from pathlib import Path

import typer

import gaitscope.cli
from gaitscope.cli._app import COMMAND_MODULES, LAZY_GROUPS, app
from gaitscope.simulate import simulate
from tests.cli.runner import gaitscope_process, invoke
from tests.cli.test_startup import cli, modules_after

#: What ``gaitscope --help`` has listed since the commands were first grouped (order included).
LISTED = (
    "info",
    "convert",
    "open",
    "algorithms",
    "signals",
    "report",
    "simulate",
    "calibration",
    "device",
    "devices",
    "study",
    "calibrate",
    "process",
    "gait",
)

#: Command modules a data export has no use for (it needs _info's loader and _process's
#: configuration and warnings only).
OTHER_COMMANDS = (
    "gaitscope.cli._calibration_sets",
    "gaitscope.cli._convert",
    "gaitscope.cli._device",
    "gaitscope.cli._device_simulate",
    "gaitscope.cli._devices",
    "gaitscope.cli._open",
    "gaitscope.cli._orient",
    "gaitscope.cli._report",
    "gaitscope.cli._simulate",
    "gaitscope.cli._study",
)


def _all_commands() -> dict[str, object]:
    """Every command on ``app`` once every module of ``gaitscope.cli`` is imported."""
    for found in pkgutil.iter_modules(gaitscope.cli.__path__):
        importlib.import_module(f"gaitscope.cli.{found.name}")
    return dict(typer.main.get_command(app).commands)


def test_process_imports_no_other_commands_module(tmp_path: Path) -> None:
    path = tmp_path / "walk.mat"
    simulate("gaitwatch", 12.0, seed=2).write(path, truth=False)
    out = tmp_path / "walk.parquet"
    loaded = modules_after(cli("process", str(path), "--out", str(out)))
    assert out.exists() and "gaitscope.cli._process_command" in loaded
    assert not loaded & set(OTHER_COMMANDS)


def test_a_command_imports_its_own_module_only() -> None:
    loaded = modules_after(cli("algorithms"))
    assert "gaitscope.cli._orient" in loaded
    assert not loaded & (set(OTHER_COMMANDS) - {"gaitscope.cli._orient"})


def test_every_command_module_is_in_the_table() -> None:
    """A module registering a command on ``app`` is named for it (else the command would be
    neither listed nor found), and each name's command (or one of its group's: ``device
    simulate`` is _device_simulate's, which _device imports) is defined in its table module."""
    commands = _all_commands()
    assert set(commands) == set(COMMAND_MODULES)
    for name, command in commands.items():
        group = getattr(command, "commands", None)
        callbacks = [c.callback for c in group.values()] if group else [command.callback]
        assert COMMAND_MODULES[name] in {c.__module__ for c in callbacks}, name


def test_help_lists_every_command_in_order_with_its_own_help() -> None:
    commands = _all_commands()
    result = invoke("--help")
    assert result.exit_code == 0
    names = re.findall(r"^│ (\S+)\s{2,}", result.stdout.split("Commands")[1], re.MULTILINE)
    assert names == list(LISTED)
    for name in LISTED:
        own = LAZY_GROUPS[name].help if name in LAZY_GROUPS else commands[name].help
        assert own is not None
        first_words = " ".join(own.split()[:4])
        line = re.search(rf"^│ {name}\s+(.*)$", result.stdout, re.MULTILINE)
        assert line is not None and line.group(1).startswith(first_words), name


def test_a_mistyped_command_is_matched_against_every_command() -> None:
    proc = gaitscope_process("simulat")
    assert proc.returncode == 2
    assert "No such command 'simulat'. Did you mean 'simulate'?" in proc.stderr

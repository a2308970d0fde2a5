"""Every command's ``--help`` reads as prose: whole paragraphs, no shell-completion options.

typer (0.29) joins the first paragraph of a docstring into one line but prints every later
paragraph with its source line breaks, so a paragraph wrapped in the source came out ragged
("data quality and" / "the methods" on two short lines) in ``gaitscope report --help``.
"""

from __future__ import annotations

import importlib
import inspect
from collections.abc import Iterator

import pytest
import typer

from gaitscope.cli._app import LAZY_GROUPS
from tests.cli.runner import invoke
from tests.cli.test_lazy_commands import _all_commands


def _walk(command: object, path: tuple[str, ...]) -> Iterator[tuple[tuple[str, ...], object]]:
    yield path, command
    for name, sub in (getattr(command, "commands", None) or {}).items():
        yield from _walk(sub, (*path, name))


def _every_command() -> list[tuple[tuple[str, ...], object]]:
    found = [item for name, cmd in _all_commands().items() for item in _walk(cmd, (name,))]
    for name, lazy in LAZY_GROUPS.items():
        group = getattr(importlib.import_module(lazy.module), lazy.attribute)
        found += list(_walk(typer.main.get_command(group), (name,)))
    from gaitscope.cli._report_normative import normative_app

    found += list(_walk(typer.main.get_command(normative_app), ("report", "normative")))
    return found


COMMANDS = _every_command()


def test_the_walk_reaches_the_nested_commands() -> None:
    paths = {path for path, _ in COMMANDS}
    assert {("report",), ("report", "normative", "build"), ("calibrate", "gyro")} <= paths
    assert ("study", "run") in paths and ("devices", "new") in paths


@pytest.mark.parametrize(("path", "command"), COMMANDS, ids=[" ".join(p) for p, _ in COMMANDS])
def test_later_paragraphs_are_single_lines(path: tuple[str, ...], command: object) -> None:
    paragraphs = inspect.cleandoc(getattr(command, "help", None) or "").split("\n\n")[1:]
    wrapped = [p for p in paragraphs if "\n" in p and not p.startswith("\b")]
    assert not wrapped, f"gaitscope {' '.join(path)}: a paragraph wrapped in the source"


@pytest.mark.parametrize("group", ["calibrate", "calibration", "device", "devices", "study"])
def test_no_group_offers_shell_completion(group: str) -> None:
    result = invoke(group, "--help")
    assert result.exit_code == 0
    assert "Usage: gaitscope" in result.stdout
    assert "completion" not in result.stdout

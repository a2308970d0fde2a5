"""Text from files and users is printed as it is, never read as rich markup.

Before, rich read ``[m/s^2]`` in a CSV header as a style tag and dropped it, ``[/x]`` made a
command end in a traceback (``MarkupError``), and a study named ``walk[s]`` was printed as
``walks``. The consoles now print every string literally; the few styled lines say
``markup=True`` and escape each value they insert.
"""

from __future__ import annotations

import ast
import re
from pathlib import Path

from rich.progress import Progress

from gaitscope.cli._app import plain_column
from tests.cli.runner import invoke

CLI = Path(__file__).resolve().parents[2] / "src" / "gaitscope" / "cli"

#: A CSV whose headers hold what rich would read as markup: a style tag, a closing tag that
#: matches nothing (rich raised on it) and an emoji code.
HEADERS = ("time [s]", "acc_x [m/s^2]", "acc_z [bold]", "gyro_y [/x] :smile:")


def _sample(tmp_path: Path) -> Path:
    path = tmp_path / "walk [draft].csv"
    rows = [",".join(HEADERS)] + [f"{k / 100:.2f},{k % 7},{k % 5},{k % 3}" for k in range(200)]
    path.write_text("\n".join(rows) + "\n", encoding="utf-8")
    return path


def test_devices_new_and_check_print_bracketed_csv_headers_as_they_are(tmp_path: Path) -> None:
    sample = _sample(tmp_path)
    out = tmp_path / "imu [v2].yaml"
    proposed = invoke("devices", "new", sample, "--out", out, "--rate", "100")
    assert proposed.exit_code == 0, proposed.stderr
    assert f"{sample}: text sample" in proposed.stdout
    assert f"wrote {out}" in proposed.stdout
    checked = invoke("devices", "check", out, sample)
    assert checked.exit_code == 0, checked.stderr
    assert checked.stdout.startswith(f"{sample} read as ")
    for text in (proposed.stdout, checked.stdout):
        for header in HEADERS[1:]:  # the table cells: one header may wrap inside its cell
            assert header.split()[-1] in text, (header, text)


def test_a_progress_column_prints_a_file_name_as_it_is() -> None:
    progress = Progress()
    task = progress.add_task("Reading walk [/x] [bold] :smile:.sd", total=None)
    text = plain_column("{task.description}").render(progress.tasks[task])
    assert text.plain == "Reading walk [/x] [bold] :smile:.sd"
    assert not text.spans  # no style read from the brackets


def _styled_calls() -> list[tuple[str, int, ast.Call]]:
    calls = []
    for path in sorted(CLI.glob("*.py")):
        for node in ast.walk(ast.parse(path.read_bytes())):
            if not (isinstance(node, ast.Call) and isinstance(node.func, ast.Attribute)):
                continue
            markup = next((k.value for k in node.keywords if k.arg == "markup"), None)
            if isinstance(markup, ast.Constant) and markup.value is True and node.args:
                calls.append((path.name, node.lineno, node))
    return calls


def _format_spec(value: ast.FormattedValue) -> str:
    spec = value.format_spec
    return "" if spec is None else "".join(str(getattr(c, "value", "")) for c in spec.values)


def test_every_styled_line_escapes_the_values_it_inserts() -> None:
    """In a ``markup=True`` print each inserted value is ``escape(...)``d, formatted as a
    number (``:d``, ``:.2f``…) or a style name inside a tag (``[{colour}]``)."""
    calls = _styled_calls()
    assert len(calls) >= 15  # the styled lines of info, devices, study, calibrate…
    unescaped = []
    for name, line, call in calls:
        strings = [n for n in ast.walk(call.args[0]) if isinstance(n, ast.JoinedStr)]
        for parts in (s.values for s in strings):
            for before, part in zip([None, *parts], parts, strict=False):
                if not isinstance(part, ast.FormattedValue):
                    continue
                value = part.value
                escaped = isinstance(value, ast.Call) and getattr(value.func, "id", "") == "escape"
                number = re.fullmatch(r"[^a-zA-Z]*[dfgeE%]", _format_spec(part)) is not None
                style = isinstance(before, ast.Constant) and str(before.value).endswith("[")
                if not (escaped or number or style):
                    unescaped.append(f"{name}:{line}: {ast.unparse(value)}")
    assert not unescaped, unescaped

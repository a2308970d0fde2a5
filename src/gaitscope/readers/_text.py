"""Delimited text files: decoding (plain or gzip), splitting into cells, header rows, numbers.

What the description's ``format`` says (``CsvFormat``) decides everything: the delimiter (or
``whitespace``), the lines before the header, how many lines form the column names (their
cells joined with ``/``), and whether the file is gzip-compressed. Only the columns the
device uses are parsed as numbers, so other columns may hold text (a section label).
"""

from __future__ import annotations

import gzip
import io
import zlib
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from gaitscope.devices import CsvFormat
from gaitscope.exceptions import ReadError

WHITESPACE = "whitespace"
GZIP_MAGIC = b"\x1f\x8b"
#: Largest decompressed text accepted from a gzip file (bytes).
MAX_TEXT_BYTES = 4 << 30


def is_gzip(path: Path, fmt: CsvFormat | None = None) -> bool:
    """Whether ``path`` is read as gzip: by the description, else by name or magic bytes."""
    if fmt is not None and fmt.compression != "auto":
        return fmt.compression == "gzip"
    if path.name.lower().endswith(".gz"):
        return True
    with open(path, "rb") as f:
        return f.read(2) == GZIP_MAGIC


def _gunzip(path: Path, limit: int | None = None) -> bytes:
    """Decompressed bytes (the first ``limit`` only, when given)."""
    cap = MAX_TEXT_BYTES + 1 if limit is None else limit
    chunks: list[bytes] = []
    size = 0
    try:
        with gzip.open(path, "rb") as f:
            # in chunks: read(n) would allocate n bytes up front
            while size < cap and (chunk := f.read(min(1 << 22, cap - size))):
                chunks.append(chunk)
                size += len(chunk)
        data = b"".join(chunks)
    except (OSError, EOFError, zlib.error) as exc:
        if limit is not None:
            return b""
        raise ReadError(
            path, f"not a readable gzip file ({exc}); it is damaged or truncated"
        ) from None
    if limit is None and len(data) > MAX_TEXT_BYTES:
        raise ReadError(path, f"decompresses to more than {MAX_TEXT_BYTES >> 30} GiB of text")
    return data


def head_bytes(path: Path, n: int) -> bytes:
    """The first ``n`` bytes of the file's text (decompressed when gzip)."""
    if is_gzip(path):
        return _gunzip(path, n)
    with open(path, "rb") as f:
        return f.read(n)


def read_text(path: Path, fmt: CsvFormat | None = None) -> str:
    """The file's text; errors for empty or binary files."""
    data = _gunzip(path) if is_gzip(path, fmt) else path.read_bytes()
    if not data.strip():
        raise ReadError(path, "the file is empty")
    if b"\0" in data[:65536]:
        raise ReadError(path, "a binary file, not delimited text")
    try:
        return data.decode("utf-8-sig")
    except UnicodeDecodeError:
        return data.decode("latin-1")


def split_cells(line: str, delimiter: str) -> list[str]:
    """The cells of one line (a trailing delimiter adds no cell)."""
    line = line.rstrip("\r\n")
    if delimiter == WHITESPACE:
        return line.split()
    cells = [c.strip() for c in line.split(delimiter)]
    while cells and cells[-1] == "":
        cells.pop()
    return cells


def header_names(lines: Sequence[str], fmt: CsvFormat) -> list[str] | None:
    """Column names from the header rows (None when the format has none or they are absent)."""
    start = fmt.skip_rows
    if not fmt.column_names or start + fmt.header_rows > len(lines):
        return None
    rows = [split_cells(lines[start + k], fmt.delimiter) for k in range(fmt.header_rows)]
    width = max(len(r) for r in rows)
    padded = [r + [""] * (width - len(r)) for r in rows]
    return ["/".join(cells[c] for cells in padded if cells[c]) for c in range(width)]


@dataclass(frozen=True)
class TextTable:
    """The parsed columns: names, 1-based file positions, (N, k) values, first data line."""

    names: list[str]
    positions: list[int]
    values: NDArray[np.float64]
    first_line: int
    #: The cut-off last line dropped (:func:`cut_last_line`): its 1-based number, its cells
    #: and the line before it's, else None.
    truncated: tuple[int, int, int] | None = None


def _locate_bad_cell(
    path: Path, lines: list[str], first_line: int, fmt: CsvFormat, used: dict[int, str]
) -> None:
    need = max(used) + 1
    for k, line in enumerate(lines):
        if not line.strip():
            continue
        cells = split_cells(line, fmt.delimiter)
        where = f"line {first_line + k}"
        if len(cells) < need:
            raise ReadError(path, f"expected {need} cells, found {len(cells)}", where)
        for i, name in used.items():
            try:
                float(cells[i])
            except ValueError:
                raise ReadError(
                    path,
                    f"column {name!r}: {cells[i]!r} is not a number; expected numeric cells",
                    where,
                ) from None


def _other_delimiter(line: str, fmt: CsvFormat) -> str:
    """``"; its first line is separated by ';', not ','"`` when another common delimiter splits
    the line the description reads its header from (a spreadsheet's export in another
    locale), else ``""``."""
    if fmt.delimiter == WHITESPACE:
        return ""
    for other in (";", ",", "\t", "|"):
        if other != fmt.delimiter and len(split_cells(line, other)) > 1 >= len(
            split_cells(line, fmt.delimiter)
        ):
            return (
                f"; its first line is separated by {other!r}, not {fmt.delimiter!r} as the "
                "description says (a spreadsheet export in another locale? set format.delimiter "
                "in a copy of the description)"
            )
    return ""


def cut_last_line(text: str, body: list[str], delimiter: str) -> tuple[int, int] | None:
    """The cells of ``body``'s last line and of the line before it when the text ends
    without a line end inside a line shorter than the one before (a logger that lost power
    mid-write), else None. A short line elsewhere, or one ending the text with its line end,
    is the file's: it is refused where it stands."""
    if len(body) < 2 or text.endswith(("\n", "\r")):
        return None
    last, before = (len(split_cells(ln, delimiter)) for ln in body[-2:][::-1])
    return (last, before) if last < before else None


def parse_table(
    path: Path, text: str, fmt: CsvFormat, refs: Sequence[int | str] | None = None
) -> TextTable:
    """Parse the numeric columns ``refs`` refers to (all columns when None)."""
    lines = text.splitlines()
    pos = fmt.skip_rows
    names = header_names(lines, fmt)
    if fmt.column_names:
        if names is None:
            raise ReadError(path, "no column-name line: the file is shorter than its header")
        pos += fmt.header_rows
    body = lines[pos:]
    while body and not body[-1].strip():
        body.pop()
    if not body:
        raise ReadError(path, "no data rows after the header")
    truncated = None
    cut = cut_last_line(text, body, fmt.delimiter)
    if cut is not None:
        truncated = (pos + len(body), *cut)
        body.pop()
    if names is None:
        first = next((ln for ln in body if ln.strip()), "")
        names = [str(i + 1) for i in range(len(split_cells(first, fmt.delimiter)))]
    used = _used_columns(names, refs)
    if not used:
        raise ReadError(
            path,
            "none of the columns the device description uses is in the file"
            + _other_delimiter(lines[fmt.skip_rows] if fmt.skip_rows < len(lines) else "", fmt),
        )
    try:
        values = np.loadtxt(
            io.StringIO("\n".join(body)),
            delimiter=None if fmt.delimiter == WHITESPACE else fmt.delimiter,
            usecols=sorted(used),
            dtype=np.float64,
            ndmin=2,
        )
    except ValueError:
        _locate_bad_cell(path, body, pos + 1, fmt, used)
        raise ReadError(path, "the data rows could not be parsed as numbers") from None
    order = sorted(used)
    if not np.all(np.isfinite(values)):
        r, c = np.argwhere(~np.isfinite(values))[0]
        raise ReadError(
            path, f"column {used[order[c]]!r} holds a non-finite value", f"line {pos + 1 + r}"
        )
    return TextTable(
        names=[used[i] for i in order],
        positions=[i + 1 for i in order],
        values=values,
        first_line=pos + 1,
        truncated=truncated,
    )


def _used_columns(names: list[str], refs: Sequence[int | str] | None) -> dict[int, str]:
    """0-based position -> name of the columns to parse."""
    if refs is None:
        return dict(enumerate(names))
    used: dict[int, str] = {}
    for ref in refs:
        if isinstance(ref, int):
            if 1 <= ref <= len(names):
                used[ref - 1] = names[ref - 1]
        elif ref in names:
            used[names.index(ref)] = ref
    return used

"""Rows of units under the column names: which header rows they are, what each column's say.

Some loggers write the units on their own line under the names, and sometimes a line of
calibration words as well: Shimmer's Consensys export is an optional ``sep=`` line, the
names (``Shimmer_8665_Accel_LN_X_CAL``), a line of ``CAL``/``RAW``, the units (``ms``,
``m/(s^2)``, ``deg/s``, ``local_flux*``), then the values. The reader joins every header row
of a column into its name (``CsvFormat.header_rows``, cells joined with ``/``), so these rows
are part of the header; here they are told apart from the name rows, so that the names are
read without them and the units from them.

A header row below the first is a unit row when at least half of its non-empty cells are
unit words (:data:`~gaitscope.describe._sniff_names.STATED_UNITS`, ``ROW_UNITS``,
``OTHER_UNIT_WORDS``, calibration and no-unit words; a trailing ``*`` dropped), none of its
other cells names a sensor, a reference or an auxiliary channel, and none is a number.
Unit rows are the rows from the bottom of the header up to the first that is not one; the
rows above them are the names.
"""

from __future__ import annotations

from dataclasses import dataclass

from gaitscope.describe._sniff_names import (
    CALIBRATION_WORDS,
    NO_UNIT_WORDS,
    OTHER_UNIT_WORDS,
    clean_cell,
    guess_from_name,
    unit_in_cell,
)


def is_unit_word(cell: str) -> bool:
    """Whether a header cell is a unit, a calibration word (``CAL``, ``RAW``) or ``no_units``."""
    text = clean_cell(cell).lower()
    return bool(text) and (
        unit_in_cell(cell) is not None
        or text in CALIBRATION_WORDS
        or text in NO_UNIT_WORDS
        or text in OTHER_UNIT_WORDS
    )


def _is_number(cell: str) -> bool:
    try:
        float(clean_cell(cell))
    except ValueError:
        return False
    return True


def is_unit_row(cells: list[str]) -> bool:
    """Whether a header row (not the first) holds units rather than names (a row with a
    number in it is data: ``0.00,-,-,-`` is a sample with missing values)."""
    filled = [c for c in cells if clean_cell(c)]
    if not filled or any(_is_number(c) for c in filled):
        return False
    if any(guess_from_name(c).role == "sensor" and not is_unit_word(c) for c in filled):
        return False
    return 2 * sum(map(is_unit_word, filled)) >= len(filled)


def column_unit(cells: list[str]) -> str | None:
    """What a column's cells in the unit rows say its unit is, as written: the last that is
    neither a calibration nor a no-unit word; ``RAW`` when only that says something; else
    None (``CAL`` alone, ``no_units``)."""
    cleaned = [clean_cell(c) for c in cells]
    said = [c for c in cleaned if c and c.lower() not in CALIBRATION_WORDS | NO_UNIT_WORDS]
    if said:
        return said[-1]
    raw = [c for c in cleaned if c.lower() == "raw"]
    return raw[-1] if raw else None


@dataclass(frozen=True)
class HeaderRows:
    """A header's rows told apart: each column's name from the name rows (joined with ``/``,
    without quotes around the cells) and what its unit rows say (None: nothing, or no unit
    rows)."""

    unit_rows: int
    labels: list[str]
    units: list[str | None]


def split_header(rows: list[list[str]]) -> HeaderRows:
    """The name rows and unit rows of a header (``rows``: its cells, top row first)."""
    n_units = 0
    while n_units < len(rows) - 1 and is_unit_row(rows[len(rows) - 1 - n_units]):
        n_units += 1
    width = max((len(r) for r in rows), default=0)
    padded = [r + [""] * (width - len(r)) for r in rows]
    names, units = padded[: len(rows) - n_units], padded[len(rows) - n_units :]
    # quotes around a name are no part of it (the reader keeps them in the channel's name)
    labels = ["/".join(r[c].strip('"') for r in names if r[c]) for c in range(width)]
    said = [column_unit([r[c] for r in units]) if units else None for c in range(width)]
    return HeaderRows(n_units, labels, said)

"""What a column's values say: numeric type, statistics, and whether it is a time column.

A time column rises with a steady step (the median step; at least half of the steps within
1.5 of it), possibly wrapping around: an integer counter that drops back now and then (a
0–99 sample counter, a 16-bit millisecond counter) wraps at the highest value + 1 when it
counts samples from 0, else at the next power of two. Its unit, unless the name gave one:
integers stepping by 1 count samples; other integer steps are milliseconds below 1000,
microseconds above; fractional steps below 1 are seconds.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray
from pydantic import BaseModel, ConfigDict

#: Share of regular steps a time column needs.
REGULAR_SHARE = 0.5
#: Seconds per time unit.
SECONDS_PER = {"s": 1.0, "ms": 1e-3, "us": 1e-6}


def to_numbers(cells: list[str]) -> tuple[NDArray[np.float64], int, int]:
    """Values (NaN where a cell is no number), the count of text cells and of empty cells."""
    out = np.full(len(cells), np.nan)
    text = empty = 0
    for i, cell in enumerate(cells):
        if not cell.strip():
            empty += 1
            continue
        try:
            out[i] = float(cell)
        except ValueError:
            text += 1
    return out, text, empty


class ColumnStats(BaseModel):
    """Statistics of a column's numeric values over the rows sniffed."""

    model_config = ConfigDict(frozen=True, extra="forbid")

    n: int
    min: float
    max: float
    mean: float
    std: float
    rms: float
    n_unique: int
    integer: bool
    constant: bool


def stats_of(values: NDArray[np.float64]) -> ColumnStats | None:
    """Statistics of the finite values (None when there are none)."""
    v = values[np.isfinite(values)]
    if v.size == 0:
        return None
    return ColumnStats(
        n=int(v.size),
        min=float(v.min()),
        max=float(v.max()),
        mean=float(v.mean()),
        std=float(v.std()),
        rms=float(np.sqrt(np.mean(v * v))),
        n_unique=int(np.unique(v).size),
        integer=bool(np.all(v == np.round(v))),
        constant=bool(v.min() == v.max()),
    )


@dataclass(frozen=True)
class TimeGuess:
    """A column that looks like time: unit, counter wrap, step and the rate it implies."""

    unit: str
    wrap: int | None
    step: float
    fs: float | None
    reason: str


def _wrap(v: NDArray[np.float64], step: float, back: NDArray[np.bool_]) -> int | None:
    top = float(v.max())
    wrap = int(top) + 1 if step == 1 and v.min() == 0 else 1 << int(np.ceil(np.log2(top + 1)))
    unwrapped = np.diff(v)[back] + wrap
    if np.all((unwrapped > 0) & (unwrapped <= 3 * step)):
        return wrap
    return None


#: Sampling rates (Hz) a body-worn sensor records at: a time unit stated in a name that
#: gives a rate outside them is not the unit the values are in (``t_s`` rising by 10).
PLAUSIBLE_HZ = (0.5, 20_000.0)


def guess_time(values: NDArray[np.float64], unit_from_name: str | None) -> TimeGuess | None:
    """Whether ``values`` are time stamps or a sample counter, and how."""
    v = values[np.isfinite(values)]
    if v.size < 3 or v.min() == v.max():
        return None
    d = np.diff(v)
    back = d < 0
    rising = d[d > 0]
    if rising.size == 0:
        return None
    step = float(np.median(rising))
    if np.mean(np.abs(d - step) <= 0.5 * step) < REGULAR_SHARE:
        return None
    integer = bool(np.all(v == np.round(v)))
    wrap = None
    if back.any():
        if not integer:
            return None
        wrap = _wrap(v, step, back)
        if wrap is None:
            return None
    if integer and step == 1:
        by_values = "samples"
    elif step < 1:
        by_values = "s"
    else:
        by_values = "ms" if step < 1000 else "us"
    unit, note = unit_from_name or by_values, ""
    if unit_from_name is not None and unit_from_name not in ("samples", by_values):
        stated_fs = 1.0 / (step * SECONDS_PER[unit_from_name])
        if not PLAUSIBLE_HZ[0] <= stated_fs <= PLAUSIBLE_HZ[1]:  # the name's unit cannot be
            unit = by_values
            note = f"; in {unit_from_name} as named it would be {stated_fs:.4g} Hz"
    fs = None if unit == "samples" else 1.0 / (step * SECONDS_PER[unit])
    wraps = f", wrapping at {wrap}" if wrap else ""
    rate = f" ({fs:.4g} Hz)" if fs else ""
    return TimeGuess(unit, wrap, step, fs, f"rises by {step:g} {unit}{wraps}{rate}{note}")

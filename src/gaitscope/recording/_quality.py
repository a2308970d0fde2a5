"""Quality checks run on every recording when it is read: dead channels and saturation."""

from __future__ import annotations

from typing import Any

import numpy as np
from numba import njit
from numpy.typing import NDArray

from gaitscope._words import counted
from gaitscope.devices import SensorSpec
from gaitscope.recording._flags import QualityFlag
from gaitscope.recording._unit_check import value_unit_hints

#: Minimum run of identical samples at a channel's extreme to call it clipping.
CLIP_MIN_RUN = 3
#: An integer channel is checked for clipping only when it spans at least this many counts
#: (a channel that barely moves sits at its extremes naturally, e.g. quantised rest noise).
CLIP_MIN_SPAN = 64
#: A plateau is clipping only when it lasts more than this many times the channel's typical
#: hold (:func:`_hold_length`): a held sensor sits at its extremes for a hold, as anywhere else.
CLIP_HOLDS = 2.0
#: How steep (in robust standard deviations of the second difference, at least one count) the
#: approach to a plateau must be for the plateau to count as clipping rather than a still pose.
CLIP_APPROACH_SIGMAS = 6.0


def dead_axes(values: NDArray[Any]) -> list[int]:
    """Columns that hold one constant value, or no finite value, over the whole recording."""
    if values.shape[0] < 2:
        return []
    dead = []
    for i in range(values.shape[1]):
        x = values[:, i]
        if np.all(x == x[0]) or (x.dtype.kind == "f" and not np.isfinite(x).any()):
            dead.append(i)
    return dead


def _level(x: NDArray[Any]) -> str:
    """A dead channel's value as a person reads it ("0", "-1792", "NaN")."""
    v = x[0]
    if x.dtype.kind == "f" and not np.isfinite(x).any():
        return "NaN" if np.isnan(v) else f"{v:g}"
    return f"{v:g}"


def dead_message(
    unit: str, sensor: str, axes: tuple[str, ...], values: NDArray[Any], spec: SensorSpec,
    dead: list[int],
) -> str:  # fmt: skip
    """The dead-channel sentence: every dead channel with the value it is stuck at."""
    names = [axes[i] for i in dead]
    sources = spec.axes or {}
    parts = []
    for i in dead:
        channel = sources[axes[i]].channel if axes[i] in sources else None
        where = f"{axes[i]} ({channel})" if channel is not None else axes[i]
        parts.append(f"{where} = {_level(values[:, i])}")
    unit_name = spec.raw_unit
    return (
        f"{unit} {sensor} {'/'.join(names)}: constant over the whole recording "
        f"({', '.join(parts)} {unit_name}); the channel{'s look' if len(dead) > 1 else ' looks'} "
        "dead and "
        f"{'are' if len(dead) > 1 else 'is'} marked unusable"
    )


@njit(cache=True, nogil=True)
def _extreme_runs(
    x: NDArray[np.number], lo: float, hi: float, lower: bool, min_run: int
) -> NDArray[np.int64]:
    """(start, stop) pairs of the runs of at least ``min_run`` samples equal to ``hi`` (or to
    ``lo`` when ``lower``) that do not start at the first sample: both levels in one pass."""
    out = np.empty((x.shape[0] // max(min_run, 1) + 1, 2), dtype=np.int64)
    n_runs = 0
    i = 0
    n = x.shape[0]
    while i < n:
        v = x[i]
        if v == hi or (lower and v == lo):
            j = i
            while j < n and x[j] == v:
                j += 1
            if j - i >= min_run and i > 0:
                out[n_runs, 0] = i
                out[n_runs, 1] = j
                n_runs += 1
            i = j
        else:
            i += 1
    return out[:n_runs]


def _clipped(
    x: NDArray[np.number], lo: float, hi: float, integer: bool, lower: bool = True
) -> NDArray[np.bool_] | None:
    """Samples in runs at the channel's extreme ``hi`` (or ``lo`` too when ``lower``) that are
    entered by a steep step; None when there are none."""
    if integer and hi - lo < CLIP_MIN_SPAN:
        return None
    runs = _extreme_runs(x, lo, hi, lower, CLIP_MIN_RUN)
    if runs.shape[0] == 0:
        return None
    steps = np.abs(x[runs[:, 0]].astype(np.float64) - x[runs[:, 0] - 1].astype(np.float64))
    floor = 1.0 if integer else 0.0
    if steps.max() <= CLIP_APPROACH_SIGMAS * floor:
        return None  # no step can exceed the threshold, whatever the noise: skip the medians
    # Noise level from the second difference: small for smooth motion, so a swing that stops
    # dead at the converter's or sensor's limit stands out.
    d2 = np.diff(x.astype(np.float64), 2)
    sigma = max(1.4826 * float(np.median(np.abs(d2 - np.median(d2)))), floor)
    mask = np.zeros(x.shape[0], dtype=bool)
    hold: float | None = None
    for (start, stop), step in zip(runs, steps, strict=True):
        if step > CLIP_APPROACH_SIGMAS * sigma:
            hold = _hold_length(x) if hold is None else hold
            if stop - start > CLIP_HOLDS * hold:
                mask[start:stop] = True
    return mask


def _hold_length(x: NDArray[np.number]) -> float:
    """How many samples a value is typically held: the median length of the runs of equal
    consecutive values (1 for a channel that changes at every sample, 5 for a magnetometer
    updated at every fifth sample of the stream, as x-io's example holds its field)."""
    changes = np.flatnonzero(x[1:] != x[:-1])
    return float(np.median(np.diff(changes))) if changes.size > 1 else 1.0


def saturation_mask(
    values: NDArray[np.number], spec: SensorSpec, *, lower_plateaus: bool = True
) -> NDArray[np.bool_]:
    """(N, k) mask of samples at the converter limits or clipped at an extreme.

    ``lower_plateaus=False`` does not call runs at the lowest value clipping: a pressure cell
    unloads to its floor at every step, and its flat zero in swing is not a saturated sensor.
    """
    mask = np.zeros(values.shape, dtype=bool)
    integer = values.dtype.kind in "iu"
    for i in range(values.shape[1]):
        x = np.ascontiguousarray(values[:, i])
        if x.shape[0] == 0:
            continue
        lo, hi = float(x.min()), float(x.max())  # once per channel (NaN when one is)
        if lo == hi or (not integer and not np.isfinite(x).all()):
            continue
        if spec.adc_range is not None:
            adc_lo, adc_hi = spec.adc_range
            if lo <= adc_lo or hi >= adc_hi:
                mask[:, i] |= (x <= adc_lo) | (x >= adc_hi)
        clipped = _clipped(x, lo, hi, integer, lower_plateaus)
        if clipped is not None:
            mask[:, i] |= clipped
    return mask


def check_sensor(
    unit: str, sensor: str, axes: tuple[str, ...], values: NDArray[np.number], spec: SensorSpec
) -> list[QualityFlag]:
    """Dead-channel, saturation and wrong-unit flags for one sensor."""
    flags: list[QualityFlag] = [
        QualityFlag(
            kind="wrong_unit",
            message=(
                f"{hint} Check raw_unit of {unit} {sensor} in the device description (its values "
                f"are read as {spec.raw_unit})"  # (the gait analysis says what it leaves out)
            ),
            unit=unit,
            sensor=sensor,
            axes=tuple(axes),
            count=values.shape[0],
        )
        for hint in value_unit_hints(f"{unit} {sensor}", sensor, spec, values)
    ]
    dead = dead_axes(values)
    if dead:
        names = tuple(axes[i] for i in dead)
        flags.append(
            QualityFlag(
                kind="dead_channel",
                message=dead_message(unit, sensor, axes, values, spec, dead),
                unit=unit,
                sensor=sensor,
                axes=names,
                count=values.shape[0],
            )
        )
    sat = saturation_mask(values, spec, lower_plateaus=sensor != "pressure")
    if sat.any():
        idx = np.flatnonzero(sat.any(axis=1))
        names = tuple(axes[i] for i in range(len(axes)) if sat[:, i].any())
        flags.append(
            QualityFlag(
                kind="saturation",
                message=(
                    f"{unit} {sensor} {'/'.join(names)}: {counted(idx.size, 'saturated sample')} "
                    "(at the converter limit or clipped); values there are unreliable"
                ),
                unit=unit,
                sensor=sensor,
                axes=names,
                count=int(idx.size),
                samples=tuple(int(i) for i in idx[:20]),
            )
        )
    return flags

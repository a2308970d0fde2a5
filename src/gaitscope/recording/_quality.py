"""Quality checks run on every recording when it is read: dead channels and saturation."""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from gaitscope.devices import SensorSpec
from gaitscope.recording._flags import QualityFlag

#: Minimum run of identical samples at a channel's extreme to call it clipping.
CLIP_MIN_RUN = 3
#: A channel is checked for clipping only when it takes at least this many distinct values
#: (a channel that barely moves sits at its extremes naturally, e.g. quantised rest noise).
CLIP_MIN_DISTINCT = 64
#: How steep (in robust standard deviations of the first difference) the approach to a
#: plateau must be for the plateau to count as clipping rather than a still pose.
CLIP_APPROACH_SIGMAS = 6.0


def dead_axes(values: NDArray[np.floating]) -> list[int]:
    """Columns that hold one constant value over the whole recording."""
    if values.shape[0] < 2:
        return []
    return [i for i in range(values.shape[1]) if np.all(values[:, i] == values[0, i])]


def _plateau_clips(x: NDArray[np.floating], level: float) -> NDArray[np.bool_]:
    """Samples in runs of >= CLIP_MIN_RUN at ``level`` entered by a steep step."""
    at = x == level
    mask = np.zeros(x.shape[0], dtype=bool)
    if at.sum() < CLIP_MIN_RUN:
        return mask
    if np.unique(x).size < CLIP_MIN_DISTINCT:
        return mask
    d = np.diff(x)
    step_sigma = max(1.4826 * float(np.median(np.abs(d - np.median(d)))), 1.0)
    edges = np.flatnonzero(np.diff(np.concatenate(([0], at.view(np.int8), [0]))))
    for start, stop in zip(edges[::2], edges[1::2], strict=True):
        if stop - start >= CLIP_MIN_RUN and start > 0:
            if abs(x[start] - x[start - 1]) > CLIP_APPROACH_SIGMAS * step_sigma:
                mask[start:stop] = True
    return mask


def saturation_mask(values: NDArray[np.floating], spec: SensorSpec) -> NDArray[np.bool_]:
    """(N, k) mask of samples at the converter limits or clipped at an extreme."""
    mask = np.zeros(values.shape, dtype=bool)
    for i in range(values.shape[1]):
        x = values[:, i]
        if x.shape[0] == 0 or np.all(x == x[0]):
            continue
        if spec.adc_range is not None:
            lo, hi = spec.adc_range
            mask[:, i] |= (x <= lo) | (x >= hi)
        mask[:, i] |= _plateau_clips(x, float(x.max())) | _plateau_clips(x, float(x.min()))
    return mask


def check_sensor(
    unit: str, sensor: str, axes: tuple[str, ...], values: NDArray[np.floating], spec: SensorSpec
) -> list[QualityFlag]:
    """Dead-channel and saturation flags for one sensor."""
    flags: list[QualityFlag] = []
    dead = dead_axes(values)
    if dead:
        names = tuple(axes[i] for i in dead)
        flags.append(
            QualityFlag(
                kind="dead_channel",
                message=(
                    f"{unit} {sensor} {'/'.join(names)}: constant over the whole recording "
                    f"(value {values[0, dead[0]]:g}); the channel looks dead and is marked unusable"
                ),
                unit=unit,
                sensor=sensor,
                axes=names,
                count=values.shape[0],
            )
        )
    sat = saturation_mask(values, spec)
    if sat.any():
        idx = np.flatnonzero(sat.any(axis=1))
        names = tuple(axes[i] for i in range(len(axes)) if sat[:, i].any())
        flags.append(
            QualityFlag(
                kind="saturation",
                message=(
                    f"{unit} {sensor} {'/'.join(names)}: {idx.size} saturated sample(s) "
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

"""Freezing of gait from every shank, thigh and trunk unit at once (fused freeze index).

One unit's freeze index (:mod:`.freeze_index`) is noisy: a trembling shank, a thigh that
shuffles, a trunk that sways. Here every live unit's log freeze index is averaged (the
units vote in the log domain), the movement power is the largest of the units', and the
fused index is smoothed over ``smooth_s``. A window freezes when the smoothed fused index
exceeds ``fi_threshold`` and the movement power exceeds ``min_power_g2``; its score is the
logistic of the smaller of the two log-margins (0.5 at the thresholds; a score, not a
calibrated probability). Runs of freezing windows are the episodes (start, duration).

The index threshold is the literature's (Moore et al. 2008: 1.5), not fitted here; the
power gate was chosen leave-one-subject-out on Daphnet (VALIDATION.md). Units whose vertical
accelerometer is dead are left out and named in the warnings.
"""

from __future__ import annotations

import warnings
from typing import Any

import numpy as np

from gaitscope.gait._registry import register
from gaitscope.gait._types import Episodes, GaitUnit
from gaitscope.gait.episodes._freeze_features import window_centres
from gaitscope.gait.episodes._freeze_windows import (
    dead_accelerometer,
    episodes_from_scores,
    freeze_score,
    smoothed_votes,
)
from gaitscope.gait.episodes.freeze_index import FI_SCALE, POWER_SCALE, index_and_power
from gaitscope.gait.episodes.freeze_index import PARAMS as INDEX_PARAMS
from gaitscope.params import ParamSpec

#: A unit whose window power is below this (g²) is flat there (stuck) and does not vote.
FLAT_G2 = 1e-7
LOG_FLAT = np.log(FLAT_G2)


PARAMS = (
    *(p for p in INDEX_PARAMS if p.name not in ("hop_s", "min_power_g2")),
    ParamSpec(
        name="min_power_g2", label="Smallest movement power", default=6.7e-3, min=1e-6,
        max=10.0, unit="g^2", help="Largest unit's vertical-acceleration power (0.5-8 Hz) "
        "below which the walker stands still.",
    ),
    ParamSpec(
        name="hop_s", label="Step", default=1.0, min=0.1, max=10.0, unit="s",
        help="Time between window centres (the scoring resolution).",
    ),
    ParamSpec(
        name="smooth_s", label="Smoothing", default=3.0, min=0.0, max=30.0, unit="s",
        help="Running mean of the fused index over this long.",
    ),
)  # fmt: skip


def detect(units: list[GaitUnit], params: dict[str, Any]) -> Episodes:
    """Fused freezing episodes of ``units`` (see the module docstring)."""
    notes = []
    live = []
    for unit in units:
        dead = dead_accelerometer(unit)
        if dead is None:
            live.append(unit)
        else:
            notes.append(f"{unit.label}: {dead}; left out of the freezing detection")
    name = "+".join(u.unit for u in live) or "+".join(u.unit for u in units)
    if not live:
        return Episodes("freezing", name, "freezing", dict(params), warnings=tuple(notes))
    first = live[0]
    centres = window_centres(first, params["hop_s"])
    indices, powers = zip(
        *(index_and_power(u, centres, params["window_s"]) for u in live), strict=True
    )
    windows = max(1, round(params["smooth_s"] / params["hop_s"]))
    index, power = np.array(indices), np.array(powers)
    index[power < LOG_FLAT] = np.nan  # a unit flat in this window (stuck) has no vote
    if index.shape[0] == 1:  # one unit: the mean of its vote is its vote (NaN: none)
        fused = index[0]
    else:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", RuntimeWarning)  # "mean of empty slice": no vote
            fused = np.nanmean(index, axis=0)
    log_fi = smoothed_votes(fused, windows)
    log_power = power[0] if power.shape[0] == 1 else np.max(power, axis=0)
    score = freeze_score(log_fi, log_power, params["fi_threshold"], params["min_power_g2"],
                         FI_SCALE, POWER_SCALE)  # fmt: skip
    times = first.time[centres]
    found = episodes_from_scores(times, score, params["hop_s"], params["merge_gap_s"],
                                 params["min_episode_s"], "freezing", name)  # fmt: skip
    return Episodes("freezing", name, "freezing", dict(params), found, times, score,
                    tuple(notes))  # fmt: skip


register(
    name="freezing",
    label="Freezing of gait",
    family="episodes",
    segments=("shank", "thigh", "trunk"),
    requires=("acc",),
    params=PARAMS,
    outputs=("freezing",),
    help="Freezing-of-gait episodes from the freeze index of every leg and trunk unit, "
    "averaged, smoothed and gated by the movement power; a per-window freezing score.",
    references=(
        "Moore ST et al. (2008) J Neurosci Methods 167:340-348",
        "Bächlin M et al. (2010) IEEE Trans Inf Technol Biomed 14:436-446",
    ),
    multi_unit=True,
)(detect)

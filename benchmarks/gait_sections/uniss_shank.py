"""Shank units vs the GAITRite walkway (UNISS-UNIGE): GaitScope's contacts and strides,
parameters chosen leave one subject out, beside the issue's naive baseline
(``--section uniss-shank``, ``uniss-shank-nested``, ``uniss-shank-group``)."""

from __future__ import annotations

import itertools
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from functools import cache
from typing import Any

import numpy as np
from tests.gait.datasets import (
    UNISS_SUBJECTS,
    body_signal,
    uniss_group,
    uniss_passes,
    uniss_recording,
)
from tests.gait.walkway import Comparison, compare_pass

from gait_sections.common import GROUPS, Key, _grid, _key, processed, table
from gaitscope import gait
from gaitscope.gait._signal import lowpass

#: Candidate parameters, chosen leave-one-subject-out (never on the subject scored).
EVENT_GRID: dict[str, list[Any]] = {"impact_fraction": [0.4, 0.5, 0.6, 0.7, 0.8]}
#: ``--section uniss-shank-nested``: the contact detector's filter bands chosen in the folds too.
NESTED_EVENT_GRID: dict[str, list[Any]] = {
    "impact_envelope_hz": [15.0, 25.0, 40.0],
    "impact_filter_hz": [5.0, 10.0, 15.0],
    **EVENT_GRID,
}
#: ``--section uniss-shank-group``: the nested grid with onsets up to the impact's peak, chosen
#: on the held-out subject's own group only (elderly on elderly, stroke on stroke).
GROUP_EVENT_GRID: dict[str, list[Any]] = {
    **NESTED_EVENT_GRID,
    "impact_fraction": [*EVENT_GRID["impact_fraction"], 0.9, 0.95],
}
LENGTH_GRID: dict[str, list[Any]] = {
    "ankle_distance_m": [0.04, 0.06, 0.08, 0.10, 0.12, 0.14],
    "mid_stance_fraction": [0.4, 0.5, 0.6],
}


@dataclass(frozen=True)
class Detection:
    """What a method reports for one recording: contacts (s) and measured strides."""

    contacts: np.ndarray
    strides: list[tuple[float, float, str, float]]


def gaitscope_detection(subject: str, config: Mapping[str, Any]) -> Detection:
    """GaitScope's contacts (those of measured strides) and strides on one subject."""
    st = gait.analyse(processed(subject), config).strides
    measured = ~st["excluded"]
    contacts = np.unique(np.concatenate([st["ic_s"][measured], st["next_ic_s"][measured]]))
    length = st["stride_length"] if "stride_length" in st else np.full(len(st), np.nan)
    rows = np.flatnonzero(measured)
    strides = [(st["ic_s"][i], st["next_ic_s"][i], st["side"][i], length[i]) for i in rows]
    return Detection(contacts, strides)


def naive_detection(subject: str) -> Detection:
    """The issue's naive baseline: first minimum of the 5 Hz low-passed shank rate after each
    mid-swing peak (peaks above 50 deg/s, 0.4 s apart), no tuning, no stride checks."""
    rec = uniss_recording(subject)
    contacts, strides = [], []
    for side in ("left", "right"):
        rate = lowpass(body_signal(rec, f"{side}_shank", "gyr")[:, 1], 5.0, rec.fs)
        peaks = [
            i for i in range(1, rate.shape[0] - 1)
            if rate[i] > 50 and rate[i] >= rate[i - 1] and rate[i] > rate[i + 1]
        ]  # fmt: skip
        kept: list[int] = []
        for i in peaks:
            if kept and i - kept[-1] < 0.4 * rec.fs:
                if rate[i] > rate[kept[-1]]:
                    kept[-1] = i
                continue
            kept.append(i)
        side_ic = []
        for i in kept:
            j = i + 1
            while j < rate.shape[0] - 1 and not (rate[j] < rate[j - 1] and rate[j] <= rate[j + 1]):
                j += 1
            side_ic.append(rec.time[j])
        contacts += side_ic
        strides += [(a, b, side, np.nan) for a, b in itertools.pairwise(side_ic)]
    return Detection(np.sort(np.array(contacts)), strides)


def compare(subject: str, det: Detection, offset_s: float = 0.0) -> Comparison:
    """Pooled comparison of every walkway pass of one subject."""
    out = Comparison()
    for p in uniss_passes(subject):
        out.add(compare_pass(p, det.contacts, det.strides, offset_s))
    return out


def _configs(event: dict[str, Any], length: dict[str, Any] | None = None) -> dict[str, Any]:
    cfg: dict[str, Any] = {"events": {"shank": {"shank_gyro": event}}}
    if length is not None:
        cfg["parameters"] = {"shank_stride_length": length}
    return cfg


def _event_score(per_subject: list[Comparison]) -> float:
    """Mean stride-time MAE of the subjects + pooled timing SD (ms) + 100 ms per % of
    contacts missed or false."""
    pooled = Comparison()
    for c in per_subject:
        pooled.add(c)
    m = pooled.metrics()
    missed = pooled.n_reference - pooled.n_matched
    mae = float(np.mean([c.metrics()["duration_mae_ms"] for c in per_subject]))
    return mae + m["timing_sd_ms"] + 100.0 * (missed + pooled.n_false) / pooled.n_reference


def _pooled(subjects: list[str], fn: Callable[[str], Comparison]) -> Comparison:
    out = Comparison()
    for s in subjects:
        out.add(fn(s))
    return out


@cache
def _detect(event: Key, length: Key, subject: str) -> Detection:
    return gaitscope_detection(subject, _configs(dict(event), dict(length) or None))


def _choose_events(train: list[str], grid: dict[str, list[Any]]) -> tuple[Key, float]:
    """The event parameters with the best score on ``train``, and the clock offset (s): the
    median timing bias of the training subjects."""
    scores = {
        _key(e): _event_score([compare(s, _detect(_key(e), (), s)) for s in train])
        for e in _grid(grid)
    }
    best = min(scores, key=lambda k: scores[k])
    biases = [compare(s, _detect(best, (), s)).metrics()["timing_bias_ms"] for s in train]
    return best, float(np.median(biases)) / 1000.0


def _choose_length(train: list[str], event: Key, offset: float) -> Key:
    """The stride-length parameters with the smallest pooled MAE (%) on ``train``."""

    def mae(p: dict[str, Any]) -> float:
        pooled = _pooled(train, lambda s: compare(s, _detect(event, _key(p), s), offset))
        return pooled.metrics()["length_mae_pct"]

    return _key(min(_grid(LENGTH_GRID), key=mae))


def loso_shank(
    grid: dict[str, list[Any]], same_group: bool = False
) -> tuple[dict[str, Comparison], dict[str, Comparison], list[list[Any]]]:
    """Held-out comparisons per group (every subject scored with parameters and clock offset
    chosen on the other six, or with ``same_group`` on the others of its group), the same
    without removing the offset, and the choices."""
    held = {g: Comparison() for g in GROUPS}
    raw = {g: Comparison() for g in GROUPS}
    chosen: list[list[Any]] = []
    for subject in UNISS_SUBJECTS:
        train = [s for s in UNISS_SUBJECTS if s != subject
                 and (not same_group or uniss_group(s) == uniss_group(subject))]  # fmt: skip
        event, offset = _choose_events(train, grid)
        length = _choose_length(train, event, offset)
        found = _detect(event, length, subject)
        held[uniss_group(subject)].add(compare(subject, found, offset))
        raw[uniss_group(subject)].add(compare(subject, found, 0.0))
        chosen.append(
            [subject, *dict(event).values(), *dict(length).values(), round(1000 * offset)]
        )
    return held, raw, chosen


def section_uniss_shank(grid: dict[str, list[Any]] = EVENT_GRID, same_group: bool = False) -> None:
    """Shank units vs the GAITRite walkway, per group (event parameters chosen on ``grid``,
    with ``same_group`` on the held-out subject's group only)."""
    print("### Shank units vs the GAITRite walkway (UNISS-UNIGE)\n")
    held, raw, chosen = loso_shank(grid, same_group)
    naive = {
        g: _pooled(
            [s for s in UNISS_SUBJECTS if uniss_group(s) == g],
            lambda s: compare(s, naive_detection(s)),
        )
        for g in GROUPS
    }
    header = ["group", "method", "IC sensitivity %", "false contacts", "timing bias ms",
              "timing SD ms", "stride time MAE ms", "stride length MAE %",
              "stride length bias ± SD %", "gait speed MAE %", "strides"]  # fmt: skip
    rows = []
    for g in GROUPS:
        for name, c in (
            ("naive baseline", naive[g]),
            ("GaitScope, raw clock", raw[g]),
            ("GaitScope, held-out", held[g]),
        ):
            m = c.metrics()
            spread = (
                f"{m['length_bias_pct']:+.2f} ± {m['length_sd_pct']:.2f}"
                if "length_bias_pct" in m
                else "–"
            )
            rows.append([g, name, m["sensitivity_pct"], int(m["false"]), m["timing_bias_ms"],
                         m["timing_sd_ms"], m["duration_mae_ms"], m.get("length_mae_pct", np.nan),
                         spread, m.get("velocity_mae_pct", np.nan),
                         int(m["n_strides"])])  # fmt: skip
    table(header, rows)
    print("Parameters chosen per held-out subject (on the other six):\n")
    table(["held out", *sorted(grid), *sorted(LENGTH_GRID), "clock offset ms"], chosen)

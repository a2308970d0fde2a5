"""A freezing episode that both legs walked through is no freeze.

The freeze index (:mod:`.freeze_index`) scores a window by its 3–8 Hz power against the
0.5–3 Hz locomotor band; slow or impaired walking that is not freezing (a post-stroke walker,
an elderly one) can score as high. Freezing of gait is the absence of effective stepping: where
both legs keep making measured strides — alternating contacts with their swing, stance and
length — through a candidate episode, the walker walked. Such an episode is dropped and
counted in a note; the per-window scores stay as the detector gave them.

An episode is walked through when, on each side, measured strides cover at least
:data:`WALKED_COVER` of it and those strides are not short: their median length is at least
:data:`SHORT_STRIDE_FRACTION` of the side's median measured stride (shuffling with small steps,
festination, is a freezing subtype and keeps its episode). Without stride lengths the
coverage decides. Recordings without measured strides (accelerometers only, one leg) keep
every episode: nothing there tells walking from freezing but the detector.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from gaitscope.gait._types import BoolArray, Episodes, FloatArray, StrideFrame

#: Share of an episode each side's measured strides must cover for it to be walking.
WALKED_COVER = 0.8
#: Covering strides this much shorter than the side's median are shuffling, not walking.
SHORT_STRIDE_FRACTION = 0.5


def _walked(
    start: float, end: float, ic: FloatArray, nxt: FloatArray, length: FloatArray | None,
    median_length: float,
) -> bool:  # fmt: skip
    """Whether one side's measured strides (``ic`` → ``nxt``, sorted by ``ic``; lengths m or
    None, their median ``median_length``) walk through ``start``–``end`` (s)."""
    if end <= start:
        return False
    lo = max(int(np.searchsorted(ic, start)) - 1, 0)  # the strides that can overlap
    hi = int(np.searchsorted(ic, end))
    overlap = np.clip(np.minimum(nxt[lo:hi], end) - np.maximum(ic[lo:hi], start), 0.0, None)
    if overlap.sum() < WALKED_COVER * (end - start):
        return False
    if length is None or not np.isfinite(median_length):
        return True
    covering = length[lo:hi][(overlap > 0) & np.isfinite(length[lo:hi])]
    if covering.shape[0] == 0:
        return True
    return bool(np.median(covering) >= SHORT_STRIDE_FRACTION * median_length)


def drop_walked_through(
    found: list[Episodes],
    strides: StrideFrame,
    measured: BoolArray,
    stride_length: FloatArray | None,
) -> tuple[list[Episodes], str | None]:
    """``found`` without the freezing episodes both legs walked through, and a note counting
    them (None when none was dropped)."""
    sides = []
    for side in ("left", "right"):
        rows = measured & (strides.side == side)
        if not rows.any():
            return found, None
        order = np.argsort(strides.ic[rows], kind="stable")
        length = None if stride_length is None else stride_length[rows][order]
        known = None if length is None else length[np.isfinite(length)]
        median = float(np.median(known)) if known is not None and known.shape[0] else np.nan
        sides.append((strides.ic[rows][order], strides.next_ic[rows][order], length, median))
    kept: list[Episodes] = []
    dropped: list[float] = []
    for episodes in found:
        if episodes.kind != "freezing":
            kept.append(episodes)
            continue
        keep = []
        for e in episodes.episodes:
            if all(_walked(e.start_s, e.end_s, *side) for side in sides):
                dropped.append(e.end_s - e.start_s)
            else:
                keep.append(e)
        kept.append(replace(episodes, episodes=tuple(keep)))
    if not dropped:
        return kept, None
    n = len(dropped)
    return kept, (
        f"{n} possible freezing episode{'s' if n != 1 else ''} ({sum(dropped):.1f} s) "
        f"dropped: both legs kept making measured strides through {'them' if n != 1 else 'it'}"
        " (walking, not a freeze)"
    )

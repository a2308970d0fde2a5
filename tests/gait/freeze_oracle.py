"""The freezing detectors' spectral windows as first written (before the speed work of issue
14): the oracle the package's :func:`~gaitscope.gait.episodes._freeze_features.windowed_band_powers`
must equal bit for bit (``tests/gait/test_freezing.py``)."""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray


def frames(x: NDArray[np.float64], centres: NDArray[np.intp], n: int) -> NDArray[np.float64]:
    """(K, n) windows of ``x`` centred on ``centres``: ``x[clip(c - n // 2 + k, 0, N - 1)]``."""
    idx = np.clip(centres[:, None] + np.arange(n)[None, :] - n // 2, 0, x.shape[0] - 1)
    return np.asarray(x[idx])


def band_powers(
    frames: NDArray[np.float64], fs: float, bands: tuple[tuple[float, float], ...]
) -> list[NDArray[np.float64]]:
    """Power of each window in each band: the whole one-sided density of the mean-removed,
    Hann-tapered window, summed over the band's bins, times the bin width."""
    n = frames.shape[1]
    centred = frames - frames.mean(axis=1, keepdims=True)
    density = np.abs(np.fft.rfft(centred * np.hanning(n), axis=1)) ** 2
    density *= 2.0 / (fs * np.sum(np.hanning(n) ** 2))
    freq = np.fft.rfftfreq(n, 1.0 / fs)
    df = freq[1] - freq[0]
    return [density[:, (freq >= lo) & (freq < hi)].sum(axis=1) * df for lo, hi in bands]


#: The walked-through check's thresholds (``gaitscope.gait.episodes._walked_through``).
WALKED_COVER = 0.8
SHORT_STRIDE_FRACTION = 0.5


def walked(
    start: float, end: float, ic: NDArray[np.float64], nxt: NDArray[np.float64],
    length: NDArray[np.float64] | None, median_length: float,
) -> bool:  # fmt: skip
    """Whether one side's measured strides (sorted by ``ic``) walk through ``start``–``end``:
    the NumPy statements of the check as first written."""
    if end <= start:
        return False
    lo = max(int(np.searchsorted(ic, start)) - 1, 0)
    hi = int(np.searchsorted(ic, end))
    overlap = np.clip(np.minimum(nxt[lo:hi], end) - np.maximum(ic[lo:hi], start), 0.0, None)
    if overlap.sum() < WALKED_COVER * (end - start):
        return False
    if length is None or not np.isfinite(median_length):
        return True
    covering = length[lo:hi][(overlap > 0) & np.isfinite(length[lo:hi])]
    if covering.shape[0] == 0:  # (True as first written: a side with lengths, none here)
        return False
    return bool(np.median(covering) >= SHORT_STRIDE_FRACTION * median_length)


def walked_through(
    spans: list[tuple[float, float]], side: NDArray[np.str_], ic: NDArray[np.float64],
    nxt: NDArray[np.float64], measured: NDArray[np.bool_], length: NDArray[np.float64] | None,
) -> list[bool] | None:  # fmt: skip
    """Which episodes ``spans`` both sides' measured strides walk through (None: a side has
    none), each side's strides in the stable order of their contacts."""
    sides = []
    for name in ("left", "right"):
        rows = measured & (side == name)
        if not rows.any():
            return None
        order = np.argsort(ic[rows], kind="stable")
        own = None if length is None else length[rows][order]
        known = None if own is None else own[np.isfinite(own)]
        median = float(np.median(known)) if known is not None and known.shape[0] else np.nan
        sides.append((ic[rows][order], nxt[rows][order], own, median))
    return [all(walked(a, b, *s) for s in sides) for a, b in spans]

"""Signal helpers shared by the gait algorithms: zero-phase low-pass, gap filling, extrema.

The low-pass is a second-order Butterworth run forwards and backwards (zero phase, fourth
order in effect), designed in closed form and run in numba, so the gait layer does not pay
``scipy.signal``'s import (``tests/gait/test_signal.py`` checks it against
``scipy.signal.butter`` + ``sosfiltfilt``). :func:`lowpass_many` filters several signals of one
length up to three at a time in one loop (:mod:`._lowpass_kernel`), with the same results.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from functools import lru_cache
from typing import Any, cast

import numpy as np
from numba import njit
from numpy.typing import NDArray

from gaitscope.gait._lowpass_kernel import filtfilt_one, filtfilt_three, filtfilt_two
from gaitscope.gait._smooth_kernel import block_means, interp_blocks
from gaitscope.orientation.core.butterworth import sos_zi

FloatArray = NDArray[np.float64]
BoolArray = NDArray[np.bool_]

#: Longest signal (samples) a chain of steps runs on in one kernel call (the trunk frame, the
#: trunk's steps and turns): its arrays (8 bytes a sample) stay below glibc's 128 KiB mmap
#: threshold. Longer ones keep the kernels one by one: on an hour's trunk (720,000 samples)
#: the one calls held their 5.8 MB arrays in another order, faulted in afresh at every call
#: (the frame: 20,000 minor page faults against 8,600; the hour's ``gait.analyse`` 5-19 %
#: slower, paired), while what one call saves is a few calls' overhead, which matters on
#: short recordings only.
ONE_CALL_SAMPLES = 16_384


def butter2_lowpass_sos(cutoff_hz: float, fs: float) -> FloatArray:
    """(1, 6) second-order section ``[b0, b1, b2, 1, a1, a2]`` of the Butterworth low-pass.

    The analogue prototype ω²/(s² + √2·ω·s + ω²) with the pre-warped cut-off
    ω = 2·fs·tan(π·fc/fs), discretised by the bilinear transform (unit gain at 0 Hz).
    """
    if not 0 < cutoff_hz < fs / 2:
        raise ValueError(f"low-pass cut-off {cutoff_hz:g} Hz must be in (0, {fs / 2:g}) Hz")
    k = 2.0 * fs
    w = k * math.tan(math.pi * cutoff_hz / fs)
    d0 = k * k + math.sqrt(2.0) * w * k + w * w
    b = np.array([w * w, 2.0 * w * w, w * w]) / d0
    a = np.array([d0, 2.0 * (w * w - k * k), k * k - math.sqrt(2.0) * w * k + w * w]) / d0
    return np.concatenate([b, a])[None, :]


@lru_cache(maxsize=64)
def _design(cutoff_hz: float, fs: float) -> FloatArray:
    """The low-pass's section and its steady-state initial conditions as the kernels'
    ``[b0, b1, b2, a1, a2, zi0, zi1]``, designed once per cut-off and rate. Shared: never
    modify it (it stays writeable so that the numba kernels see the array type they were
    compiled for)."""
    sos = butter2_lowpass_sos(cutoff_hz, fs)
    zi = sos_zi(sos)
    return np.array([*sos[0, :3], *sos[0, 4:], *zi[0]])


@njit(cache=True, nogil=True)
def _all_finite(x: FloatArray) -> bool:
    """Whether every value of ``x`` is finite (``|v| < inf`` is False for a NaN and an
    infinity): one pass without a mask, its comparisons and-ed on vector registers (on a
    contiguous ``x``; ~3x faster than ``np.isfinite(x).all()``, slower on a strided one)."""
    ok = True
    for i in range(x.shape[0]):
        ok &= abs(x[i]) < np.inf
    return ok


def _bridged(x: FloatArray) -> tuple[FloatArray, BoolArray | None]:
    """``x`` with its NaN runs bridged (:func:`fill_gaps`) and where they were (None when
    every sample is finite): one finiteness pass for the filling and the restoring (none
    but the check when every value is finite)."""
    if x.ndim == 1 and x.flags.c_contiguous and _all_finite(x):
        return x, None
    good = np.isfinite(x)
    if good.all():
        return x, None
    if not good.any():
        return np.zeros_like(x), ~good
    idx = np.arange(x.shape[0])
    return np.interp(idx, idx[good], x[good]), ~good


def _prepared(
    x: FloatArray, cutoff_hz: float, fs: float
) -> tuple[tuple[FloatArray, FloatArray, int], BoolArray | None]:
    """The kernels' arguments (the filter's coefficients, ``x`` with its gaps bridged
    (C-contiguous) and the padding) and where ``x`` had gaps."""
    filled, bad = _bridged(x)
    return _kernel_args(np.ascontiguousarray(filled), cutoff_hz, fs), bad


def _kernel_args(
    filled: FloatArray, cutoff_hz: float, fs: float
) -> tuple[FloatArray, FloatArray, int]:
    """The kernels' ``(coefficients, signal, padding)`` for a bridged contiguous signal."""
    padlen = min(3 * math.ceil(fs / cutoff_hz), filled.shape[0] - 1)
    return _design(float(cutoff_hz), float(fs)), filled, padlen


def _passes(x: FloatArray, cutoff_hz: float, fs: float) -> bool:
    """Whether :func:`lowpass` filters ``x`` (else it returns a copy)."""
    return cutoff_hz < fs / 2 and x.shape[0] >= 4


def lowpass_plan(n: int, cutoff_hz: float, fs: float) -> tuple[FloatArray, int]:
    """:func:`lowpass_finite`'s ``(coefficients, padding)`` for a signal of ``n`` samples:
    the padding is −1 where :func:`lowpass` returns a copy."""
    if not (cutoff_hz < fs / 2 and n >= 4):
        return _design(0.25, 1.0), -1
    return _design(float(cutoff_hz), float(fs)), min(3 * math.ceil(fs / cutoff_hz), n - 1)


@njit(cache=True, nogil=True)
def lowpass_finite(c: FloatArray, x: FloatArray, pad: int) -> tuple[bool, FloatArray]:
    """``(True, lowpass(x, …))`` of a contiguous ``x`` whose every value is finite, for the
    arguments :func:`lowpass_plan` gives; ``(False, x)`` when one is not (the caller bridges
    its gaps with :func:`lowpass`), for kernels running a chain of low-passes in one call."""
    if pad < 0:
        return True, x.copy()
    if not _all_finite(x):
        return False, x
    return True, filtfilt_one(c, x, pad)


def _restore_gaps(bad: BoolArray | None, y: FloatArray) -> FloatArray:
    if bad is not None:
        y[bad] = np.nan
    return y


def lowpass(x: FloatArray, cutoff_hz: float, fs: float) -> FloatArray:
    """Zero-phase low-pass of ``x`` (second-order Butterworth, forwards and backwards).

    NaN samples are bridged linearly before filtering and are NaN again afterwards. A cut-off
    at or above the Nyquist frequency returns a copy of ``x``.
    """
    x = np.asarray(x, dtype=np.float64)
    if not _passes(x, cutoff_hz, fs):
        return x.copy()
    args, bad = _prepared(x, cutoff_hz, fs)
    return _restore_gaps(bad, filtfilt_one(*args))


def lowpass_many(
    signals: Sequence[FloatArray], cutoffs: Sequence[float], fs: float
) -> list[FloatArray]:
    """``[lowpass(x, c, fs) for x, c in zip(signals, cutoffs)]``, equal bit for bit, with
    consecutive signals of equal length filtered up to three at a time in one pass (about the
    cost of one); a signal given more than once is bridged once."""
    xs = [np.asarray(x, dtype=np.float64) for x in signals]
    out: list[FloatArray | None] = [None] * len(xs)
    group: list[int] = []
    for k, (x, c) in enumerate(zip(xs, cutoffs, strict=True)):
        if not _passes(x, c, fs):
            out[k] = x.copy()
            continue
        if group and (xs[group[0]].shape[0] != x.shape[0] or len(group) == 3):
            _filter_group(xs, cutoffs, fs, group, out)
            group = []
        group.append(k)
    if group:
        _filter_group(xs, cutoffs, fs, group, out)
    assert all(y is not None for y in out)  # every input filtered, in its place
    return cast(list[FloatArray], out)


def _filter_group(
    xs: list[FloatArray], cutoffs: Sequence[float], fs: float, group: list[int],
    out: list[FloatArray | None],
) -> None:  # fmt: skip
    """Filter ``xs[k]`` for the one to three ``k`` in ``group`` (equal lengths) in one call."""
    bridged: dict[int, tuple[FloatArray, BoolArray | None]] = {}
    args: list[tuple[FloatArray, FloatArray, int]] = []
    for k in group:
        if id(xs[k]) not in bridged:
            filled, bad = _bridged(xs[k])
            bridged[id(xs[k])] = np.ascontiguousarray(filled), bad
        filled, _ = bridged[id(xs[k])]
        args.append(_kernel_args(filled, cutoffs[k], fs))
    kernel: Any = (filtfilt_one, filtfilt_two, filtfilt_three)[len(group) - 1]
    ys = kernel(*(a for triple in args for a in triple))
    for k, y in zip(group, (ys,) if len(group) == 1 else ys, strict=True):
        out[k] = _restore_gaps(bridged[id(xs[k])][1], y)


def smooth_lowpass(x: FloatArray, cutoff_hz: float, fs: float) -> FloatArray:
    """A low-pass for slow components (gravity, turning rate): ``x`` averaged over blocks of
    ``q`` samples (``q`` keeps at least 8 samples per period of the cut-off), low-passed at that
    rate and interpolated back to every sample. Much cheaper than :func:`lowpass` on long
    recordings; its result differs from it by the block averaging (a delay-free boxcar of
    ``q`` samples), far above the cut-off. :func:`lowpass` itself when ``x`` is shorter than
    8 blocks or a block would be one sample."""
    return smooth_lowpass_many([x], cutoff_hz, fs)[0]


def smooth_lowpass_many(
    signals: Sequence[FloatArray], cutoff_hz: float, fs: float, *, finite: bool = False
) -> list[FloatArray]:
    """``[smooth_lowpass(x, cutoff_hz, fs) for x in signals]``, with the block means of up to
    three signals low-passed in one pass (:func:`lowpass_many`, equal bit for bit to one at a
    time). ``finite``: the caller knows the signals are already bridged (:func:`fill_gaps`:
    no NaN left) and contiguous, so nothing is bridged again."""
    xs = [np.asarray(x, dtype=np.float64) for x in signals]
    q = max(1, int(fs / (8.0 * cutoff_hz)))
    if any(smooth_lowpass_q(x.shape[0], cutoff_hz, fs) == 1 for x in xs):
        if len(xs) == 1:
            return [lowpass(xs[0], cutoff_hz, fs)]
        return [smooth_lowpass_many([x], cutoff_hz, fs, finite=finite)[0] for x in xs]
    # the block means, and the interpolation back from the blocks' centres, in numba
    means = [block_means(x if finite else np.ascontiguousarray(fill_gaps(x)), q) for x in xs]
    outs = []
    for x, smooth in zip(xs, lowpass_many(means, [cutoff_hz] * len(xs), fs / q), strict=True):
        out = np.empty(x.shape[0])
        interp_blocks(smooth, q, x.shape[0], out)
        outs.append(out)
    return outs


def smooth_lowpass_q(n: int, cutoff_hz: float, fs: float) -> int:
    """The block length :func:`smooth_lowpass` averages ``n`` samples over (at least 8 samples
    per period of the cut-off), or 1 where it is :func:`lowpass` itself (a block would be one
    sample, or ``n`` is shorter than 8 blocks)."""
    q = max(1, int(fs / (8.0 * cutoff_hz)))
    return 1 if q < 2 or n < 8 * q else q


def smooth_lowpass_plan(n: int, cutoff_hz: float, fs: float) -> tuple[int, FloatArray, int]:
    """:func:`smooth_lowpass_finite`'s ``(q, coefficients, padding)`` for ``n`` samples."""
    q = smooth_lowpass_q(n, cutoff_hz, fs)
    return (
        (q, *lowpass_plan(n // q, cutoff_hz, fs / q))
        if q > 1
        else (1, *lowpass_plan(n, cutoff_hz, fs))
    )


@njit(cache=True, nogil=True)
def smooth_lowpass_finite(
    x: FloatArray, q: int, c: FloatArray, pad: int
) -> tuple[bool, FloatArray]:
    """``(True, smooth_lowpass(x, …))`` of a contiguous ``x`` whose every value is finite, for
    the arguments :func:`smooth_lowpass_plan` gives (its block means low-passed and
    interpolated back, or :func:`lowpass_finite` where the blocks would be one sample);
    ``(False, x)`` when a value is not finite."""
    if q == 1:
        return lowpass_finite(c, x, pad)
    if not _all_finite(x):
        return False, x
    done, smooth = lowpass_finite(c, block_means(x, q), pad)
    if not done:
        return False, x
    out = np.empty(x.shape[0])
    interp_blocks(smooth, q, x.shape[0], out)
    return True, out


def fill_gaps(x: FloatArray) -> FloatArray:
    """``x`` with NaN runs replaced by linear interpolation (constant at the ends; zeros when
    every sample is NaN). ``x`` itself (not a copy) when it has no NaN: do not modify it."""
    return _bridged(np.asarray(x, dtype=np.float64))[0]


@njit(cache=True, nogil=True)
def refine_extremum(x: FloatArray, i: int) -> float:
    """Sub-sample position of the extremum at sample ``i`` (parabola through i−1, i, i+1)."""
    if i <= 0 or i >= x.shape[0] - 1:
        return float(i)
    a, b, c = x[i - 1], x[i], x[i + 1]
    den = a - 2.0 * b + c
    if den == 0.0 or not np.isfinite(den):
        return float(i)
    shift = 0.5 * (a - c) / den
    if shift > 0.5:
        shift = 0.5
    elif shift < -0.5:
        shift = -0.5
    return i + shift


@njit(cache=True, nogil=True)
def argmax_between(x: FloatArray, lo: int, hi: int) -> int:
    """Index of the largest finite value of ``x[lo:hi]`` (−1 when there is none)."""
    lo = max(lo, 0)
    hi = min(hi, x.shape[0])
    best = -1
    for i in range(lo, hi):
        if np.isfinite(x[i]) and (best < 0 or x[i] > x[best]):
            best = i
    return best


@njit(cache=True, nogil=True)
def argmin_between(x: FloatArray, lo: int, hi: int) -> int:
    """Index of the smallest finite value of ``x[lo:hi]`` (−1 when there is none)."""
    lo = max(lo, 0)
    hi = min(hi, x.shape[0])
    best = -1
    for i in range(lo, hi):
        if np.isfinite(x[i]) and (best < 0 or x[i] < x[best]):
            best = i
    return best


@njit(cache=True, nogil=True)
def first_local_min(x: FloatArray, lo: int, hi: int, below: float) -> int:
    """First index in ``[lo, hi)`` of a local minimum of ``x`` that is below ``below``
    (−1 when there is none)."""
    lo = max(lo, 1)
    hi = min(hi, x.shape[0] - 1)
    for i in range(lo, hi):
        if x[i] < below and x[i] < x[i - 1] and x[i] <= x[i + 1]:
            return i
    return -1


def interp_time(time: FloatArray, position: FloatArray) -> FloatArray:
    """The times at fractional sample ``positions`` (linear between samples; NaN stays NaN):
    the values of ``np.interp(position, np.arange(len(time)), time)``, without building the
    sample numbers (:func:`_interp_positions`)."""
    position = np.asarray(position, dtype=np.float64)
    if not time.size:
        return position
    return _interp_positions(np.ascontiguousarray(time, dtype=np.float64), position.ravel())


@njit(cache=True, nogil=True)
def _interp_positions(fp: FloatArray, x: FloatArray) -> FloatArray:
    """``np.interp(x, arange(len(fp)), fp)`` with NumPy's operations (its slope over a unit
    step, its NaN fallback, its ends: ``fp[0]`` below 0, ``fp[-1]`` from the last sample on)."""
    n = fp.shape[0]
    out = np.empty(x.shape[0])
    for i in range(x.shape[0]):
        v = x[i]
        if n == 1:
            out[i] = fp[0]
        elif np.isnan(v):
            out[i] = v
        elif v < 0.0:
            out[i] = fp[0]
        elif v >= n - 1:
            out[i] = fp[n - 1]
        else:
            j = int(v)
            if float(j) == v:
                out[i] = fp[j]
                continue
            slope = (fp[j + 1] - fp[j]) / 1.0
            r = slope * (v - float(j)) + fp[j]
            if np.isnan(r):
                r = slope * (v - float(j + 1)) + fp[j + 1]
                if np.isnan(r) and fp[j] == fp[j + 1]:
                    r = fp[j]
            out[i] = r
    return out

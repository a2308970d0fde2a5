"""Trunk (lower back) steps: initial contacts from the vertical acceleration, sides from rotation.

Each foot's contact brakes the body's fall: the lower back's vertical acceleration, low-passed
at ``step_filter_hz``, peaks upwards once per step just after the contact (the contact's impact on
the trunk; its delay against the heel strike is stated in the validation). A step is a local
maximum of that signal standing out by at least ``step_prominence`` of the local range (the 5th to
95th percentile over ``range_window_s``) and at least ``min_step_s`` after the previous one;
the smaller steps of an asymmetric (hemiparetic) gait keep their own peaks. Walking is where
the vertical acceleration is periodic (autocorrelation over ``periodicity_window_s`` windows
at least ``min_periodicity`` at a step or stride lag between ``min_step_s`` and
``max_step_s``, and an RMS of at least ``min_rms_g``): no steps are reported outside it. The
forward acceleration (Zijlstra & Hof 2003) is the classic alternative; on the hemiparetic
walks of UNISS-UNIGE it misses the paretic steps, which the vertical peaks keep.

Sides: at a right initial contact the trunk rolls and turns to the left (negative roll and
yaw rates about the forward and downward axes), at a left one to the right; the mean of both
rates over ``side_window_s`` after each contact votes, and the steps of each stretch of
regular steps take the alternating assignment most votes agree with (left and right steps
alternate; a pause or an irregular interval starts a new stretch). Without a gyroscope the
sides are unknown (``""``): no strides are built from the trunk, and where no other unit gives
strides the walking bouts, walking time and cadence come from the steps alone.
"""

from __future__ import annotations

from typing import Any

import numpy as np
from numba import njit

from gaitscope.gait._registry import register
from gaitscope.gait._signal import (
    ONE_CALL_SAMPLES,
    interp_time,
    lowpass,
    lowpass_finite,
    lowpass_plan,
    refine_extremum,
)
from gaitscope.gait._smooth_kernel import block_means, stretch_sums
from gaitscope.gait._trunk_frame import trunk_frame
from gaitscope.gait._types import Events, FloatArray, GaitUnit
from gaitscope.gait.events._local_range import local_range
from gaitscope.params import ParamSpec

#: Rate (Hz) the periodicity is measured at (the step period needs no finer resolution).
PERIODICITY_HZ = 25.0

PARAMS = (
    ParamSpec(
        name="step_filter_hz", label="Vertical-acceleration filter", default=2.0, min=0.5, max=10.0,
        unit="Hz", help="Low-pass cut-off of the vertical acceleration whose peaks are the steps.",
    ),
    ParamSpec(
        name="step_prominence", label="Step prominence", default=0.2, min=0.0, max=1.0,
        help="How far a step's peak must stand out, as a share of the local range.",
    ),
    ParamSpec(
        name="range_window_s", label="Range window", default=2.0, min=0.5, max=10.0, unit="s",
        help="Window of the local range the prominence is measured against.",
    ),
    ParamSpec(
        name="periodicity_window_s", label="Periodicity window", default=4.0, min=1.0, max=20.0,
        unit="s",
        help="Window over which the step periodicity (walking or not) is measured.",
    ),
    ParamSpec(
        name="min_periodicity", label="Walking periodicity", default=0.1, min=0.0, max=1.0,
        help="Autocorrelation the vertical acceleration needs at a step period to count as "
        "walking.",
    ),
    ParamSpec(
        name="min_rms_g", label="Walking intensity", default=0.03, min=0.0, max=1.0, unit="g",
        help="Smallest RMS vertical acceleration that counts as walking.",
    ),
    ParamSpec(
        name="min_step_s", label="Shortest step", default=0.25, min=0.1, max=1.0, unit="s",
        help="Shortest step period searched for.",
    ),
    ParamSpec(
        name="max_step_s", label="Longest step", default=1.5, min=0.3, max=4.0, unit="s",
        help="Longest step period searched for (cadence 40 steps/min).",
    ),
    ParamSpec(
        name="side_window_s", label="Side window", default=0.15, min=0.02, max=0.5, unit="s",
        help="How long after a contact the trunk's roll and yaw rates vote for its side.",
    ),
)  # fmt: skip


@njit(cache=True, nogil=True, inline="always")
def _lag_sums(
    x: FloatArray, a: int, stop: int, tau: int, s: float, e2: float
) -> tuple[float, float]:
    """Continue the sums Σ x[i]·x[i + tau] and Σ x[i + tau]² over ``i = a..stop-1``."""
    for i in range(a, stop):
        y = x[i + tau]
        s += x[i] * y
        e2 += y * y
    return s, e2


@njit(cache=True, nogil=True)
def _periodic_windows(
    x: FloatArray, window: int, hop: int, lo: int, hi: int, min_periodicity: float,
    min_rms: float,
) -> np.ndarray:  # fmt: skip
    """Per window (one every ``hop`` samples): whether its RMS is at least ``min_rms`` and
    its largest normalised autocorrelation at lags ``lo..hi`` at least ``min_periodicity``.
    ``x`` is band-passed (zero mean). Four lags are summed in one loop (four independent
    chains of additions, each in sample order). The lags stop at the first that reaches
    ``min_periodicity`` (the largest then does too), and a window below ``min_rms`` sums
    none: the answer is the comparison of every lag's value, found sooner (a window whose
    energy is not finite sums every lag, as a maximum over values that may be NaN needs).
    A lag of at least ``window`` samples has no product inside the window and is skipped."""
    n = x.shape[0]
    k = max((n - window) // hop + 1, 0)
    ok = np.zeros(k, dtype=np.bool_)
    for w in range(k):
        a = w * hop
        energy = 0.0
        for i in range(a, a + window):
            energy += x[i] * x[i]
        if not np.sqrt(energy / window) >= min_rms:
            continue
        if energy <= 0.0:
            ok[w] = min_periodicity <= 0.0  # no lag summed: the value is 0
            continue
        early = np.isfinite(energy)
        top = -1.0
        tau = lo
        while tau <= hi:
            if tau + 3 <= min(hi, window):  # four lags, each with a sum inside the window
                s0 = s1 = s2 = s3 = 0.0
                e0 = e1 = e2 = e3 = 0.0
                end = a + window - tau - 3  # where the longest lag's sum stops
                for i in range(a, end):
                    xi = x[i]
                    y0, y1, y2, y3 = x[i + tau], x[i + tau + 1], x[i + tau + 2], x[i + tau + 3]
                    s0 += xi * y0
                    e0 += y0 * y0
                    s1 += xi * y1
                    e1 += y1 * y1
                    s2 += xi * y2
                    e2 += y2 * y2
                    s3 += xi * y3
                    e3 += y3 * y3
                s0, e0 = _lag_sums(x, end, end + 3, tau, s0, e0)
                s1, e1 = _lag_sums(x, end, end + 2, tau + 1, s1, e1)
                s2, e2 = _lag_sums(x, end, end + 1, tau + 2, s2, e2)
                for s, e in ((s0, e0), (s1, e1), (s2, e2), (s3, e3)):
                    if e > 0.0:
                        top = max(top, s / np.sqrt(energy * e))
                tau += 4
            else:
                s, e = _lag_sums(x, a, a + window - tau, tau, 0.0, 0.0)
                if e > 0.0:
                    top = max(top, s / np.sqrt(energy * e))
                tau += 1
            if early and top >= min_periodicity:
                break
        ok[w] = top >= min_periodicity
    return ok


@njit(cache=True, nogil=True)
def _pick_steps(
    signal: FloatArray, walking: np.ndarray, share: float, local: FloatArray, min_gap: int,
    reach: int,
) -> np.ndarray:  # fmt: skip
    """Local maxima of ``signal`` inside walking whose prominence (height above the higher of
    the lowest points on either side, within ``reach`` samples or up to a higher sample) is
    at least ``share * local`` there (the product NumPy's ``share * local`` gives); of two
    closer than ``min_gap`` samples the higher survives."""
    n = signal.shape[0]
    out = np.empty(n, dtype=np.int64)
    m = 0
    for i in range(1, n - 1):
        if not walking[i] or not (signal[i] > signal[i - 1] and signal[i] >= signal[i + 1]):
            continue
        low_left = signal[i]
        j = i - 1
        while j >= max(i - reach, 0) and signal[j] <= signal[i]:
            low_left = min(low_left, signal[j])
            j -= 1
        low_right = signal[i]
        j = i + 1
        while j <= min(i + reach, n - 1) and signal[j] <= signal[i]:
            low_right = min(low_right, signal[j])
            j += 1
        if signal[i] - max(low_left, low_right) < share * local[i]:
            continue
        if m > 0 and i - out[m - 1] < min_gap:
            if signal[i] > signal[out[m - 1]]:
                out[m - 1] = i
            continue
        out[m] = i
        m += 1
    return out[:m]


def _walking_args(unit: GaitUnit, params: dict[str, Any]) -> tuple[int, float, int, int, int, int]:
    """The periodicity's block length (samples), rate (Hz), window and hop (blocks), and
    shortest and longest lags (blocks)."""
    step = max(1, round(unit.fs / PERIODICITY_HZ))
    rate = unit.fs / step
    window = max(4, round(params["periodicity_window_s"] * rate))
    lo = max(1, round(params["min_step_s"] * rate))
    return step, rate, window, max(1, window // 4), lo, max(lo, round(params["max_step_s"] * rate))


def _walking(unit: GaitUnit, vertical: FloatArray, params: dict[str, Any]) -> np.ndarray:
    """(N,) walking mask from the periodicity of the vertical acceleration."""
    step, rate, window, hop, lo, hi = _walking_args(unit, params)
    coarse = block_means(np.ascontiguousarray(vertical), step) if step > 1 else vertical
    band = coarse - lowpass(coarse, 0.5, rate)
    band = lowpass(band, min(3.5, 0.45 * rate), rate)
    ok = _periodic_windows(
        np.ascontiguousarray(band), window, hop, lo, hi, float(params["min_periodicity"]),
        float(params["min_rms_g"]),
    )  # fmt: skip
    # the union of the periodic windows [w·hop·step, (w·hop + window)·step)
    return _covered(ok, hop * step, window * step, unit.n_samples)


@njit(cache=True, nogil=True)
def _covered(ok: np.ndarray, hop: int, length: int, n: int) -> np.ndarray:
    """(n,) whether a sample lies in a window ``[w·hop, w·hop + length)`` (clipped to ``n``)
    of some ``w`` where ``ok[w]``: the windows start in order, so each sample is set once."""
    out = np.zeros(n, dtype=np.bool_)
    reach = 0  # the samples before it are set
    for w in range(ok.shape[0]):
        if ok[w]:
            stop = min(w * hop + length, n)
            for i in range(max(min(w * hop, n), reach), stop):
                out[i] = True
            reach = max(reach, stop)
    return out


@njit(cache=True, nogil=True)
def _running_median(x: FloatArray, half: int) -> FloatArray:
    """Median of finite ``x`` over ``k ± half`` (truncated at the ends), as ``np.median``
    gives it (the middle value, or the mean of the two middle ones): each window's values
    sorted by insertion into one small buffer (``np.median`` copied and partitioned each
    window: ~10x slower for the few values of a window)."""
    n = x.shape[0]
    out = np.empty(n)
    buf = np.empty(2 * half + 1)
    for k in range(n):
        m = 0
        for i in range(max(0, k - half), min(n, k + half + 1)):
            v = x[i]
            j = m
            while j > 0 and buf[j - 1] > v:
                buf[j] = buf[j - 1]
                j -= 1
            buf[j] = v
            m += 1
        h = m >> 1
        out[k] = buf[h] if m & 1 else (buf[h - 1] + buf[h]) / 2
    return out


@njit(cache=True, nogil=True)
def _side_votes(
    samples: np.ndarray, walking: np.ndarray, yaw: FloatArray, roll: FloatArray, width: int,
    fs: float,
) -> tuple[np.ndarray, FloatArray]:  # fmt: skip
    """The first step of each stretch of regular steps (a pause, or an interval far from its
    neighbours', breaks), and each step's vote (the mean of the yaw and roll rates' sum over
    ``width`` samples after it, from their running sum) with alternating signs within its
    stretch (+ on the stretch's first step)."""
    n = yaw.shape[0]
    total = np.empty(n + 1)
    total[0] = 0.0
    if n:
        total[1] = yaw[0] + roll[0]
    for i in range(1, n):
        total[i + 1] = total[i] + (yaw[i] + roll[i])
    k = samples.shape[0]
    vote = np.empty(k)
    for j in range(k):
        end = min(samples[j] + width, n)
        vote[j] = (total[end] - total[samples[j]]) / (end - samples[j])
    gaps = np.empty(max(k - 1, 0))
    for j in range(k - 1):
        gaps[j] = float(samples[j + 1] - samples[j])
    local = _running_median(gaps, 3)
    starts = np.empty(k, dtype=np.int64)
    starts[0] = 0
    n_parts = 1
    for j in range(k - 1):
        g = gaps[j]
        irregular = g > 1.4 * local[j] or g < 0.6 * local[j] or g > 3 * fs
        if not walking[samples[j]] or irregular:
            starts[n_parts] = j + 1
            n_parts += 1
    starts = starts[:n_parts]
    signed = np.empty(k)
    for p in range(n_parts):
        a = starts[p]
        b = starts[p + 1] if p + 1 < n_parts else k
        for j in range(a, b):
            signed[j] = vote[j] if (j - a) % 2 == 0 else -vote[j]
    return starts, signed


@njit(cache=True, nogil=True)
def _refined(x: FloatArray, samples: np.ndarray) -> FloatArray:
    """Sub-sample position of the peak at each of ``samples``."""
    out = np.empty(samples.shape[0])
    for j in range(samples.shape[0]):
        out[j] = refine_extremum(x, samples[j])
    return out


def _sides(
    unit: GaitUnit, frame: Any, samples: np.ndarray, walking: np.ndarray, params: dict[str, Any]
) -> np.ndarray:
    """Side of each step (``left``/``right``; ``""`` without a gyroscope): in each stretch of
    regular steps, the alternation whose steps' votes agree most (right contacts vote
    negative)."""
    if frame.yaw_rate is None or samples.shape[0] == 0:
        return np.full(samples.shape[0], "", dtype="<U5")
    width = max(1, round(params["side_window_s"] * unit.fs))
    args = (samples, walking, frame.yaw_rate, frame.roll_rate, width, float(unit.fs))
    done, right = _right_of_votes(*args)
    if not done:  # a stretch of more than 8192 steps: NumPy sums it in chunks
        starts, signed = _side_votes(*args)
        stops = np.empty_like(starts)
        stops[:-1], stops[-1] = starts[1:], samples.shape[0]
        bounds = zip(starts.tolist(), stops.tolist(), strict=True)
        right = _right_steps(starts, stops, np.array([np.sum(signed[a:b]) for a, b in bounds]))
    return np.where(right, "right", "left")


@njit(cache=True, nogil=True)
def _right_of_votes(
    samples: np.ndarray, walking: np.ndarray, yaw: FloatArray, roll: FloatArray, width: int,
    fs: float,
) -> tuple[bool, np.ndarray]:  # fmt: skip
    """:func:`_side_votes`, each stretch's alternating sum (NumPy's own, pairwise) and
    :func:`_right_steps` in one call: ``(True, right)``, or ``False`` first when a stretch
    holds more than 8192 steps (NumPy then sums in chunks, which :func:`pairwise_sum` does
    not)."""
    starts, signed = _side_votes(samples, walking, yaw, roll, width, fs)
    stops = np.empty_like(starts)
    stops[:-1] = starts[1:]
    stops[-1] = samples.shape[0]
    if np.max(stops - starts) > 8192:
        return False, np.zeros(0, np.bool_)
    return True, _right_steps(starts, stops, stretch_sums(signed, starts, stops))


@njit(cache=True, nogil=True)
def _right_steps(starts: np.ndarray, stops: np.ndarray, sums: FloatArray) -> np.ndarray:
    """Whether each step is a right one: in each stretch, the steps at even places from its
    first when the stretch's alternating sum is negative (right contacts vote negative), the
    odd ones otherwise (at least one stretch)."""
    right = np.empty(stops[-1], dtype=np.bool_)
    for p in range(starts.shape[0]):
        negative = sums[p] < 0
        for j in range(starts[p], stops[p]):
            right[j] = ((j - starts[p]) % 2 == 0) == negative
    return right


@njit(cache=True, nogil=True)
def _steps_kernel(
    vertical: FloatArray, n: int, step: int, band_lo: FloatArray, band_lo_pad: int,
    band_hi: FloatArray, band_hi_pad: int, window: int, hop: int, lo: int, hi: int,
    min_periodicity: float, min_rms: float, smooth: FloatArray, smooth_pad: int,
    range_window: int, share: float, min_gap: int, reach: int,
) -> tuple[bool, np.ndarray, np.ndarray, FloatArray]:  # fmt: skip
    """:func:`_walking`, the step low-pass, :func:`local_range`, :func:`_pick_steps` and
    :func:`_refined` of a contiguous ``vertical`` in one call (the same kernels, the same
    values): ``(True, walking, steps, their refined positions)``, or ``False`` first when a
    low-passed signal holds a value that is not finite (:func:`_steps` then bridges it)."""
    coarse = block_means(vertical, step) if step > 1 else vertical
    done, low = lowpass_finite(band_lo, coarse, band_lo_pad)
    if done:
        done, band = lowpass_finite(band_hi, coarse - low, band_hi_pad)
    if done:
        done, filtered = lowpass_finite(smooth, vertical, smooth_pad)
    if not done:
        return False, np.zeros(0, np.bool_), np.zeros(0, np.int64), np.zeros(0)
    ok = _periodic_windows(band, window, hop, lo, hi, min_periodicity, min_rms)
    walking = _covered(ok, hop * step, window * step, n)
    local = local_range(filtered, range_window)
    samples = _pick_steps(filtered, walking, share, local, min_gap, reach)
    return True, walking, samples, _refined(filtered, samples)


def _steps(
    unit: GaitUnit, vertical: FloatArray, params: dict[str, Any]
) -> tuple[np.ndarray, np.ndarray, FloatArray]:
    """The walking mask, the steps (samples) and their refined positions (:func:`detect`)."""
    fs = unit.fs
    step, rate, window, hop, lo, hi = _walking_args(unit, params)
    range_window = max(4, round(params["range_window_s"] * fs))
    share = float(params["step_prominence"])
    min_gap = max(1, round(params["min_step_s"] * fs))
    reach = max(2, round(params["max_step_s"] * fs))
    x = np.ascontiguousarray(vertical, dtype=np.float64)
    if x.shape[0] <= ONE_CALL_SAMPLES:
        m = x.shape[0] // step if step > 1 else x.shape[0]
        done, walking, samples, refined = _steps_kernel(
            x, unit.n_samples, step, *lowpass_plan(m, 0.5, rate),
            *lowpass_plan(m, min(3.5, 0.45 * rate), rate), window, hop, lo, hi,
            float(params["min_periodicity"]), float(params["min_rms_g"]),
            *lowpass_plan(x.shape[0], params["step_filter_hz"], fs), range_window, share,
            min_gap, reach,
        )  # fmt: skip
        if done:
            return walking, samples, refined
    # a value not finite (the low-passes bridge it) or a long signal: kernel by kernel
    walking = _walking(unit, vertical, params)
    filtered = lowpass(vertical, params["step_filter_hz"], fs)
    local = local_range(filtered, range_window)
    samples = _pick_steps(filtered, walking, share, local, min_gap, reach)
    return walking, samples, _refined(filtered, samples)


def detect(unit: GaitUnit, params: dict[str, Any]) -> Events:
    """Initial contacts (with sides) of a trunk unit (see the module docstring)."""
    frame = trunk_frame(unit)
    walking, samples, refined = _steps(unit, frame.vertical, params)
    times = interp_time(unit.time, refined)
    warnings = [] if samples.shape[0] else [f"{unit.label}: no walking found in the trunk's motion"]
    return Events(
        unit=unit.unit,
        side=unit.side,
        algorithm="trunk_acc",
        params=dict(params),
        times={"initial_contact": times if times.shape[0] else np.zeros(0)},
        contact_sides=_sides(unit, frame, samples, walking, params),
        warnings=tuple(warnings),
    )


register(
    name="trunk_acc",
    label="Trunk steps (vertical acceleration)",
    family="events",
    segments=("trunk",),
    requires=("acc",),
    optional=("gyr",),
    params=PARAMS,
    outputs=("initial_contact",),
    help="Initial contacts at the upward peaks of the lower back's low-passed vertical "
    "acceleration, one per step where it is periodic; sides from the trunk's roll and yaw "
    "rates.",
    references=(
        "Zijlstra W, Hof AL (2003) Gait Posture 18:1-10",
        "Moe-Nilssen R, Helbostad JL (2004) J Biomech 37:121-126 (step regularity)",
    ),
    priority=0,
)(detect)

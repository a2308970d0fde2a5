"""Turns from the trunk's heading: the yaw rate about the vertical, integrated over each turn.

After El-Gohary et al. (2014) and the Mobilise-D turn detection: the rotation rate about the
vertical (gyroscope projected on the gravity direction, :mod:`gaitscope.gait._trunk_frame`)
is low-passed at ``turn_filter_hz``; a turn is a stretch where its magnitude exceeds
``peak_rate_dps``, widened to where it falls below ``edge_rate_dps``; neighbouring stretches
turning the same way and less than ``merge_s`` apart are one turn. A turn is kept when its
angle (the integrated rate) reaches ``min_angle_deg`` and it lasts at most ``max_duration_s``.
The angle is signed: positive clockwise seen from above (a right turn). A trunk unit whose
accelerometer is not used (a ``wrong_unit`` flag) turns about the axis its gyroscope turns
fastest about (:mod:`gaitscope.gait.turns.gyro_vertical`).
"""

from __future__ import annotations

from typing import Any

import numpy as np
from numba import njit

from gaitscope.gait._registry import register
from gaitscope.gait._signal import (
    ONE_CALL_SAMPLES,
    smooth_lowpass,
    smooth_lowpass_finite,
    smooth_lowpass_plan,
)
from gaitscope.gait._trunk_frame import trunk_frame
from gaitscope.gait._types import FloatArray, GaitUnit, Turn
from gaitscope.gait.turns.gyro_vertical import gyro_yaw_rate
from gaitscope.params import ParamSpec

PARAMS = (
    ParamSpec(
        name="turn_filter_hz", label="Turn filter", default=1.5, min=0.1, max=10.0, unit="Hz",
        help="Low-pass cut-off of the yaw rate (removes the trunk's rotation within a step).",
    ),
    ParamSpec(
        name="peak_rate_dps", label="Turning rate", default=15.0, min=1.0, max=500.0,
        unit="deg/s", help="Yaw rate a turn must exceed.",
    ),
    ParamSpec(
        name="edge_rate_dps", label="Turn edges", default=5.0, min=0.0, max=200.0,
        unit="deg/s", help="Yaw rate below which a turn starts and ends.",
    ),
    ParamSpec(
        name="merge_s", label="Merge gap", default=0.5, min=0.0, max=5.0, unit="s",
        help="Turns in the same direction closer than this are one turn.",
    ),
    ParamSpec(
        name="min_angle_deg", label="Smallest turn", default=45.0, min=5.0, max=720.0,
        unit="deg", help="Smallest turning angle reported as a turn.",
    ),
    ParamSpec(
        name="max_duration_s", label="Longest turn", default=10.0, min=0.5, max=60.0, unit="s",
        help="Longer rotations are not walking turns.",
    ),
)  # fmt: skip


@njit(cache=True, nogil=True)
def _widen(rate: np.ndarray, slow: np.ndarray, a: int, b: int) -> tuple[int, int]:
    """Widen the run ``a:b`` while the rate keeps its sign and is not slow."""
    sign = np.sign(rate[a])
    while a > 0 and not slow[a - 1] and np.sign(rate[a - 1]) == sign:
        a -= 1
    while b < rate.shape[0] and not slow[b] and np.sign(rate[b]) == sign:
        b += 1
    return a, b


@njit(cache=True, nogil=True)
def _spans(
    rate: FloatArray, time: FloatArray, peak: float, edge: float, merge_s: float
) -> tuple[np.ndarray, np.ndarray]:
    """(start, stop) of each turn candidate (stop exclusive): every run of samples faster
    than ``peak``, widened while the rate keeps its sign and is not below ``edge``; a run
    turning the way of the previous span and starting at most ``merge_s`` after its end joins
    it."""
    n = rate.shape[0]
    slow = np.empty(n, dtype=np.bool_)
    for i in range(n):
        slow[i] = abs(rate[i]) < edge
    starts = np.empty(n, dtype=np.int64)
    stops = np.empty(n, dtype=np.int64)
    m = 0
    i = 0
    while i < n:
        if not abs(rate[i]) > peak:
            i += 1
            continue
        a0 = i
        while i < n and abs(rate[i]) > peak:
            i += 1
        a, b = _widen(rate, slow, a0, i)
        if (
            m > 0
            and np.sign(rate[starts[m - 1]]) == np.sign(rate[a0])
            and time[a] - time[stops[m - 1] - 1] <= merge_s
        ):
            stops[m - 1] = max(stops[m - 1], b)
        else:
            starts[m], stops[m] = a, b
            m += 1
    return starts[:m], stops[:m]


@njit(cache=True, nogil=True)
def _turned(rate: FloatArray, time: FloatArray, fs: float) -> FloatArray:
    """(N + 1,) the rate integrated from the first sample (deg): ``turned[k]`` is the sum of
    ``rate[i]·dt[i]`` for ``i < k`` (``dt`` the time to the next sample, a nominal period after
    the last), summed in sample order."""
    n = rate.shape[0]
    out = np.empty(n + 1)
    out[0] = 0.0
    for i in range(n):
        dt = time[i + 1] - time[i] if i + 1 < n else (time[n - 1] + 1.0 / fs) - time[n - 1]
        step = rate[i] * dt
        out[i + 1] = step if i == 0 else out[i] + step
    return out


@njit(cache=True, nogil=True)
def _kept_spans(
    rate: FloatArray, time: FloatArray, turned: FloatArray, starts: np.ndarray,
    stops: np.ndarray, min_angle: float, max_duration: float,
) -> tuple[np.ndarray, FloatArray, FloatArray]:  # fmt: skip
    """The spans that are turns (an angle ``turned[stop] - turned[start]`` of at least
    ``min_angle`` in magnitude, a duration ``time[stop - 1] - time[start]`` of at most
    ``max_duration``), their angles and their peak rates (the largest ``|rate|`` of the span,
    NaN when it holds a NaN, as ``np.max`` takes it), in one pass (a turn is one in a dozen
    spans). Units as the caller's: ``rate`` in deg/s, ``turned`` and ``min_angle`` in deg,
    ``time`` and ``max_duration`` in s; the angles in deg and the peaks in deg/s."""
    m = starts.shape[0]
    kept = np.empty(m, dtype=np.int64)
    angles = np.empty(m)
    peaks = np.empty(m)
    k = 0
    for j in range(m):
        a, b = starts[j], stops[j]
        angle = turned[b] - turned[a]
        if not (abs(angle) >= min_angle and time[b - 1] - time[a] <= max_duration):
            continue
        peak = abs(rate[a])
        for i in range(a + 1, b):
            v = abs(rate[i])
            if np.isnan(v) or np.isnan(peak):
                peak = np.nan
            elif v > peak:
                peak = v
        kept[k], angles[k], peaks[k] = j, angle, peak
        k += 1
    return kept[:k], angles[:k], peaks[:k]


@njit(cache=True, nogil=True)
def _turns_kernel(
    yaw: FloatArray, time: FloatArray, q: int, c: FloatArray, pad: int, peak_rate: float,
    edge_rate: float, merge_s: float, fs: float, min_angle: float, max_duration: float,
) -> tuple[bool, np.ndarray, np.ndarray, np.ndarray, FloatArray, FloatArray]:  # fmt: skip
    """The turn rate's smooth low-pass, :func:`_spans`, :func:`_turned` and
    :func:`_kept_spans` in one call (:func:`detect_turns`): ``(True, starts, stops, kept,
    angles, peaks)``, or ``False`` first when a yaw rate is not finite (bridged by the
    caller)."""
    done, rate = smooth_lowpass_finite(yaw, q, c, pad)
    none = np.zeros(0, np.int64)
    if not done:
        return False, none, none, none, np.zeros(0), np.zeros(0)
    starts, stops = _spans(rate, time, peak_rate, edge_rate, merge_s)
    if not starts.shape[0]:
        return True, starts, stops, none, np.zeros(0), np.zeros(0)
    turned = _turned(rate, time, fs)
    kept, angles, peaks = _kept_spans(rate, time, turned, starts, stops, min_angle, max_duration)
    return True, starts, stops, kept, angles, peaks


def detect_turns(unit: GaitUnit, params: dict[str, Any]) -> list[Turn]:
    """Turns of the walker from one trunk unit (see the module docstring)."""
    if unit.has("acc", ("x", "y", "z")):
        frame_yaw = trunk_frame(unit).yaw_rate
    elif unit.has("gyr", ("x", "y", "z")):  # no accelerometer: the gyroscope's own vertical
        frame_yaw = gyro_yaw_rate(unit, params["turn_filter_hz"], params["peak_rate_dps"])
    else:
        return []
    if frame_yaw is None:
        return []
    spans = (
        float(params["peak_rate_dps"]),
        float(params["edge_rate_dps"]),
        float(params["merge_s"]),
    )
    kept_if = (float(params["min_angle_deg"]), float(params["max_duration_s"]))
    yaw, time = np.ascontiguousarray(frame_yaw), unit.time
    done = False
    if yaw.shape[0] <= ONE_CALL_SAMPLES:
        done, starts, stops, kept, angles, peaks = _turns_kernel(
            yaw, time, *smooth_lowpass_plan(yaw.shape[0], params["turn_filter_hz"], unit.fs),
            *spans, float(unit.fs), *kept_if,
        )  # fmt: skip
    if not done:  # a rate not finite (bridged by the low-pass) or a long one: kernel by kernel
        rate = smooth_lowpass(frame_yaw, params["turn_filter_hz"], unit.fs)
        starts, stops = _spans(rate, time, *spans)
        if not starts.shape[0]:
            return []
        turned = _turned(rate, time, float(unit.fs))
        kept, angles, peaks = _kept_spans(rate, time, turned, starts, stops, *kept_if)
    if not starts.shape[0]:
        return []
    turns = []
    for k, angle, peak in zip(kept.tolist(), angles.tolist(), peaks.tolist(), strict=True):
        a, b = int(starts[k]), int(stops[k])
        turns.append(
            Turn(float(unit.time[a]), float(unit.time[b - 1]), angle, peak, unit.unit,
                 "trunk_turns")
        )  # fmt: skip
    return turns


register(
    name="trunk_turns",
    label="Turns (trunk heading)",
    family="turns",
    segments=("trunk",),
    requires=("gyr",),
    params=PARAMS,
    outputs=("turns",),
    help="Turns where the trunk's rotation rate about the vertical stays high, with their "
    "duration and integrated angle (the vertical from the accelerometer, or without it the "
    "axis the gyroscope turns about).",
    references=(
        "El-Gohary M et al. (2014) Sensors 14:356-369",
        "Pham MH et al. (2017) Front Neurol 8:135",
    ),
)(detect_turns)

"""Shank gyroscope events: mid-swing, initial and final contact from the sagittal rate.

The shank's medio-lateral angular rate (gyroscope Y, positive when the foot swings forward)
has one large positive wave per stride: the swing. Its maximum is mid-swing; the minimum just
before it is the final contact (toe off); the swing ends when the rate falls through zero as
the heel reaches the floor, and the heel strike itself starts a sharp transient on the shank's
accelerometer a few tens of milliseconds later (Aminian et al. 2002,
Salarian et al. 2004 for the rate; Trojaniello et al. 2014 for slow and impaired gait).

Contact definitions (what the times mean):

* **initial contact** — the onset of the heel-strike transient: the sagittal acceleration
  (body X and Z, g) is high-passed at ``impact_filter_hz`` and its power low-passed at
  ``impact_envelope_hz`` (the envelope's square); in the window from
  ``impact_before_s`` before to ``impact_after_s`` after the swing's falling zero crossing,
  the contact is where that envelope last rises through ``impact_fraction`` of the window's
  peak before the peak (a threshold crossing, interpolated between samples; the window's
  start when the envelope is already above that level there, never extrapolated before it).
  It marks the start of the impact, and works for soft, flat-foot landings whose peak is ill
  defined. Without an accelerometer, or when the peak stays
  below ``min_impact_g``, the first local minimum of the rate below zero after the crossing
  (low-passed at ``contact_filter_hz``);
* **final contact** — the minimum of the rate (low-passed at ``contact_filter_hz``) in the
  ``preswing_s`` before the swing starts;
* **mid-swing** — the maximum of the rate low-passed at ``swing_filter_hz``.

A swing counts only when its peak reaches ``min_swing_peak_dps`` and it lasts between
``min_swing_s`` and ``max_swing_s``: standing, sitting and small leg movements give none.
Which swings make walking is decided later, per stride (the stride builder and the bout
detector). A unit whose walking rate has the shape of a reversed one (long forward waves,
short fast backward ones: worn the other way round, or a wrong axis sign in its device
description; :mod:`~gaitscope.gait.events._swing_direction`) gives no events and says so.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from gaitscope._words import counted
from gaitscope.gait._registry import register
from gaitscope.gait._signal import fill_gaps, interp_time, lowpass, lowpass_many
from gaitscope.gait._types import Events, FloatArray, GaitUnit
from gaitscope.gait.events._shank_kernel import high_band_power, swing_events
from gaitscope.gait.events._swing_direction import reversed_note
from gaitscope.params import ParamSpec

#: How long after the swing's zero crossing the rate's minimum is searched without an impact.
FALLBACK_S = 0.4

PARAMS = (
    ParamSpec(
        name="swing_filter_hz", label="Swing filter", default=5.0, min=1.0, max=20.0, unit="Hz",
        help="Low-pass cut-off for finding the swings and their mid-swing peaks.",
    ),
    ParamSpec(
        name="contact_filter_hz", label="Contact filter", default=15.0, min=2.0, max=60.0,
        unit="Hz", help="Low-pass cut-off of the rate whose minima mark toe off (and heel strike "
        "when there is no impact).",
    ),
    ParamSpec(
        name="min_swing_peak_dps", label="Smallest swing peak", default=40.0, min=5.0,
        max=1000.0, unit="deg/s", help="Smallest mid-swing rate that counts as a step; lower it "
        "for very small, shuffling steps.",
    ),
    ParamSpec(
        name="min_swing_s", label="Shortest swing", default=0.15, min=0.02, max=1.0, unit="s",
        help="Shortest forward rotation of the shank that counts as a swing.",
    ),
    ParamSpec(
        name="max_swing_s", label="Longest swing", default=1.5, min=0.2, max=5.0, unit="s",
        help="Longest forward rotation that counts as a swing (slower ones are not steps).",
    ),
    ParamSpec(
        name="preswing_s", label="Toe-off window", default=0.4, min=0.05, max=1.5, unit="s",
        help="How long before the swing starts to look for the toe-off minimum.",
    ),
    ParamSpec(
        name="impact_before_s", label="Impact window before", default=0.03, min=0.0, max=0.3,
        unit="s", help="Start of the heel-strike search, before the swing's zero crossing.",
    ),
    ParamSpec(
        name="impact_after_s", label="Impact window after", default=0.2, min=0.02, max=0.6,
        unit="s", help="End of the heel-strike search, after the swing's zero crossing.",
    ),
    ParamSpec(
        name="impact_filter_hz", label="Impact filter", default=10.0, min=2.0, max=60.0,
        unit="Hz", help="High-pass cut-off that isolates the heel-strike transient.",
    ),
    ParamSpec(
        name="impact_envelope_hz", label="Impact envelope", default=15.0, min=2.0, max=100.0,
        unit="Hz", help="Low-pass cut-off of the transient's power (its envelope).",
    ),
    ParamSpec(
        name="impact_fraction", label="Impact onset", default=0.5, min=0.05, max=0.95,
        help="Share of the envelope's peak whose crossing marks the contact.",
    ),
    ParamSpec(
        name="min_impact_g", label="Smallest impact", default=0.3, min=0.0, max=20.0, unit="g",
        help="Smallest heel-strike transient; below it the contact comes from the rate's "
        "minimum.",
    ),
)  # fmt: skip


def _times(unit: GaitUnit, positions: FloatArray) -> FloatArray:
    out = interp_time(unit.time, positions)
    out[~np.isfinite(positions)] = np.nan
    return out


def _impact_axes(unit: GaitUnit, cutoff_hz: float) -> list[FloatArray]:
    """The sagittal acceleration axes (X and Z, g, gaps bridged) the impact envelope is made
    of: those the unit has with a finite value (none when the high-pass is above Nyquist)."""
    if cutoff_hz >= unit.fs / 2:
        return []
    axes = [
        a for a in ("x", "z") if unit.has("acc", (a,)) and np.isfinite(unit.axis("acc", a)).any()
    ]
    return [fill_gaps(unit.axis("acc", a)) for a in axes]


def _impact_magnitude(
    unit: GaitUnit, axes: list[FloatArray], lows: list[FloatArray], envelope_hz: float
) -> FloatArray | None:
    """Envelope (g) of the high-passed sagittal acceleration: the square root of the
    low-passed power of ``axes`` minus their low-passed ``lows``, or None without them."""
    if not axes:
        return None
    both = len(axes) == 2
    power = high_band_power(axes[0], lows[0], axes[-1], lows[-1], both)
    if envelope_hz < unit.fs / 2:
        power = np.maximum(lowpass(power, envelope_hz, unit.fs), 0.0)
    return np.sqrt(power)


def _no_swing_note(label: str, swing: FloatArray, least_dps: float) -> str:
    """``Right Shank: no swing of at least 40 deg/s (its fastest forward rate is 6.2 deg/s;
    walking swings a shank at 150–500 deg/s)``: the fastest rate tells no walking from a
    gyroscope whose unit is not deg/s (rad/s read as deg/s is 57 times too small)."""
    finite = swing[np.isfinite(swing)]
    if finite.shape[0] == 0:
        return f"{label}: no swing of at least {least_dps:g} deg/s"
    fastest = max(float(finite.max()), 0.0)  # a rate never forward says 0
    return (f"{label}: no swing of at least {least_dps:g} deg/s (its fastest forward rate is "
            f"{fastest:.3g} deg/s; walking swings a shank at 150–500 deg/s)")  # fmt: skip


def _no_swing_of_length_note(
    label: str, swing: FloatArray, fs: float, least_dps: float, lengths_n: tuple[int, int]
) -> str | None:
    """``Right Shank: no swing lasting 0.1–0.25 s (min_swing_s, max_swing_s): its 31 forward
    swings of at least 40 deg/s last 0.34–0.45 s (31 longer)`` when the swings fast enough
    were all refused for their length (the kernel's rule, in samples); None when none was
    fast enough (then the speed is what refused them)."""
    positive = np.concatenate(([False], swing > 0.0, [False]))
    edges = np.flatnonzero(np.diff(positive.astype(np.int8)))
    starts, stops = edges[0::2], edges[1::2]
    if starts.shape[0] == 0:
        return None
    fast = np.fmax.reduceat(np.where(np.isfinite(swing), swing, 0.0), starts) >= least_dps
    if not fast.any():
        return None
    lengths = (stops - starts)[fast]
    shortest, longest = lengths_n
    n_short, n_long = int((lengths < shortest).sum()), int((lengths > longest).sum())
    which = ", ".join(f"{n} {word}" for n, word in ((n_long, "longer"), (n_short, "shorter")) if n)
    return (
        f"{label}: no swing lasting {shortest / fs:.3g}–{longest / fs:.3g} s (min_swing_s, "
        f"max_swing_s): its {counted(int(fast.sum()), 'forward swing')} of at least "
        f"{least_dps:g} deg/s last {lengths.min() / fs:.3g}–{lengths.max() / fs:.3g} s ({which})"
    )


def _no_events(unit: GaitUnit, params: dict[str, Any], why: str) -> Events:
    empty = np.zeros(0)
    return Events(
        unit=unit.unit, side=unit.side, algorithm="shank_gyro", params=dict(params),
        times={"initial_contact": empty, "final_contact": empty, "mid_swing": empty},
        strength={"mid_swing": empty}, warnings=(why,),
    )  # fmt: skip


def detect(unit: GaitUnit, params: dict[str, Any]) -> Events:
    """Shank events of one unit (see the module docstring for the definitions)."""
    fs = unit.fs
    rate = fill_gaps(unit.axis("gyr", "y"))
    axes = _impact_axes(unit, params["impact_filter_hz"])
    swing, contact, *lows = lowpass_many(
        [rate, rate, *axes],
        [params["swing_filter_hz"], params["contact_filter_hz"]]
        + [params["impact_filter_hz"]] * len(axes),
        fs,
    )
    reversed_rate = reversed_note(unit.label, swing, fs)
    if reversed_rate is not None:
        return _no_events(unit, params, reversed_rate)
    impact = _impact_magnitude(unit, axes, lows, params["impact_envelope_hz"])
    lengths_n = (
        max(1, round(params["min_swing_s"] * fs)),
        max(2, round(params["max_swing_s"] * fs)),
    )
    rows = swing_events(
        swing, contact, impact if impact is not None else np.zeros(1), impact is not None,
        params["min_swing_peak_dps"], *lengths_n, max(1, round(params["preswing_s"] * fs)),
        round(params["impact_before_s"] * fs), max(1, round(params["impact_after_s"] * fs)),
        params["min_impact_g"], params["impact_fraction"], max(1, round(FALLBACK_S * fs)),
    )  # fmt: skip
    fc, ms, ic = (_times(unit, rows[:, j]) for j in (0, 1, 3))
    warnings = []
    if rows.shape[0] == 0:
        least = params["min_swing_peak_dps"]
        warnings.append(
            _no_swing_of_length_note(unit.label, swing, fs, least, lengths_n)
            or _no_swing_note(unit.label, swing, least)
        )
    return Events(
        unit=unit.unit,
        side=unit.side,
        algorithm="shank_gyro",
        params=dict(params),
        times={
            "initial_contact": np.sort(ic[np.isfinite(ic)]),
            "final_contact": np.sort(fc[np.isfinite(fc)]),
            "mid_swing": ms,
        },
        strength={"mid_swing": rows[:, 4].copy()},
        warnings=tuple(warnings),
    )


register(
    name="shank_gyro",
    label="Shank gyroscope events",
    family="events",
    segments=("shank",),
    requires=("gyr",),
    optional=("acc",),
    params=PARAMS,
    outputs=("initial_contact", "final_contact", "mid_swing"),
    help="Mid-swing peaks of the shank's sagittal rate, toe off at the minimum before each "
    "swing and heel strike at the onset of the impact transient on the accelerometer after it "
    "(or the rate's minimum without one).",
    references=(
        "Aminian K et al. (2002) J Biomech 35:689-699",
        "Salarian A et al. (2004) IEEE Trans Biomed Eng 51:1434-1443",
        "Trojaniello D et al. (2014) J NeuroEng Rehabil 11:152",
    ),
    priority=30,
)(detect)

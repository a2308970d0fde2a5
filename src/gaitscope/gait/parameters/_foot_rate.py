"""The lowest sampling rate at which a foot IMU's per-stride trajectory is reported.

The zero-velocity integration needs the foot's acceleration between two mid-stances; a
sensor that reads its samples at single instants (no anti-aliasing filter, the common case)
misses or catches the brief heel-strike and push-off transients by chance at low rates, and
each stride's velocity, hence its length, comes out wrong by tens of centimetres — while the
stride times, from the slow swing rotation, stay right. On gaitmap's foot IMUs resampled
(``benchmarks/gait_foot_rates.py``, VALIDATION.md "Foot trajectory at low sampling rates")
the per-stride stride length meets the criterion (MAE ≤ 5 cm, no stride off by more than
20 cm, on every phase of the resampling) from :data:`MIN_RATE_HZ` up, and misses it below
(20 Hz: MAE 25 cm, single strides up to 86 cm off); integrating the samples on a finer grid
(a cubic spline, a higher-order orientation step) does not recover what point samples never
held. A sensor that averages over its sampling period keeps the velocity (same script:
20 Hz averaged, MAE 4 cm): only then may ``min_sampling_rate_hz`` be lowered.
"""

from __future__ import annotations

#: Below this nominal rate (Hz) the per-stride foot trajectory is withheld (see above).
MIN_RATE_HZ = 100.0

#: What is withheld, in the note's words.
WITHHELD = ("stride length, gait speed, foot clearance, turning angle, lateral excursion, "
            "foot-strike and toe-off angles and the foot pitch curve")  # fmt: skip


def low_rate_note(unit_label: str, fs: float, min_rate_hz: float) -> str | None:
    """The note withholding the unit's per-stride trajectory when its nominal rate ``fs``
    (Hz) is below ``min_rate_hz``, else None."""
    if not fs < min_rate_hz:
        return None
    return (f"{unit_label}: sampled at {fs:g} Hz, below the {min_rate_hz:g} Hz the foot "
            f"trajectory needs, so its {WITHHELD} are not reported (at this rate single "
            "strides' lengths are tens of centimetres off; the stride times are kept)")  # fmt: skip

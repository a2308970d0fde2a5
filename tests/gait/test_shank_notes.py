"""What the shank detector says when it finds no swing: the rule that refused them (their
speed, or their length) with the numbers that show it."""

from __future__ import annotations

import numpy as np

from gaitscope.gait.events.shank_gyro import _no_swing_of_length_note

FS = 100.0


def _swings(lengths_s: list[float], peak_dps: float) -> np.ndarray:
    """Half-sine forward swings of ``lengths_s`` and ``peak_dps``, 0.6 s backward between."""
    parts = []
    for length in lengths_s:
        n = round(length * FS)
        parts.append(peak_dps * np.sin(np.pi * (np.arange(n) + 0.5) / n))
        parts.append(np.full(round(0.6 * FS), -30.0))
    return np.concatenate(parts)


def test_fast_swings_refused_for_their_length_are_counted_by_which_bound() -> None:
    swing = _swings([0.40, 0.42, 0.08], 200.0)  # two too long, one too short for 0.15-0.30 s
    note = _no_swing_of_length_note("Right Shank", swing, FS, 40.0, (15, 30))
    assert note == (
        "Right Shank: no swing lasting 0.15–0.3 s (min_swing_s, max_swing_s): its 3 forward "
        "swings of at least 40 deg/s last 0.08–0.42 s (2 longer, 1 shorter)"
    )


def test_slow_swings_are_left_to_the_speed_note() -> None:
    assert _no_swing_of_length_note("L", _swings([0.4, 0.4], 20.0), FS, 40.0, (15, 30)) is None
    assert _no_swing_of_length_note("L", np.full(300, -5.0), FS, 40.0, (15, 30)) is None

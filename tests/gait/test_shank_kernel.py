"""The shank kernel's initial contact on hand-made envelopes: where the impact's onset is."""

from __future__ import annotations

import numpy as np

from gaitscope.gait.events._shank_kernel import swing_events

N = 200
LO_N, HI_N = 4, 20


def _swing() -> np.ndarray:
    """One forward swing over samples 50–99 (peak 100 deg/s) falling through zero at 99.5."""
    swing = np.full(N, -10.0)
    swing[50:99] = 100.0
    swing[99] = 10.0  # 10 → −10: the falling crossing is at 99.5, its window 95–119
    return swing


def _contact(impact: np.ndarray) -> float:
    swing = _swing()
    rows = swing_events(swing, swing, impact, True, 40.0, 10, 100, 20, LO_N, HI_N, 0.3, 0.5, 40)
    assert rows.shape == (1, 6) and rows[0, 2] == 99.5
    return float(rows[0, 3])


def test_an_onset_inside_the_window_is_the_interpolated_crossing() -> None:
    impact = np.zeros(N)
    impact[96:106] = np.arange(1, 11) / 10.0  # 0.1 at 96 … 1.0 g at 105: half of it at 100
    impact[106:] = 0.2
    assert abs(_contact(impact) - 100.0) < 1e-12


def test_an_envelope_above_the_level_at_the_window_start_gives_the_start() -> None:
    """The envelope is already at 0.635 g (over half its 1 g peak) when the window opens at
    sample 95 and creeps up by 0.001 g a sample: the crossing is not in the window, and the
    straight line through samples 94 and 95 would put the contact 134 samples before 94 (at
    −40, before the recording); the contact is the window's start, 95."""
    impact = np.zeros(N)
    impact[60:101] = 0.6 + 0.001 * np.arange(41)  # 0.6 g at 60 … 0.64 g at 100
    impact[101:106] = np.linspace(0.7, 1.0, 5)
    impact[106:] = 0.2
    assert _contact(impact) == 95.0

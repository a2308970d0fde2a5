"""Why a stride is not in a walking bout, with the digits that show why."""

from __future__ import annotations

import pytest

from gaitscope.gait.bouts.walking import _time_beyond


@pytest.mark.parametrize(
    ("duration", "expected"),
    [
        (0.498, "stride time 0.498 s, below 0.5 s (not walking)"),  # 0.50 at two decimals
        (0.4999, "stride time 0.4999 s, below 0.5 s (not walking)"),  # 0.500 at three digits
        (3.0004, "stride time 3.0004 s, above 3 s (not walking)"),
        (0.21, "stride time 0.21 s, below 0.5 s (not walking)"),
        (4.567, "stride time 4.57 s, above 3 s (not walking)"),
    ],
)
def test_a_stride_time_refused_is_shown_apart_from_its_bound(
    duration: float, expected: str
) -> None:
    assert _time_beyond(duration, 0.5, 3.0) == expected

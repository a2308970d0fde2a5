"""The walker's turns are those overlapping walking, clipped to it: the one-pass search
(``_walker_turns._walking_reach``) gives what the NumPy statement of the rule gives, on random
turns, bouts and strides (excluded ones, NaN contacts, none at all)."""

from __future__ import annotations

import dataclasses

import numpy as np

from gaitscope.gait._types import Bout, StrideFrame, Turn
from gaitscope.gait._walker_turns import walking_turns


def _oracle(turns: list[Turn], strides: StrideFrame, bouts: list[Bout]) -> list[Turn]:
    """The rule as NumPy statements: the spans overlapping each turn, their extremes."""
    measured = ~strides.excluded
    lo = np.concatenate([[b.start_s for b in bouts], strides.ic[measured]]).astype(np.float64)
    hi = np.concatenate([[b.end_s for b in bouts], strides.next_ic[measured]]).astype(np.float64)
    out = []
    for turn in turns:
        hit = (lo < turn.end_s) & (hi > turn.start_s)
        if not hit.any():
            continue
        start = max(turn.start_s, float(lo[hit].min()))
        end = min(turn.end_s, float(hi[hit].max()))
        out.append(dataclasses.replace(turn, start_s=start, end_s=end))
    return out


def _strides(rng: np.random.Generator, n: int) -> StrideFrame:
    ic = np.sort(rng.uniform(0.0, 100.0, n))
    next_ic = ic + rng.uniform(0.8, 1.6, n)
    if n:
        ic[rng.random(n) < 0.1] = np.nan
        next_ic[rng.random(n) < 0.1] = np.nan
    nan = np.full(n, np.nan)
    return StrideFrame(
        side=np.where(rng.random(n) < 0.5, "left", "right"), ic=ic, fc=nan, next_ic=next_ic,
        mid_swing=nan, opposite_ic=nan, opposite_fc=nan, excluded=rng.random(n) < 0.3,
        reason=np.full(n, ""), source=np.full(n, "x"), bout=np.full(n, -1),
        turning=np.zeros(n, dtype=bool),
    )  # fmt: skip


def test_walking_turns_equal_the_numpy_statement_of_the_rule() -> None:
    rng = np.random.default_rng(11)
    cases = 0
    for _ in range(300):
        strides = _strides(rng, int(rng.integers(0, 60)))
        starts = np.sort(rng.uniform(0.0, 100.0, int(rng.integers(0, 5))))
        bouts = [Bout(float(a), float(a + rng.uniform(1.0, 20.0))) for a in starts]
        turns = [
            Turn(float(a), float(a + rng.uniform(0.0, 6.0)), float(rng.normal(0, 90)), 50.0,
                 "lower_back", "trunk_turns")
            for a in rng.uniform(-5.0, 105.0, int(rng.integers(0, 12)))
        ]  # fmt: skip
        if turns and rng.random() < 0.1:
            turns[0] = dataclasses.replace(turns[0], start_s=float("nan"))
        got, want = walking_turns(turns, strides, bouts), _oracle(turns, strides, bouts)
        assert got == want
        cases += len(want)
    assert cases > 300  # turns kept, clipped or not

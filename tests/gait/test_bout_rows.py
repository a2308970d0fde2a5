"""Writing a bout detector's output into the stride table, against the NumPy statements."""

from __future__ import annotations

import numpy as np
import pytest

from gaitscope.gait._bout_rows import apply_bouts
from gaitscope.gait._types import Bout, BoutOutput, StrideFrame


def _strides(rng: np.random.Generator, n: int) -> StrideFrame:
    ic = np.sort(np.round(rng.uniform(0.0, 100.0, n), 1))
    next_ic = ic + np.round(rng.uniform(0.5, 2.0, n), 1)
    excluded = rng.random(n) < 0.2
    reason = np.where(excluded, "gap", "").astype(object)
    return StrideFrame(
        side=np.full(n, "left"), source=np.full(n, "x"), ic=ic, fc=ic, next_ic=next_ic,
        mid_swing=ic, opposite_ic=ic, opposite_fc=ic, excluded=excluded, reason=reason,
        turning=np.zeros(n, dtype=bool), bout=np.where(rng.random(n) < 0.1, 7, -1),
    )  # fmt: skip


def _numpy_apply(strides: StrideFrame, out: BoutOutput) -> None:
    """The analysis's NumPy statements (before the kernel)."""
    if out.bouts:
        starts = np.array([b.start_s for b in out.bouts])
        ends = np.array([b.end_s for b in out.bouts])
        k = np.searchsorted(starts, strides.ic + 1e-9, side="right") - 1
        inside = (k >= 0) & (strides.next_ic <= ends[np.maximum(k, 0)] + 1e-9)
        strides.bout[inside & ~strides.excluded] = k[inside & ~strides.excluded]
    outside = (strides.bout < 0) & ~strides.excluded
    reasons = np.asarray(out.reasons, dtype=object)
    rows = np.flatnonzero(outside)
    given = reasons[rows[rows < reasons.shape[0]]].tolist()
    texts = [r if r else "not in a walking bout" for r in given]
    texts += ["not in a walking bout"] * (rows.shape[0] - len(given))
    if rows.shape[0]:
        strides.reason[rows] = np.array([*texts, None], dtype=object)[:-1]
        strides.excluded[rows] = True


def _copy(st: StrideFrame) -> StrideFrame:
    return StrideFrame(**{k: np.array(v, copy=True) for k, v in vars(st).items()})


@pytest.mark.parametrize("case", ["sorted", "none", "unsorted", "nan start", "short reasons"])
def test_bouts_are_written_as_the_numpy_statements_write_them(case: str) -> None:
    rng = np.random.default_rng(len(case))
    st = _strides(rng, 120)
    edges = np.sort(rng.uniform(0.0, 100.0, 16))
    bouts = [Bout(float(a), float(b)) for a, b in zip(edges[::2], edges[1::2], strict=True)]
    bouts.append(Bout(float(st.ic[40]) - 1e-9, float(st.next_ic[40])))  # on the slack's edge
    bouts.sort(key=lambda b: b.start_s)
    if case == "none":
        bouts = []
    elif case == "unsorted":
        bouts = bouts[::-1]
    elif case == "nan start":
        bouts[3] = Bout(float("nan"), 50.0)
    n_reasons = 60 if case == "short reasons" else 120
    reasons = np.where(rng.random(n_reasons) < 0.3, "stride time out", "").astype(object)
    out = BoutOutput(tuple(bouts), reasons)
    want, got = _copy(st), _copy(st)
    _numpy_apply(want, out)
    apply_bouts(got, out)
    for name in ("bout", "excluded", "reason"):
        assert np.array_equal(getattr(got, name), getattr(want, name)), name
    assert (want.bout == 7).any() and (want.reason == "not in a walking bout").any()
    if case in ("sorted", "short reasons"):
        assert (want.bout >= 0).sum() > (want.bout == 7).sum()

"""The strides of each walking bout: a bout detector's output written into the stride table
(each measured stride's bout, the reason of those left out of every bout)."""

from __future__ import annotations

import numpy as np
from numba import njit

from gaitscope.gait._types import BoutOutput, FloatArray, StrideFrame

#: The reason of a stride outside every bout whose detector gave none.
NOT_IN_A_BOUT = "not in a walking bout"


@njit(cache=True, nogil=True)
def _assign(
    starts: FloatArray, ends: FloatArray, ic: FloatArray, next_ic: FloatArray,
    excluded: np.ndarray, bout: np.ndarray,
) -> tuple[bool, np.ndarray]:  # fmt: skip
    """Set ``bout`` (in place) of each stride not ``excluded`` inside a bout — the latest
    starting by its start (1 ns of slack; ``np.searchsorted(starts, ic + 1e-9, "right")``)
    when it ends by that bout's end (1 ns of slack) — and give the rows still outside every
    bout and not excluded. Nothing set (False) when the starts do not increase or hold a
    NaN (a binary search's answer there is its own)."""
    m = starts.shape[0]
    for j in range(m):
        if starts[j] != starts[j] or (j > 0 and not starts[j - 1] <= starts[j]):
            return False, np.empty(0, dtype=np.int64)
    rows = np.empty(ic.shape[0], dtype=np.int64)
    n_rows = 0
    for r in range(ic.shape[0]):
        v = ic[r] + 1e-9
        k = m - 1 if v != v else np.searchsorted(starts, v, side="right") - 1  # NaN: last
        if not excluded[r] and k >= 0 and next_ic[r] <= ends[k] + 1e-9:
            bout[r] = k
        if bout[r] < 0 and not excluded[r]:
            rows[n_rows] = r
            n_rows += 1
    return True, rows[:n_rows]


def apply_bouts(strides: StrideFrame, out: BoutOutput) -> None:
    """Each measured stride's bout (its index in ``out.bouts``, which start in order) and, for
    the measured strides outside every bout, their exclusion with the detector's reason."""
    rows = None
    if out.bouts:
        starts = np.array([b.start_s for b in out.bouts])
        ends = np.array([b.end_s for b in out.bouts])
        assigned, found = _assign(
            starts, ends, strides.ic, strides.next_ic, strides.excluded, strides.bout
        )
        if assigned:
            rows = found
        else:  # bouts out of order: NumPy's search
            k = np.searchsorted(starts, strides.ic + 1e-9, side="right") - 1
            inside = (k >= 0) & (strides.next_ic <= ends[np.maximum(k, 0)] + 1e-9)
            strides.bout[inside & ~strides.excluded] = k[inside & ~strides.excluded]
    if rows is None:
        rows = np.flatnonzero((strides.bout < 0) & ~strides.excluded)
    reasons = np.asarray(out.reasons, dtype=object)
    given = reasons[rows[rows < reasons.shape[0]]].tolist()  # the detector's reason, if any
    texts = [r if r else NOT_IN_A_BOUT for r in given]
    texts += [NOT_IN_A_BOUT] * (rows.shape[0] - len(given))
    if rows.shape[0]:
        strides.reason[rows] = np.array([*texts, None], dtype=object)[:-1]
        strides.excluded[rows] = True

"""The bouts table of bouts of strides (one numba pass, ``bout_values``) holds what NumPy's
statements on the strides give, bit for bit, with the column types of a row-built table."""

from __future__ import annotations

from types import SimpleNamespace
from typing import Any

import numpy as np
import pytest

from gaitscope.gait._tables import bouts_table
from gaitscope.gait._types import StrideFrame


def _strides(rng: np.random.Generator, n: int, n_bouts: int) -> StrideFrame:
    ic = np.sort(rng.uniform(0.0, 600.0, n)).round(2)  # rounded: contacts shared, ties
    next_ic = ic + rng.choice([1.0, 1.1, 1.25], n)
    opposite = ic + 0.55
    opposite[rng.random(n) < 0.3] = np.nan
    ic[rng.random(n) < 0.03] = np.nan
    bout = rng.integers(-1, n_bouts, n)
    if n_bouts > 2:
        bout[bout == 1] = 2  # bout 1: no strides
        opposite[bout == 2] = np.nan  # bout 2: the other foot not seen
    nan = np.full(n, np.nan)
    return StrideFrame(
        side=rng.choice(["left", "right"], n), source=np.full(n, "trunk_acc@lower_back"),
        ic=ic, fc=nan, next_ic=next_ic, mid_swing=nan, opposite_ic=opposite, opposite_fc=nan,
        excluded=np.zeros(n, dtype=bool), reason=np.full(n, "", dtype=object),
        turning=rng.random(n) < 0.2, bout=bout,
    )  # fmt: skip


def _expected(strides: StrideFrame, bouts: list[Any], speed: np.ndarray | None) -> dict[str, list]:
    """The bouts' values from NumPy's statements, one bout at a time."""
    out: dict[str, list] = {}
    for k, b in enumerate(bouts):
        inside = strides.bout == k
        duration = np.nan
        if inside.any():
            duration = float(np.mean(strides.next_ic[inside] - strides.ic[inside]))
        v = np.nan
        if speed is not None and np.isfinite(speed[inside]).any():
            v = float(np.nanmean(speed[inside]))
        steps = np.nan
        if np.isfinite(strides.opposite_ic[inside]).any():
            every = np.concatenate(
                (strides.ic[inside], strides.next_ic[inside], strides.opposite_ic[inside])
            )
            steps = float(max(np.unique(every[np.isfinite(every)]).shape[0] - 1, 0))
        row = {
            "bout": k, "start_s": b.start_s, "end_s": b.end_s, "duration_s": b.end_s - b.start_s,
            "n_strides": int(inside.sum()), "n_steps": steps,
            "n_left": int((inside & (strides.side == "left")).sum()),
            "n_right": int((inside & (strides.side == "right")).sum()),
            "n_turning": int((inside & strides.turning).sum()),
            "cadence_spm": 120.0 / duration if duration > 0 else np.nan,
            "gait_speed_m_s": v, "distance_m": v * (b.end_s - b.start_s),
        }  # fmt: skip
        for name, value in row.items():
            out.setdefault(name, []).append(value)
    return out


@pytest.mark.parametrize(("n", "n_bouts"), [(1, 1), (9, 3), (40, 4), (400, 12), (9000, 30)])
def test_the_bouts_table_holds_numpys_values(n: int, n_bouts: int) -> None:
    rng = np.random.default_rng(n)
    strides = _strides(rng, n, n_bouts)
    bouts = [SimpleNamespace(start_s=10.0 * k, end_s=10.0 * k + 7.3) for k in range(n_bouts)]
    speed = rng.normal(1.2, 0.2, n)
    speed[rng.random(n) < 0.2] = np.nan
    speed[rng.random(n) < 0.02] = np.inf
    speed[strides.bout == 0] = np.nan  # bout 0: no speed
    for speeds in (speed, None):
        table = bouts_table(strides, tuple(bouts), {} if speeds is None else {"gait_speed": speeds})
        for name, values in _expected(strides, bouts, speeds).items():
            want = np.array(values)
            got = table[name]
            assert got.dtype == (np.int64 if want.dtype.kind == "i" else np.float64), name
            assert np.array_equal(got, want, equal_nan=True), (name, got, want)

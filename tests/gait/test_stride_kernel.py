"""The stride builder's kernel against the NumPy statements of what it computes."""

from __future__ import annotations

import numpy as np
import pytest

from gaitscope.gait._stride_kernel import merge_sides, side_strides

EDGE = 0.05
ALTERNATION = (0.15, 0.85)
NONE = np.zeros(0)
NO_COUNT = np.zeros(0, dtype=np.int64)


def _first_between(times: np.ndarray, lo: np.ndarray, hi: np.ndarray) -> np.ndarray:
    if times.shape[0] == 0:
        return np.full(lo.shape[0], np.nan)
    i = np.searchsorted(times, lo, side="right")
    found = times[np.minimum(i, times.shape[0] - 1)]
    return np.where((i < times.shape[0]) & (found < hi), found, np.nan)


def _any_between(count: np.ndarray, time: np.ndarray, lo: np.ndarray, hi: np.ndarray) -> np.ndarray:
    if count.shape[0] == 0:
        return np.zeros(lo.shape[0], dtype=bool)
    a = np.searchsorted(time, lo, side="left")
    b = np.searchsorted(time, hi, side="right")
    return count[b] - count[a] > 0


def _numpy_side(
    ic: np.ndarray, fc_all: np.ndarray, ms_all: np.ndarray, other: np.ndarray,
    o_fc: np.ndarray, o_ms: np.ndarray, time: np.ndarray, unusable: np.ndarray,
    saturated: np.ndarray, needs_fc: bool,
) -> tuple[tuple[np.ndarray, ...], np.ndarray]:  # fmt: skip
    """The stride builder's NumPy statements (before the kernel): columns and the first
    exclusion (0: none) in the builder's order."""
    lo, hi = ic[:-1], ic[1:]
    fc = _first_between(fc_all, lo, hi)
    code = np.zeros(lo.shape[0], dtype=np.int8)

    def flag(mask: np.ndarray, value: int) -> None:
        code[mask & (code == 0)] = value

    flag(_any_between(unusable, time, lo - EDGE, hi + EDGE), 1)
    flag(_any_between(saturated, time, np.where(np.isfinite(fc), fc, lo), hi), 2)
    oic = _first_between(other, lo, hi)
    span = hi - lo
    near = np.isfinite(_first_between(other, lo - span, hi + span))
    with np.errstate(divide="ignore", invalid="ignore"):
        frac = (oic - lo) / span
    apart = ~(np.isfinite(frac) & (frac >= ALTERNATION[0]) & (frac <= ALTERNATION[1]))
    inside = np.searchsorted(other, hi, side="left") - np.searchsorted(other, lo, side="right")
    apart |= inside > 1
    flag(near & apart, 3)
    if needs_fc:
        flag(~np.isfinite(fc), 4)
    flag(np.isfinite(_first_between(o_ms, np.where(np.isfinite(fc), fc, hi), hi)), 5)
    columns = (lo, fc, hi, _first_between(ms_all, lo, hi), oic, _first_between(o_fc, lo, hi))
    return columns, code


def _counts(mask: np.ndarray) -> np.ndarray:
    return np.concatenate(([0], np.cumsum(mask)))


def _case(seed: int) -> tuple[np.ndarray, ...]:
    rng = np.random.default_rng(seed)
    time = np.arange(3000) / 100.0
    ic = np.sort(rng.choice(time[10:-10], 40, replace=False))  # on samples, and between
    ic[::3] += 0.004
    other = np.sort(ic[:-1] + np.diff(ic) * rng.uniform(0.0, 1.0, 39))
    other = np.concatenate((other[:20], other[25:]))  # a stretch where the other side stops
    fc_all = np.sort(ic[:-1] + np.diff(ic) * rng.uniform(0.1, 0.9, 39))[rng.random(39) > 0.2]
    ms_all = np.sort(ic[:-1] + np.diff(ic) * rng.uniform(0.3, 1.2, 39))
    o_fc = np.sort(rng.uniform(0.0, 30.0, 30))
    o_ms = np.sort(np.concatenate((rng.uniform(0.0, 30.0, 15), ms_all[5:6])))  # one shared
    return time, ic, fc_all, ms_all, other, o_fc, o_ms


@pytest.mark.parametrize("seed", [1, 2, 3])
@pytest.mark.parametrize("needs_fc", [True, False])
def test_side_strides_are_the_builder_s_numpy_statements(seed: int, needs_fc: bool) -> None:
    time, ic, fc_all, ms_all, other, o_fc, o_ms = _case(seed)
    rng = np.random.default_rng(seed + 10)
    unusable = _counts(rng.random(time.shape[0]) > 0.995)
    saturated = _counts(rng.random(time.shape[0]) > 0.99)
    args = (ic, fc_all, ms_all, other, o_fc, o_ms, time, unusable, saturated)
    want_columns, want_code = _numpy_side(*args, needs_fc)
    columns, code = side_strides(*args, EDGE, ALTERNATION, needs_fc, 1)
    for got, want in zip(columns, want_columns, strict=True):
        assert np.array_equal(got, want, equal_nan=True)
    assert np.array_equal(code, want_code) and code.dtype == np.int8
    assert {1, 2, 3, 5} <= set(code.tolist())  # the case reaches each exclusion


def test_side_strides_without_other_events_masks_or_strides() -> None:
    time, ic, *_ = _case(4)
    args = (ic, NONE, NONE, NONE, NONE, NONE, time, NO_COUNT, NO_COUNT)
    columns, code = side_strides(*args, EDGE, ALTERNATION, True, 1)
    want_columns, want_code = _numpy_side(*args, True)
    assert np.isnan(columns[[1, 3, 4, 5]]).all()
    for got, want in zip(columns, want_columns, strict=True):
        assert np.array_equal(got, want, equal_nan=True)
    assert (code == 4).all() and np.array_equal(code, want_code)  # no final contact: 4
    for contacts in (ic[:1], NONE):  # one contact, none: no stride
        columns, code = side_strides(contacts, *args[1:], EDGE, ALTERNATION, True, 1)
        assert code.shape == (0,) and columns.shape == (6, 0)


def test_side_strides_ties_and_zero_length_strides() -> None:
    time = np.arange(200) / 20.0
    ic = np.array([1.0, 2.0, 2.0, 3.0, 4.0])  # a stride of no length (a repeated contact)
    other = np.array([1.0, 1.1, 2.0, 3.0, 3.5])  # on contacts (not strictly inside), early
    fc_all = np.array([2.0, 2.5, 3.5])
    unusable = _counts(time == 3.0)  # on the last strides' contact
    args = (ic, fc_all, fc_all, other, other, other, time, unusable, NO_COUNT)
    columns, code = side_strides(*args, EDGE, ALTERNATION, True, 1)
    want_columns, want_code = _numpy_side(*args, True)
    for got, want in zip(columns, want_columns, strict=True):
        assert np.array_equal(got, want, equal_nan=True)
    assert np.array_equal(code, want_code)
    assert code.tolist() == [3, 4, 1, 1]  # an empty stride has no final contact (nor its own)


def test_a_stride_holding_two_of_the_other_foot_s_contacts_does_not_alternate() -> None:
    """Left contacts each second but one stride of 2.2 s (a missed swing: 3 → 5.2 s) over
    which the right foot lands twice (3.5 and 4.6 s), its first at 23 % of the stride: the
    feet do not alternate, and at over twice the 1 s median stride it is a pause; a stride
    of 1.5 s with two right contacts (a spurious one) does not alternate either."""
    from gaitscope.gait._strides import PAUSED, _mark_pauses

    time = np.arange(1000) / 100.0
    ic = np.array([0.0, 1.0, 2.0, 3.0, 5.2, 6.2, 7.2, 8.7])
    other = np.array([0.5, 1.5, 2.5, 3.5, 4.6, 5.7, 6.7, 7.7, 8.0])
    args = (ic, NONE, NONE, other, NONE, NONE, time, NO_COUNT, NO_COUNT)
    cols, code = side_strides(*args, EDGE, ALTERNATION, False, 1)
    assert code.tolist() == [0, 0, 0, 3, 0, 0, 3]
    assert cols[4].tolist() == [0.5, 1.5, 2.5, 3.5, 5.7, 6.7, 7.7]  # the first inside
    _mark_pauses(cols, code, alone=False)
    assert code.tolist() == [0, 0, 0, PAUSED, 0, 0, 3]


def _sorted_together(
    a: np.ndarray, code_a: np.ndarray, b: np.ndarray, code_b: np.ndarray
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The stride builder's NumPy statements: the parts concatenated, in the order of a
    stable sort of their contacts."""
    cols = np.concatenate((a, b), axis=1)
    code = np.concatenate((code_a, code_b))
    part = np.repeat([0, 1], [a.shape[1], b.shape[1]])
    order = np.lexsort((cols[0],))
    return cols[:, order], code[order], part[order]


@pytest.mark.parametrize("sizes", [(0, 0), (0, 3), (4, 0), (1, 1), (30, 29), (200, 3)])
def test_two_sides_merge_in_a_stable_sort_s_order(sizes: tuple[int, int]) -> None:
    rng = np.random.default_rng(sum(sizes))
    parts = []
    for n in sizes:
        cols = rng.normal(size=(6, n))
        cols[0] = np.sort(np.round(rng.uniform(0.0, 10.0, n), 1))  # ties within and across
        parts.append((cols, rng.integers(0, 6, n).astype(np.int8)))
    (a, code_a), (b, code_b) = parts
    merged, cols, code, part = merge_sides(a, code_a, b, code_b)
    want_cols, want_code, want_part = _sorted_together(a, code_a, b, code_b)
    assert merged
    assert np.array_equal(cols, want_cols) and np.array_equal(code, want_code)
    assert np.array_equal(part, want_part) and code.dtype == np.int8
    if min(sizes) > 1:
        assert np.isin(cols[0, :20], b[0]).any() and np.isin(cols[0, :20], a[0]).any()


def test_sides_out_of_order_or_with_nan_are_not_merged() -> None:
    a = np.zeros((6, 3))
    a[0] = [1.0, 3.0, 2.0]
    b = np.zeros((6, 2))
    b[0] = [1.0, 2.0]
    code_a, code_b = np.zeros(3, dtype=np.int8), np.zeros(2, dtype=np.int8)
    assert not merge_sides(a, code_a, b, code_b)[0]
    assert not merge_sides(b, code_b, a, code_a)[0]
    b[0, 1] = np.nan
    assert not merge_sides(b, code_b, b, code_b)[0]
    b[0] = [np.nan, 1.0]
    assert not merge_sides(b, code_b, b, code_b)[0]


@pytest.mark.parametrize("nan", [False, True])
def test_the_builder_sorts_sides_it_cannot_merge(nan: bool) -> None:
    from gaitscope.gait._strides import _in_time_order

    rng = np.random.default_rng(3)
    a, b = rng.normal(size=(6, 7)), rng.normal(size=(6, 5))  # contacts in no order
    if nan:
        a[0].sort()
        b[0].sort()
        b[0, 2] = np.nan
    code_a, code_b = np.arange(7, dtype=np.int8) % 6, np.arange(5, dtype=np.int8)
    got = _in_time_order([(a, code_a), (b, code_b)])
    for g, w in zip(got, _sorted_together(a, code_a, b, code_b), strict=True):
        assert np.array_equal(g, w, equal_nan=True)
    # one side: sorted too when its contacts are out of order or hold a NaN (a plugin's
    # detector may give them so), as it is when they are in order
    cols, code, part = _in_time_order([(a, code_a)])
    want = np.lexsort((a[0],))
    assert np.array_equal(cols, a[:, want], equal_nan=True) and np.array_equal(code, code_a[want])
    assert np.array_equal(part, np.zeros(7))
    ordered = a[:, want] if not nan else a
    if not nan:
        cols, code, _ = _in_time_order([(ordered, code_a[want])])
        assert cols is ordered


def test_one_side_out_of_order_gives_its_strides_in_time_order() -> None:
    """A lone unit whose detector gave its contacts out of order: the stride table is in the
    contacts' time order, as the NumPy sort of the code before the kernels gave it."""
    from gaitscope.gait._registry import get_algorithm
    from gaitscope.gait._strides import SideSource, build_strides
    from gaitscope.gait._types import Events, GaitUnit

    fs, n = 100.0, 600
    t = np.arange(n) / fs
    unit = GaitUnit("left_shank", "Left Shank", "left", "shank", fs, t, gyr={"y": np.zeros(n)})
    ev = Events(
        unit="left_shank", side="left", algorithm="shank_gyro", params={},
        times={"initial_contact": np.array([1.0, 2.0, 1.5, 3.0]),
               "final_contact": np.array([1.2, 1.7, 2.3, 2.6])},
    )  # fmt: skip
    src = SideSource("left", ev, get_algorithm("shank_gyro"))
    st = build_strides({"left": src}, {"left_shank": unit})
    assert list(st.ic) == sorted(st.ic)
    assert (list(st.ic), list(st.next_ic)) == ([1.0, 1.5, 2.0], [2.0, 3.0, 1.5])


def test_a_mask_of_another_length_than_the_samples_is_refused() -> None:
    """The kernel reads a mask's running count by sample: a shorter one would be read past
    its end (the NumPy indexing before raised)."""
    from gaitscope.gait._registry import get_algorithm
    from gaitscope.gait._strides import SideSource, build_strides
    from gaitscope.gait._types import Events, GaitUnit

    fs, n = 100.0, 600
    t = np.arange(n) / fs
    short = np.zeros(300, dtype=bool)
    short[10] = True
    unit = GaitUnit("left_shank", "Left Shank", "left", "shank", fs, t,
                    gyr={"y": np.zeros(n)}, saturated={"gyr": short})  # fmt: skip
    ev = Events(unit="left_shank", side="left", algorithm="shank_gyro", params={},
                times={"initial_contact": np.array([1.0, 2.0, 3.0])})  # fmt: skip
    with pytest.raises(ValueError, match="a sample mask of shape"):
        build_strides({"left": SideSource("left", ev, get_algorithm("shank_gyro"))},
                      {"left_shank": unit})  # fmt: skip


def test_only_long_strides_whose_feet_do_not_alternate_are_pauses() -> None:
    from gaitscope.gait._stride_kernel import NOT_ALTERNATING, NOT_EXCLUDED
    from gaitscope.gait._strides import PAUSED, _mark_pauses

    ic = np.array([0.0, 1.0, 2.0, 3.0, 4.0, 9.0, 10.0])
    nxt = np.array([1.0, 2.0, 3.0, 4.0, 9.0, 10.0, 12.5])  # 5 s and 2.5 s against a median 1 s
    cols = np.zeros((6, 7))
    cols[0], cols[2] = ic, nxt
    code = np.array([0, 0, 0, NOT_ALTERNATING, NOT_ALTERNATING, 0, NOT_ALTERNATING], np.int8)
    _mark_pauses(cols, code, alone=False)
    assert list(code) == [0, 0, 0, NOT_ALTERNATING, PAUSED, 0, PAUSED]
    # a 5 s stride among two measured ones of 1 s: too few to know the side's median
    few = np.array([NOT_EXCLUDED, NOT_ALTERNATING, NOT_EXCLUDED], np.int8)
    _mark_pauses(cols[:, 3:6].copy(), few, alone=False)
    assert list(few) == [NOT_EXCLUDED, NOT_ALTERNATING, NOT_EXCLUDED]


def test_a_side_without_the_other_calls_its_long_measured_strides_pauses() -> None:
    """With no events of the other foot nothing can say the feet did not alternate: a
    measured stride of over 1.54 times the side's median is a pause (or a missed swing)."""
    from gaitscope.gait._stride_kernel import NO_FINAL_CONTACT, NOT_EXCLUDED
    from gaitscope.gait._strides import PAUSED_ALONE, _mark_pauses

    d = np.array([1.0, 1.0, 1.0, 1.0, 1.6, 1.0, 1.5, 2.5])  # against a median 1 s
    ic = np.concatenate(([0.0], np.cumsum(d)[:-1]))
    cols = np.zeros((6, d.shape[0]))
    cols[0], cols[2] = ic, ic + d
    code = np.array([0, 0, 0, 0, 0, 0, 0, NO_FINAL_CONTACT], np.int8)
    alone = code.copy()
    _mark_pauses(cols, alone, alone=True)
    # 1.5 s is not over 1.54 times 1 s; an already excluded stride keeps its reason
    assert list(alone) == [0, 0, 0, 0, PAUSED_ALONE, 0, 0, NO_FINAL_CONTACT]
    _mark_pauses(cols, code, alone=False)  # with the other side, measured strides stay
    assert list(code) == [NOT_EXCLUDED] * 7 + [NO_FINAL_CONTACT]


def _pauses_numpy(cols: np.ndarray, code: np.ndarray, alone: bool) -> np.ndarray:
    """The long-stride recoding as first written in NumPy (``_strides._mark_pauses``)."""
    from gaitscope.gait._stride_kernel import NOT_ALTERNATING, NOT_EXCLUDED
    from gaitscope.gait._strides import ALONE_PAUSE_FACTOR, PAUSE_FACTOR, PAUSED, PAUSED_ALONE

    code = code.copy()
    if not alone and not (code == NOT_ALTERNATING).any():
        return code
    duration = cols[2] - cols[0]
    measured = duration[code == NOT_EXCLUDED]
    if measured.shape[0] < 3:
        return code
    median = float(np.median(measured))
    code[(code == NOT_ALTERNATING) & (duration > PAUSE_FACTOR * median)] = PAUSED
    if alone:
        code[(code == NOT_EXCLUDED) & (duration > ALONE_PAUSE_FACTOR * median)] = PAUSED_ALONE
    return code


@pytest.mark.parametrize("alone", [False, True])
def test_the_pause_kernel_is_the_numpy_statements(alone: bool) -> None:
    """Random sides (0-40 strides, codes of every kind, durations tied or spread, a NaN
    contact among the measured in some): the kernel's recoding is NumPy's."""
    from gaitscope.gait._strides import _mark_pauses

    rng = np.random.default_rng(11)
    changed = 0
    for trial in range(400):
        n = int(rng.integers(0, 40))
        ic = np.cumsum(rng.uniform(0.8, 1.2, n))
        span = rng.choice([1.0, 1.1, 2.0, 2.5, 3.5], n) if trial % 2 else rng.uniform(0.5, 4.0, n)
        cols = np.full((6, n), np.nan)
        cols[0], cols[2] = ic, ic + span
        if trial % 9 == 0 and n:
            cols[2, rng.integers(0, n)] = np.nan
        code = rng.choice(np.arange(6, dtype=np.int8), n, p=[0.6, 0.05, 0.05, 0.2, 0.05, 0.05])
        want = _pauses_numpy(cols, code, alone)
        got = code.copy()
        _mark_pauses(cols, got, alone)
        assert got.dtype == np.int8 and np.array_equal(got, want)
        changed += int((want != code).any())
    assert changed > 30  # recoded sides (the rest: no pause, or too few measured)


def test_the_stride_time_is_numpys_median() -> None:
    """The turn-merge gap's stride time: NumPy's median of the finite durations of the
    measured strides (even and odd counts, ties, NaN contacts), the default without any."""
    from gaitscope.gait._types import StrideFrame
    from gaitscope.gait._walker_turns import TURN_MERGE_GAP_S, stride_time_s

    rng = np.random.default_rng(12)
    for trial in range(300):
        n = int(rng.integers(0, 12))
        ic = np.round(np.cumsum(rng.uniform(0.5, 1.5, n)), 1 if trial % 2 else 9)
        nxt = ic + np.round(rng.uniform(0.8, 1.4, n), 1 if trial % 2 else 9)
        nxt[rng.random(n) < 0.1] = np.nan
        excluded = rng.random(n) < 0.3
        nan = np.full(n, np.nan)
        st = StrideFrame(
            side=np.array(["left"] * n), source=np.array(["x"] * n), ic=ic, fc=nan, next_ic=nxt,
            mid_swing=nan, opposite_ic=nan, opposite_fc=nan, excluded=excluded,
            reason=np.array([""] * n, dtype=object), turning=np.zeros(n, bool),
            bout=np.zeros(n, np.int64),
        )  # fmt: skip
        duration = (nxt - ic)[~excluded]
        duration = duration[np.isfinite(duration)]
        want = float(np.median(duration)) if duration.shape[0] else TURN_MERGE_GAP_S
        assert stride_time_s(st) == want

"""The gait layer's zero-phase low-pass against scipy.signal."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.signal import butter, sosfiltfilt

from gaitscope.gait._signal import (
    butter2_lowpass_sos,
    fill_gaps,
    interp_time,
    lowpass,
    lowpass_many,
    refine_extremum,
)


@pytest.mark.parametrize(("cutoff", "fs"), [(5.0, 128.0), (15.0, 200.0), (2.0, 20.0)])
def test_lowpass_matches_scipy(cutoff: float, fs: float) -> None:
    sos = butter(2, cutoff, "lowpass", fs=fs, output="sos")
    np.testing.assert_allclose(butter2_lowpass_sos(cutoff, fs), sos, rtol=1e-12, atol=1e-15)
    x = np.random.default_rng(1).normal(size=2000).cumsum()
    padlen = 3 * int(np.ceil(fs / cutoff))
    expected = sosfiltfilt(sos, x, padtype="odd", padlen=padlen)
    np.testing.assert_allclose(lowpass(x, cutoff, fs), expected, rtol=1e-9, atol=1e-9)


def test_lowpass_keeps_nan_where_they_were() -> None:
    x = np.sin(np.linspace(0, 20, 500))
    x[100:110] = np.nan
    y = lowpass(x, 5.0, 100.0)
    assert np.isnan(y[100:110]).all() and np.isfinite(np.delete(y, range(100, 110))).all()
    bridge = np.interp(range(100, 110), [99, 110], [x[99], x[110]])
    np.testing.assert_allclose(fill_gaps(x)[100:110], bridge)


def test_refine_extremum_finds_the_vertex_of_a_parabola() -> None:
    t = np.arange(10.0)
    x = -((t - 4.3) ** 2)
    assert refine_extremum(x, 4) == pytest.approx(4.3)


def _array_filtfilt(x: np.ndarray, cutoff: float, fs: float) -> np.ndarray:
    """The low-pass as the array-state kernel of ``orientation.core.butterworth`` runs it
    (padding built with NumPy, forward and backward over whole arrays)."""
    from gaitscope.orientation.core.butterworth import sosfiltfilt_odd

    sos = butter2_lowpass_sos(cutoff, fs)
    filled = fill_gaps(x)
    y = sosfiltfilt_odd(sos, filled, min(3 * int(np.ceil(fs / cutoff)), x.shape[0] - 1))
    y[~np.isfinite(x)] = np.nan
    return y


@pytest.mark.parametrize("n", [4, 5, 37, 3001])
def test_lowpass_and_lowpass_many_equal_the_array_kernel_bit_for_bit(n: int) -> None:
    rng = np.random.default_rng(n)
    signals = [rng.normal(size=n).cumsum() for _ in range(5)]
    signals[1][n // 3 : n // 2] = np.nan  # a gap, bridged and restored
    cutoffs = [5.0, 30.0, 90.0, 2.0, 150.0]  # 150 Hz: above Nyquist, a copy
    fs = 204.8
    expected = [
        _array_filtfilt(x, c, fs) if c < fs / 2 else x.copy()
        for x, c in zip(signals, cutoffs, strict=True)
    ]
    for x, c, want in zip(signals, cutoffs, expected, strict=True):
        np.testing.assert_array_equal(lowpass(x, c, fs), want)
    for got, want in zip(lowpass_many(signals, cutoffs, fs), expected, strict=True):
        np.testing.assert_array_equal(got, want)
    # one signal at three cut-offs: bridged once, filtered in one pass
    same = lowpass_many([signals[1]] * 3, [5.0, 30.0, 2.0], fs)
    for got, c in zip(same, [5.0, 30.0, 2.0], strict=True):
        np.testing.assert_array_equal(got, _array_filtfilt(signals[1], c, fs))
    # signals of different lengths are not paired with each other
    longer = np.append(signals[2], 1.0)
    mixed = lowpass_many([signals[0], longer], [5.0, 30.0], fs)
    np.testing.assert_array_equal(mixed[0], expected[0])
    np.testing.assert_array_equal(mixed[1], _array_filtfilt(longer, 30.0, fs))


def test_interp_time_equals_numpy_interp_bit_for_bit() -> None:
    rng = np.random.default_rng(7)
    time = np.cumsum(rng.uniform(0.004, 0.006, 500)) + 12.3
    positions = np.concatenate([
        rng.uniform(-3.0, 503.0, 2000), [0.0, 1.0, 498.5, 499.0, 499.5, -0.5, np.nan, 250.0]
    ])  # fmt: skip
    want = np.interp(positions, np.arange(time.shape[0]), time)
    np.testing.assert_array_equal(interp_time(time, positions), want)
    np.testing.assert_array_equal(
        interp_time(time[:1], positions), np.full(positions.shape, time[0])
    )


def test_shank_impact_power_equals_numpy_accumulation_bit_for_bit() -> None:
    from gaitscope.gait.events._shank_kernel import high_band_power

    rng = np.random.default_rng(11)
    x, lx, z, lz = (rng.normal(size=1000) for _ in range(4))
    lx[:3] = x[:3]  # zero differences
    for axes in ([(x, lx)], [(x, lx), (z, lz)]):
        want = np.zeros(1000)
        for a, low in axes:
            want += (a - low) ** 2
        got = high_band_power(axes[0][0], axes[0][1], axes[-1][0], axes[-1][1], len(axes) == 2)
        np.testing.assert_array_equal(got, want)
        assert not np.signbit(got).any()


def _smooth_by_numpy(x: np.ndarray, cutoff: float, fs: float) -> np.ndarray:
    """The block low-pass written out in NumPy: blocks of q = fs / (8 cut-off) samples
    averaged, low-passed at fs / q and interpolated back from the blocks' centres; the plain
    low-pass when q < 2 or fewer than 8 blocks."""
    q = max(1, int(fs / (8.0 * cutoff)))
    if q < 2 or x.shape[0] < 8 * q:
        return lowpass(x, cutoff, fs)
    m = x.shape[0] // q
    means = fill_gaps(x)[: m * q].reshape(-1, q).mean(axis=1)
    centres = (np.arange(m) + 0.5) * q - 0.5
    return np.interp(np.arange(x.shape[0]), centres, lowpass(means, cutoff, fs / q))


@pytest.mark.parametrize("n", [50, 400, 5001])
def test_smooth_lowpass_is_the_block_low_pass_and_many_is_each(n: int) -> None:
    from gaitscope.gait._signal import smooth_lowpass, smooth_lowpass_many

    rng = np.random.default_rng(n)
    signals = [np.cumsum(rng.normal(size=n)) for _ in range(3)]
    signals[1][n // 3 : n // 3 + 5] = np.nan  # a gap, bridged and kept
    for cutoff in (0.25, 2.0, 60.0):  # blocks of 50 and 6 samples, and none (q < 2)
        expected = [_smooth_by_numpy(x, cutoff, 100.0) for x in signals]
        for x, want in zip(signals, expected, strict=True):
            assert np.array_equal(smooth_lowpass(x, cutoff, 100.0), want, equal_nan=True)
        got = smooth_lowpass_many(signals, cutoff, 100.0)
        for a, b in zip(got, expected, strict=True):
            assert np.array_equal(a, b, equal_nan=True)
        # already bridged and contiguous (the trunk frame's call): nothing bridged again
        whole = [signals[0], signals[2]]
        finite = smooth_lowpass_many(whole, cutoff, 100.0, finite=True)
        for a, b in zip(finite, [expected[0], expected[2]], strict=True):
            assert np.array_equal(a, b)
    # one short signal among long ones: each on its own (the short one plainly low-passed)
    mixed = smooth_lowpass_many([signals[0], signals[0][:20]], 2.0, 100.0)
    assert np.array_equal(mixed[0], _smooth_by_numpy(signals[0], 2.0, 100.0))
    assert np.array_equal(mixed[1], lowpass(signals[0][:20], 2.0, 100.0))


def test_the_finiteness_check_is_numpy_s_isfinite_all() -> None:
    from gaitscope.gait._signal import _all_finite, _bridged

    rng = np.random.default_rng(12)
    cases = [np.zeros(0), np.ones(1), np.array([np.nan]), np.array([-np.inf]), rng.normal(size=9)]
    for _ in range(300):
        x = rng.choice([0.0, -0.0, 1e308, -5.0, np.nan, np.inf, -np.inf], size=rng.integers(0, 9))
        cases += [x, np.stack((x, x), axis=1)[:, 1]]  # contiguous, and a strided column
    for x in cases:
        assert _all_finite(x) is bool(np.isfinite(x).all()), x
        filled, bad = _bridged(x)
        if np.isfinite(x).all():
            assert filled is x and bad is None
        else:
            assert np.array_equal(bad, ~np.isfinite(x)) and np.isfinite(filled).all()
    table = rng.normal(size=(4, 3))  # not one-dimensional: NumPy's own check
    assert _bridged(table)[0] is table


@pytest.mark.parametrize("n", [0, 1, 3, 4, 500])
def test_the_finite_low_pass_kernel_is_lowpass_or_declines(n: int) -> None:
    """``lowpass_finite`` with ``lowpass_plan``'s arguments: ``lowpass``'s values (a copy
    below 4 samples or at the Nyquist frequency), or ``False`` for a signal with a NaN or an
    infinity, which ``lowpass`` bridges."""
    from gaitscope.gait._signal import lowpass_finite, lowpass_plan

    x = np.random.default_rng(n).normal(size=n).cumsum()
    x[n // 3 : n // 2] = 0.5  # ties
    for cutoff, fs in ((5.0, 100.0), (50.0, 100.0), (60.0, 100.0)):
        c, pad = lowpass_plan(n, cutoff, fs)
        done, y = lowpass_finite(c, x, pad)
        assert done and np.array_equal(y, lowpass(x, cutoff, fs)), (cutoff, fs)
        assert y is not x
    for bad in (np.nan, np.inf):
        if n >= 4:
            gap = x.copy()
            gap[n // 2] = bad
            c, pad = lowpass_plan(n, 5.0, 100.0)
            done, y = lowpass_finite(c, gap, pad)
            assert not done and y is gap


@pytest.mark.parametrize("n", [0, 1, 40, 500, 3000])
def test_the_finite_smooth_low_pass_kernel_is_smooth_lowpass_or_declines(n: int) -> None:
    """``smooth_lowpass_finite`` with ``smooth_lowpass_plan``'s arguments: ``smooth_lowpass``'s
    values (blocks, or the plain low-pass where a block would be one sample or the signal is
    shorter than 8 blocks), or ``False`` for a signal with a NaN or an infinity."""
    from gaitscope.gait._signal import (
        smooth_lowpass,
        smooth_lowpass_finite,
        smooth_lowpass_plan,
    )

    x = np.random.default_rng(n).normal(size=n).cumsum()
    x[n // 3 : n // 2] = -0.25  # ties
    for cutoff, fs in ((0.25, 100.0), (5.0, 100.0), (40.0, 100.0)):
        done, y = smooth_lowpass_finite(x, *smooth_lowpass_plan(n, cutoff, fs))
        assert done and np.array_equal(y, smooth_lowpass(x, cutoff, fs)), (cutoff, fs)
    for bad in (np.nan, -np.inf):
        if n >= 4:
            gap = x.copy()
            gap[n // 2] = bad
            done, y = smooth_lowpass_finite(gap, *smooth_lowpass_plan(n, 0.25, 100.0))
            assert not done and y is gap

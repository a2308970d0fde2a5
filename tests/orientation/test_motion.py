"""The lab's framed-spectrum motion detector against a line-by-line port of its MATLAB code."""

from __future__ import annotations

import numpy as np
import pytest

from gaitscope.orientation import motion_marker


def matlab_fsd(
    x: np.ndarray, lwin: int, shift: int, nfft: int, threshold: float
) -> tuple[np.ndarray, np.ndarray]:
    """``spectrum`` + ``fsd`` + ``compEstMark`` of the lab's gwLibrary.m, loop for loop."""
    n_frames = (len(x) - lwin) // shift + 1
    sp = np.zeros((nfft // 2, n_frames))
    for frame in range(n_frames):
        r = frame * shift + np.arange(lwin)
        sp[:, frame] = np.abs(np.fft.fft(np.hamming(lwin) * x[r], nfft))[: nfft // 2]
    v = np.zeros(n_frames)
    t = np.zeros(n_frames)
    ne = 0.0
    for frame in range(n_frames):
        if frame + 1 <= 1:
            ne = sp[:, frame].copy()
        else:
            t[frame] = 10 * np.log10(1 / (nfft / 2) * np.sum(sp[:, frame] ** 2 / ne**2))
            if t[frame] > threshold:
                v[frame] = 1
            else:
                ne = 0.98 * ne + 0.02 * sp[:, frame]
    y1 = np.zeros(len(x))
    y2 = np.zeros(len(x))
    for i in range(n_frames):
        idx = i * shift + np.arange(lwin)
        y2[idx] = t[i]
        y1[idx] = v[i]
    return y1.astype(bool), y2


@pytest.mark.parametrize(
    ("lwin", "shift", "threshold"), [(20, 19, 3.0), (20, 19, 6.0), (16, 8, 2.0), (10, 12, 3.0)]
)
def test_matches_the_labs_code(lwin: int, shift: int, threshold: float) -> None:
    rng = np.random.default_rng(7)
    n = 2345
    t = np.arange(n) / 100.0
    bursts = (np.sin(2 * np.pi * 0.15 * t) > 0.3) * 0.4 * np.sin(2 * np.pi * 2.5 * t)
    x = 1.0 + bursts + 0.002 * rng.standard_normal(n)
    expected_marker, expected_decision = matlab_fsd(x, lwin, shift, 512, threshold)
    marker, decision = motion_marker(x, threshold, lwin, shift)
    np.testing.assert_array_equal(marker, expected_marker)
    np.testing.assert_allclose(decision, expected_decision, rtol=1e-9, atol=1e-9)
    assert 0.1 < marker.mean() < 0.9


def test_short_and_nan_signals() -> None:
    marker, decision = motion_marker(np.ones(10))
    assert not marker.any() and not decision.any()
    x = 1.0 + 0.002 * np.random.default_rng(1).standard_normal(400)
    x[100:110] = np.nan
    marker, decision = motion_marker(x)
    assert np.isnan(decision[95:115]).any()
    assert np.isfinite(decision[200:]).all()

"""3-D algorithms on analytic motions; the lab EKF's fixes; the VQF wrapper."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from vqf import VQF, offlineVQF

from gaitscope.orientation import change_frame, estimate, euler_to_quat, list_algorithms
from gaitscope.validation import orientation_errors
from tests.conftest import require
from tests.orientation.motion import from_euler_deg, noisy, static, swing

THREE_D = [a.name for a in list_algorithms(kind="orientation") if a.source == "gaitscope"]


@pytest.fixture(scope="module")
def walking() -> object:
    """A minute of trunk-like motion with gyroscope bias and noise on every sensor."""
    return noisy(swing(n=6000, fs=100.0, amplitude=15.0, period=1.1), seed=11,
                 gyr_bias_dps=(0.1, -0.1, 0.1))  # fmt: skip


@pytest.mark.parametrize("name", THREE_D)
def test_tracks_a_noisy_biased_motion(name: str, walking: object) -> None:
    m = walking
    out = estimate(name, fs=m.fs, gyr=m.gyr, acc=m.acc, mag=m.mag)
    err = orientation_errors(out.quat, m.quat)
    settled = slice(1000, None)
    # A steady heading error of about bias × (heading time constant) is expected.
    limit = {"ekf": 3.5}.get(name, 3.0)
    assert np.sqrt(np.mean(err.total[settled] ** 2)) < limit
    assert out.quat.shape == (m.quat.shape[0], 4)
    np.testing.assert_allclose(np.linalg.norm(out.quat, axis=1), 1.0, atol=1e-9)


@pytest.mark.parametrize("name", THREE_D)
def test_six_d_keeps_the_inclination(name: str, walking: object) -> None:
    m = walking
    out = estimate(name, fs=m.fs, gyr=m.gyr, acc=m.acc)
    err = orientation_errors(out.quat, m.quat)
    assert np.sqrt(np.mean(err.inclination[1000:] ** 2)) < 2.5


def test_ekf_starts_at_the_first_samples_orientation() -> None:
    """The lab's code started from the zero quaternion and a mangled Euler conversion."""
    for pose in ((40.0, 25.0, -30.0), (-150.0, -10.0, 170.0)):
        m = static(*pose, n=50)
        out = estimate("ekf", fs=m.fs, gyr=m.gyr, acc=m.acc, mag=m.mag)
        assert orientation_errors(out.quat[:1], m.quat[:1]).total[0] < 1e-6


def test_ekf_gain_limits_follow_from_the_inverse() -> None:
    """K = P(P + R)⁻¹: with R → ∞ the filter is pure gyroscope integration, with R → 0 it is
    the observation. Without the inverse (the lab's K = P(P + R)) a large R blows up."""
    # Slow motion: the lab's rate smoothing ω̄ ← (ω + ω̄)/2 lags by about one sample.
    m = noisy(
        swing(n=3000, fs=100.0, period=6.0), seed=2, gyr_noise_dps=0.0, acc_noise=0.0, mag_noise=0.0
    )
    start = euler_to_quat(*np.radians(m.euler_deg[0]))
    gyro_only = estimate("ekf", fs=m.fs, gyr=m.gyr, acc=m.acc, mag=m.mag, alpha=1e9)
    # Noise-free gyroscope: pure integration stays on the truth (no drift, no correction)
    # up to the lag of the lab's rate smoothing.
    err = orientation_errors(gyro_only.quat, m.quat).total
    assert np.max(err) < 1.0
    assert orientation_errors(gyro_only.quat[:1], start[None]).total[0] < 0.5
    follows_obs = estimate("ekf", fs=m.fs, gyr=m.gyr, acc=m.acc, mag=m.mag, alpha=1e-9)
    assert np.all(np.isfinite(follows_obs.quat))


def test_kf3_euler_rates_handle_an_upside_down_sensor() -> None:
    n, fs = 3000, 100.0
    t = np.arange(n) / fs
    yaw, pitch = 30.0 * np.sin(2 * np.pi * t / 6.0), 20.0 * np.sin(2 * np.pi * t / 2.0)
    m = noisy(from_euler_deg(yaw, pitch, 180.0 + 10.0 * np.sin(2 * np.pi * t / 3.0), fs), seed=4)
    coupled = estimate("kf3", fs=fs, gyr=m.gyr, acc=m.acc, mag=m.mag)
    body_rates = estimate("kf3", fs=fs, gyr=m.gyr, acc=m.acc, mag=m.mag, euler_rates=False)
    rms = lambda q: np.sqrt(np.mean(orientation_errors(q, m.quat).total[500:] ** 2))  # noqa: E731
    assert rms(coupled.quat) < 2.0
    assert rms(body_rates.quat) > 5 * rms(coupled.quat)


@pytest.mark.realdata
def test_vqf_wrapper_is_vqf_in_the_requested_frame(data_dir: Path) -> None:
    data = np.load(require(data_dir / "orientation" / "vqf_testdata" / "tests" / "imu_data.npz"))
    gyr, acc, mag = (np.ascontiguousarray(data[k], dtype=np.float64) for k in ("gyr", "acc", "mag"))
    fs = float(data["sampling_rate"])
    ref = VQF(1.0 / fs).updateBatch(gyr, acc, mag)["quat9D"]  # ENU
    enu = estimate("vqf", fs=fs, gyr=gyr, acc=acc, mag=mag, frame="ENU").quat
    np.testing.assert_allclose(enu, ref, atol=1e-12)
    ned = estimate("vqf", fs=fs, gyr=gyr, acc=acc, mag=mag).quat
    assert np.max(orientation_errors(change_frame(ned, "NED", "ENU"), ref).total) < 1e-6
    offline = offlineVQF(gyr, acc, mag, 1.0 / fs)["quat9D"]
    ours = estimate("offline_vqf", fs=fs, gyr=gyr, acc=acc, mag=mag, frame="ENU").quat
    np.testing.assert_allclose(ours, offline, atol=1e-12)
    six = estimate("vqf", fs=fs, gyr=gyr, acc=acc, frame="ENU").quat
    np.testing.assert_allclose(six, VQF(1.0 / fs).updateBatch(gyr, acc)["quat6D"], atol=1e-12)


@pytest.mark.parametrize("name", THREE_D)
def test_nan_samples_are_skipped_and_flagged(name: str, walking: object) -> None:
    m = walking
    gyr, acc, mag = m.gyr.copy(), m.acc.copy(), m.mag.copy()
    gyr[2000:2003] = np.nan
    acc[3000:3050] = np.nan
    mag[4000, 1] = np.nan
    out = estimate(name, fs=m.fs, gyr=gyr, acc=acc, mag=mag)
    skipped = out.flags["skipped"]
    assert skipped[2000:2003].all() and skipped[3000:3050].all() and skipped[4000]
    assert skipped.sum() == 3 + 50 + 1
    assert np.isnan(out.quat[2000:2003]).all()  # the rotation over those samples is unknown
    finite = np.isfinite(out.quat).all(axis=1)
    assert finite[3000:3050].all() and finite[2003:].all() and finite[:2000].all()
    err = orientation_errors(out.quat, m.quat).total
    assert np.nanmax(err[5000:]) < 6.0

"""Analytic IMU signals from known orientations (ground truth for the orientation tests).

A body-to-NED quaternion trajectory gives exactly consistent signals: the gyroscope is the
rotation between consecutive samples (``q_k = q_{k−1} ⊗ exp(ω_k·dt/2)``), the accelerometer
the specific force of a body rotating about a fixed point (``f = Rᵀ·(0, 0, −g)``) and the
magnetometer the Earth field ``Rᵀ·(B cos I, 0, B sin I)``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from gaitscope.orientation import (
    euler_to_quat,
    quat_conjugate,
    quat_multiply,
    quat_rotate,
    quat_to_euler,
)

G = 9.81
#: Earth field (µT) with a 64° inclination, NED.
FIELD_NED = 48.0 * np.array([np.cos(np.radians(64.0)), 0.0, np.sin(np.radians(64.0))])


@dataclass(frozen=True)
class Motion:
    """Ground truth and ideal sensor signals (SI: rad/s, m/s², µT) of one motion."""

    fs: float
    quat: NDArray[np.float64]  # (N, 4) body → NED
    gyr: NDArray[np.float64]
    acc: NDArray[np.float64]
    mag: NDArray[np.float64]

    @property
    def euler_deg(self) -> NDArray[np.float64]:
        """(N, 3) yaw, pitch, roll in degrees."""
        return np.degrees(quat_to_euler(self.quat))

    @property
    def gyr_dps(self) -> NDArray[np.float64]:
        return np.degrees(self.gyr)

    @property
    def acc_g(self) -> NDArray[np.float64]:
        return self.acc / G


def from_quaternions(quat: NDArray[np.float64], fs: float) -> Motion:
    """Sensor signals of a body-to-NED quaternion trajectory sampled at ``fs``."""
    q = np.asarray(quat, dtype=np.float64)
    rel = quat_multiply(quat_conjugate(q[:-1]), q[1:])
    rel *= np.where(rel[:, :1] < 0, -1.0, 1.0)
    half_angle = np.arctan2(np.linalg.norm(rel[:, 1:], axis=1), rel[:, 0])
    sin_half = np.sin(half_angle)
    axis = np.divide(
        rel[:, 1:], sin_half[:, None], out=np.zeros_like(rel[:, 1:]), where=sin_half[:, None] > 0
    )
    omega = axis * (2.0 * half_angle * fs)[:, None]
    gyr = np.vstack([omega[:1], omega])
    conj = quat_conjugate(q)
    acc = quat_rotate(conj, np.array([0.0, 0.0, -G]))
    mag = quat_rotate(conj, FIELD_NED)
    return Motion(fs, q, gyr, acc, mag)


def from_euler_deg(
    yaw: NDArray[np.float64], pitch: NDArray[np.float64], roll: NDArray[np.float64], fs: float
) -> Motion:
    """Sensor signals of ZYX Euler-angle trajectories in degrees."""
    return from_quaternions(euler_to_quat(*np.radians([yaw, pitch, roll])), fs)


def static(yaw: float, pitch: float, roll: float, n: int = 2000, fs: float = 100.0) -> Motion:
    """A static pose held for ``n`` samples."""
    ones = np.ones(n)
    return from_euler_deg(yaw * ones, pitch * ones, roll * ones, fs)


def swing(n: int = 6000, fs: float = 100.0, amplitude: float = 30.0, period: float = 1.2) -> Motion:
    """A leg-like pitch swing (sinusoid) about body Y with a little roll and yaw motion."""
    t = np.arange(n) / fs
    pitch = amplitude * np.sin(2 * np.pi * t / period)
    roll = 5.0 * np.sin(2 * np.pi * t / (2.3 * period))
    yaw = 20.0 * np.sin(2 * np.pi * t / 7.0)
    return from_euler_deg(yaw, pitch, roll, fs)


def noisy(
    motion: Motion,
    seed: int = 0,
    gyr_bias_dps: tuple[float, float, float] = (0, 0, 0),
    gyr_noise_dps: float = 0.3,
    acc_noise: float = 0.05,
    mag_noise: float = 0.3,
) -> Motion:
    """The same motion with gyroscope bias and white noise on every sensor."""
    rng = np.random.default_rng(seed)
    n = motion.quat.shape[0]
    gyr = (
        motion.gyr
        + np.radians(np.asarray(gyr_bias_dps))
        + np.radians(gyr_noise_dps) * rng.standard_normal((n, 3))
    )
    acc = motion.acc + acc_noise * rng.standard_normal((n, 3))
    mag = motion.mag + mag_noise * rng.standard_normal((n, 3))
    return Motion(motion.fs, motion.quat, gyr, acc, mag)

"""numba kernel of the lab's quaternion EKF (``quat9dofEKF`` of ``gwLibrary.m``, fixed)."""

from __future__ import annotations

import math

import numpy as np
from numba import njit
from numpy.typing import NDArray

from gaitscope.orientation.kernels.qmath import gradient, qnormalize, unit3
from gaitscope.orientation.kernels.rest_bias import update_rest_bias


@njit(cache=True, nogil=True)
def _process_noise(sr: float, sp: float, sy: float, q: NDArray[np.float64]) -> None:
    """The lab's Q pattern from the roll, pitch and yaw gyroscope variances (rad²/s²)."""
    s = sr + sp + sy
    a = -sr + sp - sy
    b = -sr - sp + sy
    c = sr - sp - sy
    q[0, 0] = s
    q[0, 1] = a
    q[0, 2] = b
    q[0, 3] = c
    q[1, 0] = a
    q[1, 1] = s
    q[1, 2] = c
    q[1, 3] = b
    q[2, 0] = b
    q[2, 1] = c
    q[2, 2] = s
    q[2, 3] = a
    q[3, 0] = c
    q[3, 1] = b
    q[3, 2] = a
    q[3, 3] = s


@njit(cache=True, nogil=True)
def _invert4(a: NDArray[np.float64], work: NDArray[np.float64], out: NDArray[np.float64]) -> None:
    """Inverse of a symmetric positive-definite 4×4 matrix (Gauss–Jordan, no pivoting)."""
    for i in range(4):
        for j in range(4):
            work[i, j] = a[i, j]
            out[i, j] = 1.0 if i == j else 0.0
    for c in range(4):
        inv = 1.0 / work[c, c]
        for j in range(4):
            work[c, j] *= inv
            out[c, j] *= inv
        for r in range(4):
            if r != c:
                f = work[r, c]
                if f != 0.0:
                    for j in range(4):
                        work[r, j] -= f * work[c, j]
                        out[r, j] -= f * out[c, j]


@njit(cache=True, nogil=True)
def ekf_series(
    gyr: NDArray[np.float64],
    acc: NDArray[np.float64],
    mag: NDArray[np.float64],
    gyr_ok: NDArray[np.bool_],
    acc_ok: NDArray[np.bool_],
    mag_ok: NDArray[np.bool_],
    use_mag: bool,
    gyr_scale: float,
    acc_scale: float,
    gyro_var: NDArray[np.float64],
    alpha: float,
    mu_gain: float,
    dt: float,
    q0: NDArray[np.float64],
    rest: NDArray[np.float64],
    rest_bias: bool,
    rest_gyr_th: float,
    rest_acc_th: float,
    rest_min_t: float,
    out: NDArray[np.float64],
) -> None:
    """Run the EKF in NED on ``gyr * gyr_scale`` (rad/s) and ``acc * acc_scale`` (specific
    force, m/s²), each value scaled as it is read (as NumPy's product would be: 1.0 for SI
    arrays); ``gyro_var`` °/s.

    ``rest`` is the rest detector's state (see :mod:`._rest_bias`), used when ``rest_bias``.
    """
    deg = math.pi / 180.0
    q = np.empty((4, 4))
    _process_noise((gyro_var[0] * deg) ** 2, (gyro_var[1] * deg) ** 2, (gyro_var[2] * deg) ** 2, q)
    p = np.zeros((4, 4))
    for k in range(4):
        p[k, k] = 0.1
    f = np.empty((4, 4))
    fp = np.empty((4, 4))
    pp = np.empty((4, 4))
    s = np.empty((4, 4))
    sinv = np.empty((4, 4))
    gain = np.empty((4, 4))
    work = np.empty((4, 4))
    xs = np.empty(4)
    xp = np.empty(4)
    obs = np.empty(4)
    for k in range(4):
        xs[k] = q0[k]
        obs[k] = q0[k]
    wx = 0.0
    wy = 0.0
    wz = 0.0
    h = 0.5 * dt
    for i in range(gyr.shape[0]):
        if not gyr_ok[i]:
            out[i, 0] = out[i, 1] = out[i, 2] = out[i, 3] = np.nan
            continue
        gx = gyr[i, 0] * gyr_scale
        gy = gyr[i, 1] * gyr_scale
        gz = gyr[i, 2] * gyr_scale
        ax = acc[i, 0] * acc_scale
        ay = acc[i, 1] * acc_scale
        az = acc[i, 2] * acc_scale
        if rest_bias and acc_ok[i]:
            update_rest_bias(rest, gx, gy, gz, ax, ay, az, dt, rest_gyr_th, rest_acc_th, rest_min_t)
        if rest_bias:
            gx -= rest[0]
            gy -= rest[1]
            gz -= rest[2]
        # The lab's recursive smoothing of the rate: ω̄ ← (ω + ω̄) / 2.
        wx = 0.5 * (gx + wx)
        wy = 0.5 * (gy + wy)
        wz = 0.5 * (gz + wz)
        correct = acc_ok[i]
        # Prediction: F = I + (dt/2)·Ω(ω̄).
        f[0, 0] = 1.0
        f[0, 1] = -h * wx
        f[0, 2] = -h * wy
        f[0, 3] = -h * wz
        f[1, 0] = h * wx
        f[1, 1] = 1.0
        f[1, 2] = h * wz
        f[1, 3] = -h * wy
        f[2, 0] = h * wy
        f[2, 1] = -h * wz
        f[2, 2] = 1.0
        f[2, 3] = h * wx
        f[3, 0] = h * wz
        f[3, 1] = h * wy
        f[3, 2] = -h * wx
        f[3, 3] = 1.0
        for r in range(4):
            acc_r = 0.0
            for c in range(4):
                acc_r += f[r, c] * xs[c]
            xp[r] = acc_r
        for r in range(4):
            for c in range(4):
                acc_rc = 0.0
                for k in range(4):
                    acc_rc += f[r, k] * p[k, c]
                fp[r, c] = acc_rc
        for r in range(4):
            for c in range(4):
                acc_rc = 0.0
                for k in range(4):
                    acc_rc += fp[r, k] * f[c, k]
                pp[r, c] = acc_rc + q[r, c]
        if correct:
            # Observation: one gradient-descent step from the gyroscope's prediction (as in
            # Madgwick's formulation, from the latest estimate; the lab restarted it from its
            # previous observation), step μ = mu_gain·‖½ q ⊗ ω̄‖·dt.
            ow, ox, oy, oz = qnormalize(xp[0], xp[1], xp[2], xp[3])
            dx, dy, dz = unit3(-ax, -ay, -az)
            with_mag = use_mag and mag_ok[i]
            mx, my, mz = 0.0, 0.0, 0.0
            if with_mag:
                mx, my, mz = unit3(mag[i, 0], mag[i, 1], mag[i, 2])
            g0, g1, g2, g3 = gradient(ow, ox, oy, oz, dx, dy, dz, mx, my, mz, with_mag)
            gn = math.sqrt(g0 * g0 + g1 * g1 + g2 * g2 + g3 * g3)
            if gn > 0.0:
                mu = mu_gain * 0.5 * math.sqrt(wx * wx + wy * wy + wz * wz) * dt / gn
                ow, ox, oy, oz = qnormalize(ow - mu * g0, ox - mu * g1, oy - mu * g2, oz - mu * g3)
            obs[0], obs[1], obs[2], obs[3] = ow, ox, oy, oz
            # The observed quaternion in the predicted one's hemisphere (q and −q are equal).
            if obs[0] * xp[0] + obs[1] * xp[1] + obs[2] * xp[2] + obs[3] * xp[3] < 0.0:
                for k in range(4):
                    obs[k] = -obs[k]
            # H = I, R = alpha·I: K = P (P + R)⁻¹, and P − K P = alpha·K (P and (P + R)⁻¹
            # commute), so the covariance update costs no further product.
            for r in range(4):
                for c in range(4):
                    s[r, c] = pp[r, c] + (alpha if r == c else 0.0)
            _invert4(s, work, sinv)
            for r in range(4):
                for c in range(r, 4):
                    acc_rc = 0.0
                    for k in range(4):
                        acc_rc += pp[r, k] * sinv[k, c]
                    gain[r, c] = acc_rc
                    gain[c, r] = acc_rc
            for r in range(4):
                acc_r = xp[r]
                for c in range(4):
                    acc_r += gain[r, c] * (obs[c] - xp[c])
                xs[r] = acc_r
            for r in range(4):
                for c in range(4):
                    p[r, c] = alpha * gain[r, c]
        else:
            for r in range(4):
                xs[r] = xp[r]
                for c in range(4):
                    p[r, c] = pp[r, c]
        xs[0], xs[1], xs[2], xs[3] = qnormalize(xs[0], xs[1], xs[2], xs[3])
        for k in range(4):
            out[i, k] = xs[k]

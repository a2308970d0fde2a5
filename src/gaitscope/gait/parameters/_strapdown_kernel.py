"""numba kernels: a shank's motion integrated between two mid-stances (3-D and sagittal).

Between two reset instants ``a`` and ``b`` (mid-stances of consecutive stances of one leg,
where the ankle stands still) the sensor's orientation is integrated from the gyroscope,
starting from the accelerometer's tilt at ``a`` (heading 0); its acceleration is rotated to
the earth frame, gravity removed and integrated to velocity. At both instants the sensor
moves only because the shank rotates about the still ankle, so its velocity is known:
``ω × r`` with ``r`` from the ankle to the sensor (``ankle_distance`` up the shank, −Z body).
The velocity's drift is removed linearly between the two, the result integrated to position,
and the ankle's horizontal displacement is the stride length.

The sagittal pitch between the two instants (the rate integrated from the accelerometer's
pitch at ``a``, its drift removed to the accelerometer's pitch at ``b``) is also the leg
angles' (:func:`anchored_pitch`): corrected once a stance, not every sample, so it neither
depends on the sampling rate nor follows the swing's accelerations.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit
from numpy.typing import NDArray

FloatArray = NDArray[np.float64]
GRAVITY = 9.80665


@njit(cache=True, nogil=True)
def _rotate(q: FloatArray, v: FloatArray) -> FloatArray:
    """``q ⊗ v ⊗ q*`` for a unit quaternion ``q`` (w, x, y, z)."""
    w, x, y, z = q[0], q[1], q[2], q[3]
    tx = 2.0 * (y * v[2] - z * v[1])
    ty = 2.0 * (z * v[0] - x * v[2])
    tz = 2.0 * (x * v[1] - y * v[0])
    out = np.empty(3)
    out[0] = v[0] + w * tx + (y * tz - z * ty)
    out[1] = v[1] + w * ty + (z * tx - x * tz)
    out[2] = v[2] + w * tz + (x * ty - y * tx)
    return out


@njit(cache=True, nogil=True)
def _mean_force(acc: FloatArray, i: int, half: int) -> FloatArray:
    """Mean specific force over samples ``i − half … i + half`` (the still-ankle window)."""
    lo, hi = max(i - half, 0), min(i + half + 1, acc.shape[0])
    out = np.zeros(3)
    for j in range(lo, hi):
        out += acc[j]
    return out / (hi - lo)


@njit(cache=True, nogil=True)
def _sagittal_tilt(
    rate: FloatArray, acc_x: FloatArray, acc_z: FloatArray, time: FloatArray, i: int, half: int
) -> float:
    """Pitch (rad) at sample ``i`` from the accelerometer over ``i ± half``: each sample's
    accelerometer pitch moved back to ``i`` along the integrated rate, then averaged."""
    lo, hi = max(i - half, 0), min(i + half + 1, rate.shape[0])
    total = 0.0
    for j in range(lo, hi):
        turned = 0.0  # integral of the rate from i to j
        if j > i:
            for m in range(i, j):
                turned += 0.5 * (rate[m] + rate[m + 1]) * (time[m + 1] - time[m])
        else:
            for m in range(j, i):
                turned -= 0.5 * (rate[m] + rate[m + 1]) * (time[m + 1] - time[m])
        total += math.atan2(acc_x[j], -acc_z[j]) - turned
    return total / (hi - lo)


@njit(cache=True, nogil=True)
def _tilt(f: FloatArray) -> FloatArray:
    """Body → NED quaternion with heading 0 whose "up" is the specific force ``f`` (g)."""
    norm = math.sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2])
    fx, fy, fz = f[0] / norm, f[1] / norm, f[2] / norm
    roll = math.atan2(-fy, -fz)
    pitch = math.atan2(fx, math.sqrt(fy * fy + fz * fz))
    cr, sr = math.cos(0.5 * roll), math.sin(0.5 * roll)
    cp, sp = math.cos(0.5 * pitch), math.sin(0.5 * pitch)
    return np.array([cr * cp, sr * cp, cr * sp, -sr * sp])


@njit(cache=True, nogil=True)
def _step(q: FloatArray, w: FloatArray, dt: float) -> FloatArray:
    """``q ⊗ exp(w·dt/2)``: one gyroscope step (w in rad/s, body axes)."""
    angle = math.sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]) * dt
    if angle < 1e-12:
        return q
    s = math.sin(0.5 * angle) / (angle / dt)
    c = math.cos(0.5 * angle)
    dw, dx, dy, dz = c, w[0] * s, w[1] * s, w[2] * s
    out = np.empty(4)
    out[0] = q[0] * dw - q[1] * dx - q[2] * dy - q[3] * dz
    out[1] = q[0] * dx + q[1] * dw + q[2] * dz - q[3] * dy
    out[2] = q[0] * dy - q[1] * dz + q[2] * dw + q[3] * dx
    out[3] = q[0] * dz + q[1] * dy - q[2] * dx + q[3] * dw
    n = math.sqrt(out[0] ** 2 + out[1] ** 2 + out[2] ** 2 + out[3] ** 2)
    return out / n


@njit(cache=True, nogil=True)
def _lever_velocity(q: FloatArray, w: FloatArray, d: float) -> FloatArray:
    """Earth-frame velocity of a sensor ``d`` up the shank from a still ankle: R·(ω × (−d ẑ))."""
    v = np.empty(3)
    v[0] = -d * w[1]
    v[1] = d * w[0]
    v[2] = 0.0
    return _rotate(q, v)


@njit(cache=True, nogil=True)
def strides_3d(
    gyr: FloatArray, acc: FloatArray, time: FloatArray, a: NDArray[np.int64],
    b: NDArray[np.int64], ankle_distance: float, half: int,
) -> FloatArray:  # fmt: skip
    """(K,) horizontal ankle displacement (m) from ``a[k]`` to ``b[k]``.

    ``gyr`` (N, 3) rad/s and ``acc`` (N, 3) g in body axes; the starting tilt is that of the
    mean specific force over ``a[k] ± half`` samples; NaN where ``b <= a``.
    """
    out = np.full(a.shape[0], np.nan)
    up = np.array([0.0, 0.0, -ankle_distance])
    for k in range(a.shape[0]):
        i0, i1 = a[k], b[k]
        if i1 <= i0 or i0 < 0 or i1 >= gyr.shape[0]:
            continue
        n = i1 - i0
        q = _tilt(_mean_force(acc, i0, half))
        v0 = _lever_velocity(q, gyr[i0], ankle_distance)
        r0 = _rotate(q, up)
        vel = np.zeros((n + 1, 3))
        vel[0] = v0
        acc_prev = _rotate(q, acc[i0]) * GRAVITY
        acc_prev[2] += GRAVITY
        for i in range(n):
            dt = time[i0 + i + 1] - time[i0 + i]
            q = _step(q, 0.5 * (gyr[i0 + i] + gyr[i0 + i + 1]), dt)
            acc_now = _rotate(q, acc[i0 + i + 1]) * GRAVITY
            acc_now[2] += GRAVITY
            vel[i + 1] = vel[i] + 0.5 * (acc_prev + acc_now) * dt
            acc_prev = acc_now
        v1 = _lever_velocity(q, gyr[i1], ankle_distance)
        drift = vel[n] - v1
        span = time[i1] - time[i0]
        pos = np.zeros(3)
        for i in range(n):
            f0 = (time[i0 + i] - time[i0]) / span
            f1 = (time[i0 + i + 1] - time[i0]) / span
            dt = time[i0 + i + 1] - time[i0 + i]
            pos += 0.5 * ((vel[i] - f0 * drift) + (vel[i + 1] - f1 * drift)) * dt
        pos -= _rotate(q, up) - r0  # ankle = sensor − R·r (r from the ankle up to the sensor)
        out[k] = math.sqrt(pos[0] * pos[0] + pos[1] * pos[1])
    return out


@njit(cache=True, nogil=True)
def _drift_free_pitch(
    rate: FloatArray, acc_x: FloatArray, acc_z: FloatArray, time: FloatArray,
    i0: int, i1: int, half: int, theta: FloatArray,
) -> None:  # fmt: skip
    """Pitch (rad) at samples ``i0 … i1`` into ``theta`` (``i1 − i0 + 1`` values): the rate
    integrated (trapezoids) from the accelerometer's pitch at ``i0`` (:func:`_sagittal_tilt`),
    its drift removed linearly so that it ends on the accelerometer's pitch at ``i1``."""
    n = i1 - i0
    theta[0] = _sagittal_tilt(rate, acc_x, acc_z, time, i0, half)
    for i in range(n):
        dt = time[i0 + i + 1] - time[i0 + i]
        theta[i + 1] = theta[i] + 0.5 * (rate[i0 + i] + rate[i0 + i + 1]) * dt
    end = _sagittal_tilt(rate, acc_x, acc_z, time, i1, half)
    span = time[i1] - time[i0]
    for i in range(n + 1):
        theta[i] -= (theta[n] - end) * (time[i0 + i] - time[i0]) / span


@njit(cache=True, nogil=True)
def _clean(broken: NDArray[np.bool_], lo: int, hi: int) -> bool:
    """Whether no sample of ``lo … hi`` is broken."""
    for i in range(max(lo, 0), min(hi, broken.shape[0] - 1) + 1):  # noqa: SIM110 (numba)
        if broken[i]:
            return False
    return True


@njit(cache=True, nogil=True)
def anchored_pitch(
    rate: FloatArray, acc_x: FloatArray, acc_z: FloatArray, time: FloatArray,
    broken: NDArray[np.bool_], anchors: NDArray[np.int64], max_gap: int, reach: int, half: int,
) -> FloatArray:  # fmt: skip
    """(N,) sagittal pitch (rad; NaN where not covered) from the rate anchored at every sample
    of ``anchors`` (sorted mid-stance indices of one leg) on the accelerometer's pitch.

    ``broken[i]``: sample ``i`` is unusable (a gap bridged, a non-finite value) or the time
    step into it is not the recording's (dropped samples). An anchor whose tilt window holds
    a broken sample is none; two anchors are joined only when none lies between them and they
    are at most ``max_gap`` samples apart: :func:`_drift_free_pitch`. Before the first anchor
    of each run (and after its last) the rate is integrated from the anchor's pitch for up to
    ``reach`` samples, uncorrected, stopping at a broken sample (the first stride's contact
    comes before its mid-stance)."""
    n = rate.shape[0]
    out = np.full(n, np.nan)
    keep = np.zeros(anchors.shape[0], dtype=np.bool_)
    for k in range(anchors.shape[0]):
        a = anchors[k]
        keep[k] = 0 <= a < n and _clean(broken, a - half, a + half)
    good = anchors[keep]
    m = good.shape[0]
    k = 0
    while k < m:
        first = k  # a run of anchors, each joined to the next
        while (k + 1 < m and 0 < good[k + 1] - good[k] <= max_gap
               and _clean(broken, good[k] + 1, good[k + 1])):  # fmt: skip
            k += 1
        last = k
        k += 1
        a0, a1 = good[first], good[last]
        for j in range(first, last):
            i0, i1 = good[j], good[j + 1]
            theta = np.empty(i1 - i0 + 1)
            _drift_free_pitch(rate, acc_x, acc_z, time, i0, i1, half, theta)
            out[i0 : i1 + 1] = theta
        if first == last:
            out[a0] = _sagittal_tilt(rate, acc_x, acc_z, time, a0, half)
        for i in range(a0 - 1, max(a0 - reach, 0) - 1, -1):
            if broken[i] or broken[i + 1]:
                break
            out[i] = out[i + 1] - 0.5 * (rate[i] + rate[i + 1]) * (time[i + 1] - time[i])
        for i in range(a1 + 1, min(a1 + reach, n - 1) + 1):
            if broken[i]:
                break
            out[i] = out[i - 1] + 0.5 * (rate[i - 1] + rate[i]) * (time[i] - time[i - 1])
    return out


@njit(cache=True, nogil=True)
def strides_sagittal(
    rate: FloatArray, acc_x: FloatArray, acc_z: FloatArray, time: FloatArray,
    a: NDArray[np.int64], b: NDArray[np.int64], ankle_distance: float, half: int,
) -> FloatArray:  # fmt: skip
    """(K,) forward ankle displacement (m) from ``a[k]`` to ``b[k]`` in the sagittal plane.

    ``rate`` is the pitch rate (rad/s, gyroscope Y), ``acc_x``, ``acc_z`` the specific force
    (g). Pitch θ starts from the accelerometer (f_x = sin θ, f_z = −cos θ) at ``a``, averaged
    over ``a ± half`` samples, and its integration drift is removed linearly to the
    accelerometer's pitch at ``b`` (averaged the same way).
    """
    out = np.full(a.shape[0], np.nan)
    d = ankle_distance
    for k in range(a.shape[0]):
        i0, i1 = a[k], b[k]
        if i1 <= i0 or i0 < 0 or i1 >= rate.shape[0]:
            continue
        n = i1 - i0
        theta = np.empty(n + 1)
        _drift_free_pitch(rate, acc_x, acc_z, time, i0, i1, half, theta)
        span = time[i1] - time[i0]
        # forward (F) and down (D) components; X body = (cos θ, −sin θ), Z body = (sin θ, cos θ)
        vf = np.empty(n + 1)
        vd = np.empty(n + 1)
        vf[0] = -d * rate[i0] * math.cos(theta[0])
        vd[0] = d * rate[i0] * math.sin(theta[0])
        prev_f = (math.cos(theta[0]) * acc_x[i0] + math.sin(theta[0]) * acc_z[i0]) * GRAVITY
        prev_d = (-math.sin(theta[0]) * acc_x[i0] + math.cos(theta[0]) * acc_z[i0] + 1.0) * GRAVITY
        for i in range(n):
            j = i0 + i + 1
            dt = time[j] - time[j - 1]
            now_f = (
                math.cos(theta[i + 1]) * acc_x[j] + math.sin(theta[i + 1]) * acc_z[j]
            ) * GRAVITY
            now_d = (
                -math.sin(theta[i + 1]) * acc_x[j] + math.cos(theta[i + 1]) * acc_z[j] + 1.0
            ) * GRAVITY
            vf[i + 1] = vf[i] + 0.5 * (prev_f + now_f) * dt
            vd[i + 1] = vd[i] + 0.5 * (prev_d + now_d) * dt
            prev_f, prev_d = now_f, now_d
        drift = vf[n] - (-d * rate[i1] * math.cos(theta[n]))
        pos = 0.0
        for i in range(n):
            f0 = (time[i0 + i] - time[i0]) / span
            f1 = (time[i0 + i + 1] - time[i0]) / span
            dt = time[i0 + i + 1] - time[i0 + i]
            pos += 0.5 * ((vf[i] - f0 * drift) + (vf[i + 1] - f1 * drift)) * dt
        out[k] = abs(pos + d * (math.sin(theta[n]) - math.sin(theta[0])))
    return out

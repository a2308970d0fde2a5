"""Quaternion, Euler-angle and earth-frame helpers (vectorised numpy).

Conventions (``docs/conventions.md``): quaternions are scalar first ``[w, x, y, z]`` and rotate
sensor vectors into the earth frame, ``v_earth = q ⊗ v_sensor ⊗ q*``; Euler angles are ZYX
(yaw about z, pitch about the new y, roll about the new x), ``R = Rz(ψ)·Ry(θ)·Rx(φ)``.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit
from numpy.typing import ArrayLike, NDArray

from gaitscope.orientation.core.signals import check_frame

#: Quaternion of ``R_ENU←NED = [[0,1,0],[1,0,0],[0,0,-1]]`` (180° about (x+y)/√2).
ENU_FROM_NED = np.array([0.0, math.sqrt(0.5), math.sqrt(0.5), 0.0])


@njit(cache=True, nogil=True)
def _multiply_rows(
    p: NDArray[np.float64], q: NDArray[np.float64], out: NDArray[np.float64]
) -> None:
    """Row-wise product of (N, 4) or (1, 4) arrays into (N, 4) ``out``."""
    step_p = 1 if p.shape[0] > 1 else 0
    step_q = 1 if q.shape[0] > 1 else 0
    for i in range(out.shape[0]):
        a = i * step_p
        b = i * step_q
        pw, px, py, pz = p[a, 0], p[a, 1], p[a, 2], p[a, 3]
        qw, qx, qy, qz = q[b, 0], q[b, 1], q[b, 2], q[b, 3]
        out[i, 0] = pw * qw - px * qx - py * qy - pz * qz
        out[i, 1] = pw * qx + px * qw + py * qz - pz * qy
        out[i, 2] = pw * qy - px * qz + py * qw + pz * qx
        out[i, 3] = pw * qz + px * qy - py * qx + pz * qw


def quat_multiply(p: ArrayLike, q: ArrayLike) -> NDArray[np.float64]:
    """Hamilton product ``p ⊗ q`` of (..., 4) arrays (broadcast)."""
    p = np.asarray(p, dtype=np.float64)
    q = np.asarray(q, dtype=np.float64)
    if p.ndim <= 2 and q.ndim <= 2 and max(p.ndim, q.ndim) == 2:
        p2 = np.ascontiguousarray(p.reshape(-1, 4))
        q2 = np.ascontiguousarray(q.reshape(-1, 4))
        n = max(p2.shape[0], q2.shape[0])
        if p2.shape[0] in (1, n) and q2.shape[0] in (1, n):
            out = np.empty((n, 4))
            _multiply_rows(p2, q2, out)
            return out
    pw, px, py, pz = np.moveaxis(p, -1, 0)
    qw, qx, qy, qz = np.moveaxis(q, -1, 0)
    return np.stack(
        [
            pw * qw - px * qx - py * qy - pz * qz,
            pw * qx + px * qw + py * qz - pz * qy,
            pw * qy - px * qz + py * qw + pz * qx,
            pw * qz + px * qy - py * qx + pz * qw,
        ],
        axis=-1,
    )


def quat_conjugate(q: ArrayLike) -> NDArray[np.float64]:
    """Conjugate (the inverse of a unit quaternion)."""
    out = np.array(q, dtype=np.float64)
    out[..., 1:] *= -1.0
    return out


def quat_normalize(q: ArrayLike) -> NDArray[np.float64]:
    """Unit quaternions (NaN rows stay NaN)."""
    q = np.asarray(q, dtype=np.float64)
    return q / np.linalg.norm(q, axis=-1, keepdims=True)


def quat_rotate(q: ArrayLike, v: ArrayLike) -> NDArray[np.float64]:
    """Rotate vectors ``v`` (..., 3) by ``q`` (..., 4): ``q ⊗ v ⊗ q*``."""
    return np.einsum("...ij,...j->...i", quat_to_matrix(q), np.asarray(v, dtype=np.float64))


def quat_to_matrix(q: ArrayLike) -> NDArray[np.float64]:
    """Rotation matrices (..., 3, 3) of unit quaternions (..., 4)."""
    w, x, y, z = np.moveaxis(np.asarray(q, dtype=np.float64), -1, 0)
    return np.stack(
        [
            np.stack([1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)], -1),
            np.stack([2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)], -1),
            np.stack([2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)], -1),
        ],
        axis=-2,
    )


def quat_from_matrix(m: ArrayLike) -> NDArray[np.float64]:
    """Unit quaternions (w ≥ 0) of rotation matrices (..., 3, 3) (Shepperd's method)."""
    m = np.asarray(m, dtype=np.float64)
    shape = m.shape[:-2]
    m = m.reshape(-1, 3, 3)
    out = np.empty((m.shape[0], 4))
    trace = m[:, 0, 0] + m[:, 1, 1] + m[:, 2, 2]
    for i in range(m.shape[0]):
        r = m[i]
        t = trace[i]
        if t > max(r[0, 0], r[1, 1], r[2, 2]):
            s = math.sqrt(1.0 + t) * 2
            q = [
                0.25 * s,
                (r[2, 1] - r[1, 2]) / s,
                (r[0, 2] - r[2, 0]) / s,
                (r[1, 0] - r[0, 1]) / s,
            ]
        elif r[0, 0] >= r[1, 1] and r[0, 0] >= r[2, 2]:
            s = math.sqrt(1.0 + r[0, 0] - r[1, 1] - r[2, 2]) * 2
            q = [
                (r[2, 1] - r[1, 2]) / s,
                0.25 * s,
                (r[0, 1] + r[1, 0]) / s,
                (r[0, 2] + r[2, 0]) / s,
            ]
        elif r[1, 1] >= r[2, 2]:
            s = math.sqrt(1.0 + r[1, 1] - r[0, 0] - r[2, 2]) * 2
            q = [
                (r[0, 2] - r[2, 0]) / s,
                (r[0, 1] + r[1, 0]) / s,
                0.25 * s,
                (r[1, 2] + r[2, 1]) / s,
            ]
        else:
            s = math.sqrt(1.0 + r[2, 2] - r[0, 0] - r[1, 1]) * 2
            q = [
                (r[1, 0] - r[0, 1]) / s,
                (r[0, 2] + r[2, 0]) / s,
                (r[1, 2] + r[2, 1]) / s,
                0.25 * s,
            ]
        out[i] = q if q[0] >= 0 else [-c for c in q]
    return quat_normalize(out).reshape(*shape, 4)


def euler_to_quat(yaw: ArrayLike, pitch: ArrayLike, roll: ArrayLike) -> NDArray[np.float64]:
    """Quaternions of ZYX Euler angles in radians: ``q = qz(yaw) ⊗ qy(pitch) ⊗ qx(roll)``."""
    hy, hp, hr = (np.asarray(a, dtype=np.float64) / 2 for a in (yaw, pitch, roll))
    cy, sy, cp, sp, cr, sr = np.cos(hy), np.sin(hy), np.cos(hp), np.sin(hp), np.cos(hr), np.sin(hr)
    return np.stack(
        [
            cy * cp * cr + sy * sp * sr,
            cy * cp * sr - sy * sp * cr,
            cy * sp * cr + sy * cp * sr,
            sy * cp * cr - cy * sp * sr,
        ],
        axis=-1,
    )


def quat_to_euler(q: ArrayLike) -> NDArray[np.float64]:
    """(..., 3) ZYX Euler angles yaw, pitch, roll in radians of unit quaternions."""
    return np.stack(euler_angles(q), axis=-1)


def euler_angles(
    q: ArrayLike, *, degrees: bool = False
) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
    """:func:`quat_to_euler`'s yaw, pitch and roll as three (...,) arrays, in radians, or in
    degrees converted in place (the same values as ``np.degrees`` of them, without the
    stacked (..., 3) arrays: 35 MB for one algorithm's 1-hour angles)."""
    w, x, y, z = np.moveaxis(np.asarray(q, dtype=np.float64), -1, 0)
    yaw = np.arctan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))
    pitch = np.arcsin(np.clip(2 * (w * y - z * x), -1.0, 1.0))
    roll = np.arctan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y))
    if degrees:
        if isinstance(yaw, np.ndarray):  # a single quaternion gives scalars: no out
            return tuple(np.degrees(a, out=a) for a in (yaw, pitch, roll))  # type: ignore[return-value]
        return np.degrees(yaw), np.degrees(pitch), np.degrees(roll)
    return yaw, pitch, roll


def change_frame(q: ArrayLike, source: str, target: str) -> NDArray[np.float64]:
    """Express body-to-earth quaternions given in earth frame ``source`` in ``target``."""
    check_frame(source)
    check_frame(target)
    q = np.asarray(q, dtype=np.float64)
    if source == target:
        return q
    # ENU←NED is a 180° rotation, its own inverse; the conjugate keeps round trips exact
    # (q, not −q).
    return quat_multiply(ENU_FROM_NED if target == "ENU" else quat_conjugate(ENU_FROM_NED), q)


def quat_from_acc_mag(acc: ArrayLike, mag: ArrayLike | None) -> NDArray[np.float64]:
    """Body-to-NED quaternion of one accelerometer (specific force) and magnetometer sample.

    Down is opposite the specific force; north is the horizontal part of the magnetic field.
    Without a magnetometer the yaw is 0 (tilt only).
    """
    f = np.asarray(acc, dtype=np.float64)
    down = -f / np.linalg.norm(f)
    if mag is None:
        pitch = math.asin(float(np.clip(-down[0], -1.0, 1.0)))
        roll = math.atan2(float(down[1]), float(down[2]))
        return euler_to_quat(0.0, pitch, roll)
    m = np.asarray(mag, dtype=np.float64)
    east = np.cross(down, m)
    east /= np.linalg.norm(east)
    north = np.cross(east, down)
    # Rows are the earth axes in body coordinates: R_earth←body.
    return quat_from_matrix(np.stack([north, east, down]))

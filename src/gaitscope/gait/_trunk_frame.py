"""A trunk unit's accelerations in a heading-free, gravity-aligned frame, and its yaw rate.

The vertical is the direction of the slowly varying specific force (low-passed at
``GRAVITY_FILTER_HZ``: the mean "up" in body axes), so the sensor may sit tilted on the back.
The forward direction is the body X axis projected onto the horizontal. Vertical acceleration
is positive up, forward acceleration positive forward (g, gravity removed from the vertical);
the yaw rate is the rotation rate about the downward vertical (°/s, positive clockwise seen
from above, as NED yaw), roll and pitch rates those about the horizontal forward and right
axes.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cached_property

import numpy as np
from numba import njit

from gaitscope.gait._lowpass_kernel import filtfilt_three
from gaitscope.gait._signal import (
    ONE_CALL_SAMPLES,
    _all_finite,
    fill_gaps,
    lowpass_plan,
    smooth_lowpass_many,
    smooth_lowpass_q,
)
from gaitscope.gait._smooth_kernel import block_means, interp_blocks
from gaitscope.gait._types import FloatArray, GaitUnit

#: Low-pass cut-off (Hz) that leaves gravity (the sensor's slowly changing tilt).
GRAVITY_FILTER_HZ = 0.25


@dataclass(frozen=True, eq=False)
class TrunkFrame:
    """Vertical and forward acceleration (g); yaw, roll and pitch rate (°/s) of a trunk unit.

    ``gravity_axes`` are the low-passed specific force's x, y and z in body axes ((N,) each);
    ``gravity`` is them as (N, 3); ``up``, ``forward_axis`` and ``lateral_axis`` (right) are
    (N, 3) unit vectors in body axes. All four are built when first read (no algorithm needs
    them to find steps and turns).
    """

    gravity_axes: tuple[FloatArray, FloatArray, FloatArray]
    vertical: FloatArray
    forward: FloatArray
    yaw_rate: FloatArray | None
    roll_rate: FloatArray | None
    pitch_rate: FloatArray | None

    @cached_property
    def gravity(self) -> FloatArray:
        """(N, 3) low-passed specific force (g) in body axes."""
        return np.column_stack(self.gravity_axes)

    @cached_property
    def _axes(self) -> tuple[FloatArray, FloatArray, FloatArray]:
        return _frame_axes(self.gravity)

    @property
    def up(self) -> FloatArray:
        """(N, 3) unit up vector in body axes."""
        return self._axes[0]

    @property
    def forward_axis(self) -> FloatArray:
        """(N, 3) unit forward vector (body X made horizontal) in body axes."""
        return self._axes[1]

    @property
    def lateral_axis(self) -> FloatArray:
        """(N, 3) unit right vector (forward × up) in body axes."""
        return self._axes[2]


def trunk_frame(unit: GaitUnit) -> TrunkFrame:
    """The frame of the module docstring (computed once per unit); needs a 3-axis
    accelerometer."""
    return unit.derived("trunk_frame", lambda: _trunk_frame(unit))


@njit(cache=True, nogil=True, inline="always")
def _unit_axes(
    ux: float, uy: float, uz: float
) -> tuple[float, float, float, float, float, float, float, float, float]:
    """Unit up, forward (body X minus its vertical part) and lateral (forward × up) axes from
    the low-passed specific force (ux, uy, uz)."""
    norm = max(math.sqrt(ux * ux + uy * uy + uz * uz), 1e-9)
    ux, uy, uz = ux / norm, uy / norm, uz / norm
    fx, fy, fz = 1.0 - ux * ux, -uy * ux, -uz * ux  # body X minus its vertical part
    norm = max(math.sqrt(fx * fx + fy * fy + fz * fz), 1e-9)
    fx, fy, fz = fx / norm, fy / norm, fz / norm
    lx, ly, lz = fy * uz - fz * uy, fz * ux - fx * uz, fx * uy - fy * ux  # forward × up
    return ux, uy, uz, fx, fy, fz, lx, ly, lz


@njit(cache=True, nogil=True)
def _frame_axes(up: FloatArray) -> tuple[FloatArray, FloatArray, FloatArray]:
    """Per sample: unit up, forward and lateral axes (each (N, 3), body axes)."""
    n = up.shape[0]
    axes = np.empty((3, n, 3))
    for i in range(n):
        ux, uy, uz, fx, fy, fz, lx, ly, lz = _unit_axes(up[i, 0], up[i, 1], up[i, 2])
        axes[0, i, 0], axes[0, i, 1], axes[0, i, 2] = ux, uy, uz
        axes[1, i, 0], axes[1, i, 1], axes[1, i, 2] = fx, fy, fz
        axes[2, i, 0], axes[2, i, 1], axes[2, i, 2] = lx, ly, lz
    return axes[0], axes[1], axes[2]


@njit(cache=True, nogil=True)
def _project(
    acc: tuple[FloatArray, FloatArray, FloatArray],
    gyr: tuple[FloatArray, FloatArray, FloatArray],
    up: tuple[FloatArray, FloatArray, FloatArray],
    has_gyr: bool,
) -> tuple[FloatArray, FloatArray, FloatArray, FloatArray, FloatArray]:
    """Per sample: vertical (−1 g) and forward acceleration; yaw, roll and pitch rates (empty
    without gyroscope). Every input is one contiguous array per axis, so that the loop runs on
    vector registers; each output is an array of its own (a (5, N) one is past the size
    glibc's malloc maps fresh from the system, zero pages faulted in on every call)."""
    ax, ay, az = acc
    gx, gy, gz = gyr
    px, py, pz = up
    n = ax.shape[0]
    m = n if has_gyr else 0
    vertical, forward = np.empty(n), np.empty(n)
    yaw, roll, pitch = np.empty(m), np.empty(m), np.empty(m)
    if has_gyr:
        for i in range(n):
            ux, uy, uz, fx, fy, fz, lx, ly, lz = _unit_axes(px[i], py[i], pz[i])
            a0, a1, a2 = ax[i], ay[i], az[i]
            vertical[i] = a0 * ux + a1 * uy + a2 * uz - 1.0
            forward[i] = a0 * fx + a1 * fy + a2 * fz
            g0, g1, g2 = gx[i], gy[i], gz[i]
            yaw[i] = -(g0 * ux + g1 * uy + g2 * uz)
            roll[i] = g0 * fx + g1 * fy + g2 * fz
            pitch[i] = g0 * lx + g1 * ly + g2 * lz
    else:
        for i in range(n):
            ux, uy, uz, fx, fy, fz, lx, ly, lz = _unit_axes(px[i], py[i], pz[i])
            a0, a1, a2 = ax[i], ay[i], az[i]
            vertical[i] = a0 * ux + a1 * uy + a2 * uz - 1.0
            forward[i] = a0 * fx + a1 * fy + a2 * fz
    return vertical, forward, yaw, roll, pitch


@njit(cache=True, nogil=True)
def _finite_copies(
    x: FloatArray, y: FloatArray, z: FloatArray
) -> tuple[FloatArray, FloatArray, FloatArray, bool]:
    """Contiguous copies of three axes (of one length, any strides: the columns of an (N, 3)
    array are read row by row) and whether every value is finite, in one pass (``v - v`` is
    0 for a finite value, NaN for a NaN or an infinity; four sums of them, so that the adds
    do not wait on each other)."""
    n = x.shape[0]
    cx, cy, cz = np.empty(n), np.empty(n), np.empty(n)
    s0 = s1 = s2 = s3 = 0.0
    i = 0
    while i + 4 <= n:
        for j in range(i, i + 4):
            cx[j], cy[j], cz[j] = x[j], y[j], z[j]
        s0 += (x[i] - x[i]) + (y[i] - y[i]) + (z[i] - z[i])
        s1 += (x[i + 1] - x[i + 1]) + (y[i + 1] - y[i + 1]) + (z[i + 1] - z[i + 1])
        s2 += (x[i + 2] - x[i + 2]) + (y[i + 2] - y[i + 2]) + (z[i + 2] - z[i + 2])
        s3 += (x[i + 3] - x[i + 3]) + (y[i + 3] - y[i + 3]) + (z[i + 3] - z[i + 3])
        i += 4
    for j in range(i, n):
        cx[j], cy[j], cz[j] = x[j], y[j], z[j]
        s0 += (x[j] - x[j]) + (y[j] - y[j]) + (z[j] - z[j])
    return cx, cy, cz, s0 + s1 + s2 + s3 == 0.0


def _axes_of(unit: GaitUnit, sensor: str) -> tuple[FloatArray, FloatArray, FloatArray]:
    """The sensor's x, y and z, gaps bridged, one contiguous array each: copies made in one
    pass when every value is finite (nothing to bridge), else :func:`fill_gaps` per axis."""
    axes = tuple(unit.axis(sensor, a) for a in "xyz")
    cx, cy, cz, finite = _finite_copies(*axes)
    if finite and set(getattr(unit, sensor)) == {"x", "y", "z"}:  # every axis: finite
        unit.remember(f"finite:{sensor}", True)  # (GaitUnit.usable scans it no more)
    if finite:
        return cx, cy, cz
    x, y, z = (np.ascontiguousarray(fill_gaps(a)) for a in axes)
    return x, y, z


@njit(cache=True, nogil=True)
def _frame_kernel(
    ax: FloatArray, ay: FloatArray, az: FloatArray, gx: FloatArray, gy: FloatArray,
    gz: FloatArray, has_gyr: bool, q: int, coef: FloatArray, pad: int,
) -> tuple[bool, tuple[FloatArray, FloatArray, FloatArray], tuple[FloatArray, ...]]:  # fmt: skip
    """:func:`_trunk_frame` of finite sensors in one call: the accelerometer's (and
    gyroscope's) axes copied contiguous, the gravity as :func:`smooth_lowpass_many` gives it
    (block means of ``q`` samples, low-passed together with ``coef`` and ``pad``, interpolated
    back), and :func:`_project`'s five signals; ``False`` first when a value is not finite
    (the caller then bridges it, one kernel at a time)."""
    n = ax.shape[0]
    empty = np.zeros(0)
    fail = (False, (empty, empty, empty), (empty, empty, empty, empty, empty))
    cx, cy, cz, finite = _finite_copies(ax, ay, az)
    if not finite:
        return fail
    rx, ry, rz = cx, cy, cz
    if has_gyr:
        rx, ry, rz, finite = _finite_copies(gx, gy, gz)
        if not finite:
            return fail
    mx, my, mz = block_means(cx, q), block_means(cy, q), block_means(cz, q)
    if pad < 0:
        sx, sy, sz = mx.copy(), my.copy(), mz.copy()
    elif _all_finite(mx) and _all_finite(my) and _all_finite(mz):
        sx, sy, sz = filtfilt_three(coef, mx, pad, coef, my, pad, coef, mz, pad)
    else:
        return fail
    ux, uy, uz = np.empty(n), np.empty(n), np.empty(n)
    interp_blocks(sx, q, n, ux)
    interp_blocks(sy, q, n, uy)
    interp_blocks(sz, q, n, uz)
    out = _project((cx, cy, cz), (rx, ry, rz), (ux, uy, uz), has_gyr)
    return True, (ux, uy, uz), out


def _trunk_frame(unit: GaitUnit) -> TrunkFrame:
    has_gyr = unit.has("gyr", ("x", "y", "z"))
    q = smooth_lowpass_q(unit.n_samples, GRAVITY_FILTER_HZ, unit.fs)
    done = False
    if q > 1 and unit.n_samples <= ONE_CALL_SAMPLES:
        ax, ay, az = (unit.axis("acc", a) for a in "xyz")
        rx, ry, rz = (unit.axis("gyr", a) for a in "xyz") if has_gyr else (ax, ay, az)
        coef, pad = lowpass_plan(unit.n_samples // q, GRAVITY_FILTER_HZ, unit.fs / q)
        done, (gx, gy, gz), out = _frame_kernel(ax, ay, az, rx, ry, rz, has_gyr, q, coef, pad)
    if done:
        for sensor in ("acc", "gyr") if has_gyr else ("acc",):
            if set(getattr(unit, sensor)) == {"x", "y", "z"}:  # every axis: finite
                unit.remember(f"finite:{sensor}", True)  # (GaitUnit.usable scans it no more)
    else:  # a value not finite, a recording too short for blocks or long: kernel by kernel
        acc = _axes_of(unit, "acc")  # bridged, contiguous: nothing left to bridge
        gx, gy, gz = smooth_lowpass_many(acc, GRAVITY_FILTER_HZ, unit.fs, finite=True)
        gyr = _axes_of(unit, "gyr") if has_gyr else acc  # (not read without gyroscope)
        out = _project(acc, gyr, (gx, gy, gz), has_gyr)
    if not has_gyr:
        return TrunkFrame((gx, gy, gz), out[0], out[1], None, None, None)
    return TrunkFrame((gx, gy, gz), out[0], out[1], out[2], out[3], out[4])

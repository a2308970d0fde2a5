"""Synthetic calibration sessions with known truth, built from the inverse models.

Raw samples are ``raw = S·D·x + b`` (ellipsoid), ``raw = (a − b)/k`` (two-point) or
``raw = k·ω + b`` (gyroscope), with ``x`` the true physical vector in body axes, as in
``docs/conventions.md``. Nothing here calls the code under test.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray
from scipy.spatial.transform import Rotation, Slerp

FS = 100.0


def cube_directions() -> NDArray[np.float64]:
    """26 unit directions: cube faces, edges and corners."""
    d = np.array(
        [
            [i, j, k]
            for i in (-1, 0, 1)
            for j in (-1, 0, 1)
            for k in (-1, 0, 1)
            if (i, j, k) != (0, 0, 0)
        ]
    )
    return d / np.linalg.norm(d, axis=1, keepdims=True)


def static_poses(
    directions: NDArray[np.float64],
    rest_s: float = 2.0,
    move_s: float = 1.0,
    fs: float = FS,
) -> tuple[NDArray[np.float64], list[tuple[int, int]]]:
    """Unit vectors (N, 3) resting along each direction, joined by smooth slerps; rest intervals."""
    out = []
    intervals = []
    n_rest, n_move = int(rest_s * fs), int(move_s * fs)
    pos = 0
    for i, d in enumerate(directions):
        out.append(np.repeat(d[None, :], n_rest, axis=0))
        intervals.append((pos, pos + n_rest))
        pos += n_rest
        if i + 1 < len(directions):
            a, b = d, directions[i + 1]
            rot, _ = Rotation.align_vectors(b[None, :], a[None, :])
            s = Slerp([0.0, 1.0], Rotation.concatenate([Rotation.identity(), rot]))
            u = 0.5 - 0.5 * np.cos(np.linspace(0, np.pi, n_move + 2)[1:-1])
            out.append(s(u).apply(a))
            pos += n_move
    return np.concatenate(out), intervals


def sphere_sweep(n: int, rng: np.random.Generator, turns: float = 6.0) -> NDArray[np.float64]:
    """A smooth path of unit vectors wandering over the whole sphere."""
    t = np.linspace(0, 1, n)
    theta = np.arccos(np.clip(np.cos(np.pi * t * turns / 2) * 0.98, -1, 1))
    phi = 2 * np.pi * turns * t + 0.3 * np.sin(7 * np.pi * t)
    v = np.column_stack([np.sin(theta) * np.cos(phi), np.sin(theta) * np.sin(phi), np.cos(theta)])
    return v @ Rotation.random(random_state=rng).as_matrix().T


def circle(n: int, axis: NDArray[np.float64], tilt_deg: float = 60.0) -> NDArray[np.float64]:
    """A field vector at ``tilt_deg`` from ``axis`` turned once about it (one-axis rotation)."""
    axis = axis / np.linalg.norm(axis)
    perp = np.cross(axis, [0.3, 0.5, 0.8])
    perp /= np.linalg.norm(perp)
    v0 = np.cos(np.radians(tilt_deg)) * axis + np.sin(np.radians(tilt_deg)) * perp
    angles = np.linspace(0, 2 * np.pi, n)
    return Rotation.from_rotvec(angles[:, None] * axis).apply(v0)


def ellipsoid_raw(
    x: NDArray[np.float64],
    S: NDArray[np.float64],
    b: NDArray[np.float64],
    signs: NDArray[np.float64],
    noise: float,
    rng: np.random.Generator,
    quantise: bool = True,
) -> NDArray[np.float64]:
    """raw = S·D·x + b + noise (counts), rounded like a converter."""
    raw = (x * signs) @ S.T + b + rng.normal(0.0, noise, x.shape)
    return np.round(raw) if quantise else raw


def random_symmetric_gain(
    rng: np.random.Generator, gain: float, skew: float = 0.02
) -> NDArray[np.float64]:
    """A symmetric S near gain·I with ±5 % gains and ``skew`` relative off-diagonal terms."""
    S = np.diag(gain * (1 + rng.uniform(-0.05, 0.05, 3)))
    for i, j in ((0, 1), (0, 2), (1, 2)):
        S[i, j] = S[j, i] = gain * rng.uniform(-skew, skew)
    return S


def turn_session(
    angles_deg: list[float],
    rest_s: float = 2.0,
    turn_s: float = 1.5,
    fs: float = FS,
) -> tuple[NDArray[np.float64], NDArray[np.float64], list[tuple[int, int]]]:
    """True rate (°/s) of turns by ``angles_deg`` with rests between; time (s) and turn intervals.

    Each turn follows a raised-cosine rate profile, so its integral is exactly the angle.
    """
    rate = [np.zeros(int(rest_s * fs))]
    turns = []
    pos = rate[0].size
    n = int(turn_s * fs)
    for angle in angles_deg:
        u = np.arange(n) / n
        profile = 1 - np.cos(2 * np.pi * u)  # mean 1 over the turn
        rate.append(angle / turn_s * profile)
        turns.append((pos, pos + n))
        pos += n
        rate.append(np.zeros(int(rest_s * fs)))
        pos += rate[-1].size
    w = np.concatenate(rate)
    return np.arange(w.size) / fs, w, turns


def _pose_with_axis_up(axis: int, up: bool) -> Rotation:
    """Body→NED rotation with body ``axis`` pointing up (``up``) or down."""
    target = np.zeros(3)
    target[axis] = 1.0 if up else -1.0
    rot, _ = Rotation.align_vectors([[0.0, 0.0, -1.0]], [target])  # body axis → earth up
    return rot


def ferraris_session(
    fs: float = FS,
    rest_s: float = 3.0,
    move_s: float = 1.5,
    turn_s: float = 4.0,
    turn_deg: float = 360.0,
) -> tuple[NDArray[np.float64], NDArray[np.float64], dict[str, tuple[int, int]]]:
    """True specific force (g) and body rate (°/s) of a Ferraris session, and its sections.

    Six rests (each axis up, then down), then a turn of ``turn_deg`` about each axis while it
    points up. Between poses the unit moves smoothly (geodesic, raised-cosine speed), so the
    gyroscope sees the transitions too.
    """
    f_up = np.array([0.0, 0.0, -1.0])
    acc: list[NDArray[np.float64]] = []
    gyr: list[NDArray[np.float64]] = []
    sections: dict[str, tuple[int, int]] = {}
    pos = 0
    current = _pose_with_axis_up(0, True)

    def rest(name: str | None) -> None:
        nonlocal pos
        n = int(rest_s * fs)
        acc.append(np.repeat(current.inv().apply(f_up)[None, :], n, axis=0))
        gyr.append(np.zeros((n, 3)))
        if name:
            sections[name] = (pos + int(0.2 * fs), pos + n - int(0.2 * fs))
        pos += n

    def move(target: Rotation) -> None:
        nonlocal pos, current
        n = int(move_s * fs)
        v = (current.inv() * target).as_rotvec()
        u = np.arange(n) / n
        frac = 0.5 - 0.5 * np.cos(np.pi * u)
        speed = 0.5 * np.pi * np.sin(np.pi * u) / move_s
        path = current * Rotation.from_rotvec(frac[:, None] * v)
        acc.append(path.inv().apply(f_up))
        gyr.append(np.degrees(speed[:, None] * v[None, :]))
        current = target
        pos += n

    def turn(axis: int, name: str) -> None:
        nonlocal pos
        n = int(turn_s * fs)
        u = np.arange(n) / n
        e = np.eye(3)[axis]
        angle = np.radians(turn_deg) * (u - np.sin(2 * np.pi * u) / (2 * np.pi))
        rate = np.degrees(np.radians(turn_deg) / turn_s * (1 - np.cos(2 * np.pi * u)))
        path = current * Rotation.from_rotvec(angle[:, None] * e)
        acc.append(path.inv().apply(f_up))
        gyr.append(rate[:, None] * e)
        sections[name] = (pos, pos + n)
        pos += n

    rest(None)
    for axis in range(3):
        for up, tag in ((True, "p"), (False, "a")):
            move(_pose_with_axis_up(axis, up))
            rest(f"{'xyz'[axis]}_{tag}")
    for axis in range(3):
        move(_pose_with_axis_up(axis, True))
        rest(None)
        turn(axis, f"{'xyz'[axis]}_rot")
        rest(None)
    return np.concatenate(acc), np.concatenate(gyr), sections

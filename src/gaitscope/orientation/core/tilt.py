"""Gravity decomposition: segment pitch and roll from the accelerometer alone.

Inputs are specific force in g (``docs/conventions.md``: an axis pointing up reads +1 g, so a
level sensor with Z down reads (0, 0, −1) g). At rest a segment pitched by θ and rolled by φ
reads ``f = (sin θ, −cos θ·sin φ, −cos θ·cos φ)``.

Notes
-----
The lab's code computed leg pitch as ``atan2(a_z, a_x) − 90°`` and trunk pitch and roll as
``atan2(√(a_y² + a_z²), a_x) − 90°`` and ``atan2(a_y, a_z)``. Its calibrated accelerometers
read +1 g along the axis pointing *down* (the opposite sign of specific force), i.e.
``a = −f``. With GaitScope's calibration these are the same formulas applied to ``−f``:

* leg pitch ``atan2(−f_z, −f_x) − 90° = atan2(f_x, −f_z)``, wrapped to (−180°, 180°]
  (the lab's ``correct_quad_shifts`` added 360° to values below −290° instead);
* trunk pitch ``atan2(√(f_y² + f_z²), −f_x) − 90° = atan2(f_x, √(f_y² + f_z²))``;
* trunk roll ``atan2(−f_y, −f_z)``.

All three give 0 for an upright (Z down) segment at rest.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray


def leg_pitch(acc_x: ArrayLike, acc_z: ArrayLike) -> NDArray[np.float64]:
    """Pitch of a biaxial (X, Z) leg accelerometer in degrees, in (−180°, 180°].

    Parameters
    ----------
    acc_x, acc_z
        (N,) specific force along body X (forward) and Z (down along the segment), in g
        (any common unit works: only the direction is used).

    Returns
    -------
    (N,) pitch in degrees; positive swings the distal end forward. NaN where an input is NaN.
    """
    fx = np.asarray(acc_x, dtype=np.float64)
    fz = np.asarray(acc_z, dtype=np.float64)
    return _degrees(np.arctan2(fx, -fz))


def tilt_from_acc(
    acc_x: ArrayLike, acc_y: ArrayLike, acc_z: ArrayLike
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Pitch and roll of a triaxial accelerometer in degrees (ZYX convention).

    Parameters
    ----------
    acc_x, acc_y, acc_z
        (N,) specific force along body X, Y, Z (any common unit).

    Returns
    -------
    pitch
        (N,) degrees in [−90°, 90°].
    roll
        (N,) degrees in (−180°, 180°].
    """
    fx = np.asarray(acc_x, dtype=np.float64)
    fy = np.asarray(acc_y, dtype=np.float64)
    fz = np.asarray(acc_z, dtype=np.float64)
    return _degrees(np.arctan2(fx, np.hypot(fy, fz))), _degrees(np.arctan2(-fy, -fz))


def _degrees(radians: NDArray[np.float64]) -> NDArray[np.float64]:
    """``np.degrees`` of a fresh array, in place (one (N,) array made, not two); a scalar
    (a single sample) is converted as ``np.degrees`` does."""
    if isinstance(radians, np.ndarray):
        return np.degrees(radians, out=radians)
    return np.degrees(radians)

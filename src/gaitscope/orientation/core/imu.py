"""Inputs and outputs shared by the 3-D estimators (SI units, NED internally).

Every 3-D kernel works in NED; :func:`finish` expresses the result in the requested frame. The
initial orientation comes from the first sample whose accelerometer (and magnetometer, when
given) is usable.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

from gaitscope.orientation.core.inputs import as_triad, finite_rows, same_length, usable_vectors
from gaitscope.orientation.core.quaternion import change_frame, quat_from_acc_mag
from gaitscope.orientation.core.signals import Orientation, check_frame, check_fs


@dataclass(frozen=True)
class ImuInputs:
    """Checked 3-D inputs: arrays (N, 3), usability masks and the initial NED quaternion.

    The SI values are ``gyr * gyr_scale`` (rad/s) and ``acc * acc_scale`` (m/s²): the scales
    are 1 unless the arrays are a unit's calibrated °/s and g, read in place
    (:func:`prepare_scaled_imu`), for a kernel that scales each value as it reads it.
    """

    gyr: NDArray[np.float64]
    acc: NDArray[np.float64]
    mag: NDArray[np.float64] | None
    fs: float
    gyr_ok: NDArray[np.bool_]
    acc_ok: NDArray[np.bool_]
    mag_ok: NDArray[np.bool_]
    q0: NDArray[np.float64]
    mag_dead: bool = False
    gyr_scale: float = 1.0
    acc_scale: float = 1.0

    @property
    def dt(self) -> float:
        """Sampling period in s."""
        return 1.0 / self.fs

    @property
    def n_samples(self) -> int:
        """Number of samples N."""
        return int(self.gyr.shape[0])

    @property
    def mag_or_empty(self) -> NDArray[np.float64]:
        """The magnetometer, or an (N, 3) zero array when there is none (for kernels)."""
        return self.mag if self.mag is not None else np.zeros_like(self.acc)

    @property
    def skipped(self) -> NDArray[np.bool_]:
        """Samples where an input was NaN or had zero norm."""
        bad = ~self.gyr_ok | ~self.acc_ok
        if self.mag is not None:
            bad |= ~self.mag_ok
        if self.mag_dead:
            bad[:] = True
        return bad


def prepare_imu(owner: str, gyr: Any, acc: Any, mag: Any, fs: Any) -> ImuInputs:
    """Check shapes, lengths, NaN and zero-norm samples; compute the initial orientation.

    Dead sensors (NaN in every sample, as calibration reports a dead channel) do not raise: a
    dead magnetometer gives a 6-D result with every sample flagged; a dead accelerometer leaves
    no reference for the attitude, so the result is NaN throughout (the gyroscope is masked).
    """
    rate = check_fs(fs, owner)
    g = as_triad(owner, "gyr", gyr)
    a = as_triad(owner, "acc", acc)
    m = None if mag is None else as_triad(owner, "mag", mag)
    same_length(owner, gyr=g, acc=a, mag=m)
    gyr_ok = finite_rows(g)
    acc_ok = usable_vectors(owner, "acc", a)
    mag_dead = False
    if m is not None:
        mag_ok = usable_vectors(owner, "mag", m)
        if not np.any(mag_ok):
            m, mag_ok, mag_dead = None, np.ones_like(acc_ok), True
    else:
        mag_ok = np.ones_like(acc_ok)
    if not np.any(acc_ok):
        g = np.full_like(g, np.nan)
        gyr_ok = np.zeros_like(gyr_ok)
        return ImuInputs(g, a, m, rate, gyr_ok, acc_ok, mag_ok, np.array([1.0, 0, 0, 0]), mag_dead)
    both = acc_ok & mag_ok
    if not np.any(both):
        raise_no_common(owner)
    i = int(np.flatnonzero(both)[0])
    q0 = quat_from_acc_mag(a[i], None if m is None else m[i])
    return ImuInputs(g, a, m, rate, gyr_ok, acc_ok, mag_ok, q0, mag_dead)


def prepare_scaled_imu(
    owner: str,
    gyr: NDArray[np.float64],
    acc: NDArray[np.float64],
    mag: NDArray[np.float64],
    fs: Any,
    gyr_scale: float,
    acc_scale: float,
) -> ImuInputs | None:
    """:func:`prepare_imu` of ``gyr * gyr_scale``, ``acc * acc_scale`` and ``mag`` (float64
    (N, 3) arrays, any layout) without making those products: the checks scale each value as
    they read it, and the inputs keep the arrays as given with their scales. The masks and
    the initial orientation are those of the SI copies, value for value.

    None when the accelerometer or the magnetometer is dead (no usable sample): the caller
    then passes SI copies to :func:`prepare_imu`, which handles those cases.
    """
    rate = check_fs(fs, owner)
    same_length(owner, gyr=gyr, acc=acc, mag=mag)
    gyr_ok = finite_rows(gyr, gyr_scale)
    acc_ok = usable_vectors(owner, "acc", acc, acc_scale)
    mag_ok = usable_vectors(owner, "mag", mag)
    if not np.any(acc_ok) or not np.any(mag_ok):
        return None
    both = acc_ok & mag_ok
    if not np.any(both):
        raise_no_common(owner)
    i = int(np.flatnonzero(both)[0])
    q0 = quat_from_acc_mag(acc[i] * acc_scale, mag[i])
    return ImuInputs(
        gyr, acc, mag, rate, gyr_ok, acc_ok, mag_ok, q0, gyr_scale=gyr_scale, acc_scale=acc_scale
    )


def raise_no_common(owner: str) -> None:
    """No sample has both a usable accelerometer and magnetometer."""
    from gaitscope.exceptions import GaitScopeError

    raise GaitScopeError(
        f"{owner}: no sample has both a usable accelerometer and magnetometer; the initial "
        "orientation is undefined"
    )


def finish(
    name: str,
    quat_ned: NDArray[np.float64],
    frame: str,
    params: dict[str, Any],
    imu: ImuInputs,
    extra: dict[str, NDArray[Any]] | None = None,
) -> Orientation:
    """Express NED quaternions in ``frame`` and wrap them with flags and extras."""
    check_frame(frame)
    return Orientation(
        quat=change_frame(quat_ned, "NED", frame),
        frame=frame,
        algorithm=name,
        params=dict(params),
        extra=dict(extra or {}),
        flags={"skipped": imu.skipped},
    )

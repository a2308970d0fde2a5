"""``ekf`` ("EKF"): the lab's quaternion extended Kalman filter for the trunk, with its bugs fixed.

The lab's ``quat9dofEKF`` (GaitWatch 2014, after the University of Bergamo's Visual Studio
version). State q; F = I + (dt/2)·Ω(ω̄) with the rate recursively smoothed, ω̄ ← (ω + ω̄)/2;
the observation is a quaternion from one gradient-descent step (Madgwick's objective) on the
gravity and Earth-field residuals, started from the previous observation, with step
μ = mu_gain·‖½ q_obs ⊗ ω̄‖·dt and the Earth field [b_x, 0, b_z] re-estimated from each
measurement; H = I₄, R = alpha·I₄, Q from the gyroscope variances in the lab's pattern,
P₀ = 0.1·I₄.

Notes
-----
Defects of the lab's code fixed here:

1. **Kalman gain without the inverse.** The code computed ``K = P Hᵀ (H P Hᵀ + R)``; it is
   ``K = P Hᵀ (H P Hᵀ + R)⁻¹``. With R = 5·I the old gain was about 5·P, so the filter
   followed the observation more or less strongly depending on P's scale, not on the noise.
2. **Initial state.** The filtered state started at the zero quaternion, and the observed one
   came from an Euler-to-quaternion conversion in the wrong convention with its fourth
   component overwritten by 0.5 (``state_ini = [q(1), q(2), q(3), 0.5]``). Both now start at
   the orientation of the first accelerometer and magnetometer sample.
3. **Magnetometer z sign.** The lab passed ``−h_z`` to the filter to compensate a calibration
   with the wrong z sign. GaitScope's calibrated magnetometer follows
   ``docs/conventions.md`` and is used as is.
4. **Quaternion sign.** q and −q are the same rotation; the observation is moved to the
   prediction's hemisphere before the update (the lab's code could subtract a quaternion from
   its own negative, an innovation of norm 2).
5. **Accelerometer sign.** The lab's accelerometer read +1 g downwards (gravity); GaitScope
   passes specific force, so the kernel uses −f as the measured downward direction.
6. NaN samples skip the update (a NaN rate: the whole step, output NaN) instead of poisoning
   every later sample.
7. **Observation started from the previous observation.** The lab's gradient-descent step
   started from its own previous *observation*, not from the filter's estimate (Madgwick's
   formulation steps from the latest estimate). That observation never saw the gyroscope
   and, with μ ∝ ‖ω‖, froze whenever the unit was still, so the accelerometer and
   magnetometer could not correct the drift at rest. The step now starts from the
   gyroscope's prediction of the current orientation.

GaitScope addition (``rest_bias_est``, on by default; off gives the lab's filter with the
fixes above): the lab's filter has no gyroscope-bias state and relied on the calibration's
bias, so any residual offset integrates into drift. During detected rests (rate and
acceleration steady for ``rest_min_t``) the offset is estimated and subtracted
(:mod:`gaitscope.orientation.kernels.rest_bias`). On BROAD this takes the tuned mean total
error from 7.0° to 3.7° (VALIDATION.md).
"""

from __future__ import annotations

from typing import Any

import numpy as np
from numpy.typing import NDArray

from gaitscope.constants import STANDARD_GRAVITY
from gaitscope.orientation.core.angle_unit import need
from gaitscope.orientation.core.imu import ImuInputs, finish, prepare_imu, prepare_scaled_imu
from gaitscope.orientation.core.orientation_unit import (
    DEG,
    orientation_algorithm,
    orientation_runner,
    to_segment_orientation,
)
from gaitscope.orientation.core.signals import Orientation, SegmentOrientation, SegmentSignals
from gaitscope.orientation.kernels.ekf import ekf_series
from gaitscope.orientation.kernels.rest_bias import new_state
from gaitscope.params import ParamSpec


def _gyro_var(axis: str) -> ParamSpec:
    return ParamSpec(
        name=f"gyro_var_{axis.lower()}",
        label=f"GyroVar{axis}",
        default=0.1,
        min=1e-6,
        max=1e3,
        unit="deg/s",
        log_scale=True,
        help=(
            f"Gyroscope {axis} noise used for the process noise Q (converted to rad/s and "
            "squared, as the lab did). Larger values trust the observation more."
        ),
    )


PARAMS = (
    _gyro_var("X"),
    _gyro_var("Y"),
    _gyro_var("Z"),
    ParamSpec(
        name="alpha",
        label="EKF Alpha",
        default=5.0,
        min=1e-9,
        max=1e9,
        log_scale=True,
        help="Measurement noise R = alpha·I of the observed quaternion. Larger: smoother.",
    ),
    ParamSpec(
        name="mu_gain",
        label="μ Gain",
        default=5.0,
        min=0.0,
        max=1000.0,
        help=(
            "Gradient-descent step of the observation relative to the rotation per sample "
            "(μ = mu_gain·‖½ q ⊗ ω̄‖·dt). Must exceed 1 for the observation to keep up."
        ),
    ),
    ParamSpec(
        name="rest_bias_est",
        label="Rest bias estimation",
        type="bool",
        default=True,
        help=(
            "Estimate the gyroscope offset whenever the unit rests and subtract it (a GaitScope "
            "addition; off reproduces the lab's filter)."
        ),
    ),
    ParamSpec(
        name="rest_gyr_th",
        label="Rest rate threshold",
        default=2.0,
        min=0.01,
        max=50.0,
        unit="deg/s",
        help="Largest bias-corrected angular rate still counted as rest.",
    ),
    ParamSpec(
        name="rest_acc_th",
        label="Rest acceleration threshold",
        default=0.5,
        min=0.001,
        max=10.0,
        unit="m/s^2",
        help="Largest deviation of the accelerometer from its 0.5 s low-pass counted as rest.",
    ),
    ParamSpec(
        name="rest_min_t",
        label="Rest minimum duration",
        default=1.5,
        min=0.0,
        max=60.0,
        unit="s",
        help="How long the unit must be still before the offset estimate follows the rate.",
    ),
)


def estimate_ekf(
    gyr: Any, acc: Any, mag: Any, fs: float, frame: str, params: dict[str, Any]
) -> Orientation:
    """The lab's quaternion EKF on SI arrays (gyr rad/s, acc m/s², mag any unit or None)."""
    return _run(prepare_imu("algorithm 'ekf'", gyr, acc, mag, fs), frame, params)


def _run(imu: ImuInputs, frame: str, params: dict[str, Any]) -> Orientation:
    out = np.empty((imu.n_samples, 4))
    gyro_var = np.array([params["gyro_var_x"], params["gyro_var_y"], params["gyro_var_z"]])
    acc0 = imu.acc[0] * imu.acc_scale if imu.acc.shape[0] else np.zeros(3)
    ekf_series(
        imu.gyr,
        imu.acc,
        imu.mag_or_empty,
        imu.gyr_ok,
        imu.acc_ok,
        imu.mag_ok,
        imu.mag is not None,
        imu.gyr_scale,
        imu.acc_scale,
        gyro_var,
        float(params["alpha"]),
        float(params["mu_gain"]),
        imu.dt,
        imu.q0,
        new_state(acc0),
        bool(params["rest_bias_est"]),
        np.radians(float(params["rest_gyr_th"])),
        float(params["rest_acc_th"]),
        float(params["rest_min_t"]),
        out,
    )
    return finish("ekf", out, frame, params, imu)


_GENERIC = orientation_runner("ekf")


def _column_major(a: NDArray[np.float64]) -> NDArray[np.float64]:
    """``a`` itself when column-major (a calibrated sensor's own buffer), else a read-only
    column-major copy (a sensor whose axes are separate arrays): the kernel then has one
    layout to be compiled for (``gaitscope._warmup``), whatever each sensor's calibration."""
    if a.flags.f_contiguous:
        return a
    out = np.asfortranarray(a)
    out.setflags(write=False)
    return out


def _apply_ekf(signals: SegmentSignals, params: dict[str, Any]) -> SegmentOrientation:
    """Run the EKF on one unit: its calibrated °/s and g columns read in place, each value
    converted to SI by the kernel as it reads it (the same products as the SI copies the
    other 3-D algorithms get, 52 MB fewer for a 1-hour trunk); a dead accelerometer or
    magnetometer, or other than float64 columns, goes the generic way."""
    need("ekf", signals, "acc", ("x", "y", "z"))
    need("ekf", signals, "gyr", ("x", "y", "z"))
    if signals.has("mag", ("x", "y", "z")):
        gyr, acc, mag = (signals.columns(s) for s in ("gyr", "acc", "mag"))
        if all(a.dtype == np.float64 for a in (gyr, acc, mag)):
            gyr, acc, mag = (_column_major(a) for a in (gyr, acc, mag))
            imu = prepare_scaled_imu(
                "algorithm 'ekf'", gyr, acc, mag, signals.fs, DEG, STANDARD_GRAVITY
            )
            if imu is not None:
                result = _run(imu, signals.frame, params)
                return to_segment_orientation("ekf", signals, params, result)
    return _GENERIC(signals, params)


#: What this module provides; the registry collects it (:mod:`gaitscope.orientation.algorithms`).
ALGORITHMS = (
    orientation_algorithm(
        name="ekf",
        label="EKF",
        params=PARAMS,
        help=(
            "The lab's quaternion extended Kalman filter (trunk): the gyroscope prediction is "
            "corrected towards a quaternion observed by gradient descent on gravity and the Earth "
            "field. Fixed: Kalman gain inverse, initial state, magnetometer sign, quaternion sign, "
            "observation start; optional rest-based gyroscope-bias estimation."
        ),
        estimate=estimate_ekf,
        apply=_apply_ekf,
    ),
)

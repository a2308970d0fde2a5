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
"""

from __future__ import annotations

from typing import Any

import numpy as np

from gaitscope.orientation._ekf_kernel import ekf_series
from gaitscope.orientation._imu import finish, prepare_imu
from gaitscope.orientation._orientation_unit import orientation_runner
from gaitscope.orientation._registry import register
from gaitscope.orientation._signals import Orientation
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
)


def estimate_ekf(
    gyr: Any, acc: Any, mag: Any, fs: float, frame: str, params: dict[str, Any]
) -> Orientation:
    """The lab's quaternion EKF on SI arrays (gyr rad/s, acc m/s², mag any unit or None)."""
    imu = prepare_imu("algorithm 'ekf'", gyr, acc, mag, fs)
    out = np.empty((imu.n_samples, 4))
    gyro_var = np.array([params["gyro_var_x"], params["gyro_var_y"], params["gyro_var_z"]])
    ekf_series(
        imu.gyr,
        imu.acc,
        imu.mag_or_empty,
        imu.gyr_ok,
        imu.acc_ok,
        imu.mag_ok,
        imu.mag is not None,
        gyro_var,
        float(params["alpha"]),
        float(params["mu_gain"]),
        imu.dt,
        imu.q0,
        out,
    )
    return finish("ekf", out, frame, params, imu)


register(
    name="ekf",
    label="EKF",
    kind="orientation",
    requires=("acc", "gyr"),
    optional=("mag",),
    params=PARAMS,
    outputs=("yaw", "pitch", "roll"),
    help=(
        "The lab's quaternion extended Kalman filter (trunk): the gyroscope prediction is "
        "corrected towards a quaternion observed by gradient descent on gravity and the Earth "
        "field. Fixed: Kalman gain inverse, initial state, magnetometer sign, quaternion sign."
    ),
    estimate=estimate_ekf,
)(orientation_runner("ekf"))

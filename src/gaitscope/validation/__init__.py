"""Accuracy against ground truth: metrics, the BROAD benchmark and the Wagyromag pitch rig."""

from gaitscope.validation._metrics import (
    OrientationErrors,
    angle_rmse,
    earth_error_quaternion,
    orientation_errors,
    rmse,
)

__all__ = [
    "OrientationErrors",
    "angle_rmse",
    "earth_error_quaternion",
    "orientation_errors",
    "rmse",
]

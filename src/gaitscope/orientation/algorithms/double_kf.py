"""``double_kf`` ("Double KF"): trunk heading recomputed with KF pitch and roll, then filtered.

The lab's trunk yaw: pitch and roll from :mod:`kf <gaitscope.orientation.algorithms.kf>`
de-rotate the magnetometer (smoother than the accelerometer's), the heading is unwrapped, and a
second Kalman filter fuses it with the gyroscope Z rate.
"""

from __future__ import annotations

from typing import Any

import numpy as np
from numpy.typing import NDArray

from gaitscope.orientation._registry import AlgorithmInfo
from gaitscope.orientation.algorithms.kf import PARAMS, TRUNK_DEFAULTS
from gaitscope.orientation.core.angle_unit import acc_angles, angle_result, need
from gaitscope.orientation.core.heading import tilt_compensated_heading, unwrap_degrees
from gaitscope.orientation.core.kalman import kalman_angle
from gaitscope.orientation.core.signals import AngleInputs, SegmentOrientation, SegmentSignals
from gaitscope.orientation.core.tilt import tilt_from_acc


def double_kf_yaw(
    gyr: NDArray[np.float64],
    acc: tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]],
    mag: NDArray[np.float64],
    fs: float,
    params: dict[str, Any],
    tilt: tuple[NDArray[np.float64], NDArray[np.float64]] | None = None,
) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
    """(yaw, KF pitch, KF roll) in degrees from gyr (N, 3) °/s, acc components, mag (N, 3).

    ``tilt`` gives the accelerometer's (pitch, roll) when already computed.
    """
    pitch_acc, roll_acc = tilt if tilt is not None else tilt_from_acc(*acc)
    pitch, _ = kalman_angle(gyr[:, 1], pitch_acc, fs, params["alpha"], params["beta"])
    roll, _ = kalman_angle(gyr[:, 0], unwrap_degrees(roll_acc), fs, params["alpha"], params["beta"])
    heading = unwrap_degrees(tilt_compensated_heading(mag[:, 0], mag[:, 1], mag[:, 2], pitch, roll))
    yaw, _ = kalman_angle(gyr[:, 2], heading, fs, params["yaw_alpha"], params["yaw_beta"])
    return yaw, pitch, roll


def _estimate_angle(inputs: AngleInputs, params: dict[str, Any]) -> NDArray[np.float64]:
    acc = inputs.need_acc(("x", "y", "z"))
    yaw, _, _ = double_kf_yaw(
        inputs.need("gyr"), (acc["x"], acc["y"], acc["z"]), inputs.need("mag"), inputs.fs, params
    )
    return yaw


def _apply_double_kf(signals: SegmentSignals, params: dict[str, Any]) -> SegmentOrientation:
    for sensor in ("acc", "gyr", "mag"):
        need("double_kf", signals, sensor, ("x", "y", "z"))
    acc = (signals.axis("acc", "x"), signals.axis("acc", "y"), signals.axis("acc", "z"))
    tilt = acc_angles(signals)
    yaw, _, _ = double_kf_yaw(
        signals.columns("gyr"),  # read by column only: the calibrated axes, not copies
        acc,
        signals.columns("mag"),
        signals.fs,
        params,
        (tilt["pitch"], tilt["roll"]),
    )
    inputs = [signals.axis(s, a) for s in ("acc", "gyr", "mag") for a in ("x", "y", "z")]
    return angle_result("double_kf", signals, params, {"yaw": yaw}, inputs)


#: What this module provides; the registry collects it (:mod:`gaitscope.orientation.algorithms`).
ALGORITHMS = (
    AlgorithmInfo(
        name="double_kf",
        label="Double KF",
        kind="angle",
        requires=("acc", "gyr", "mag"),
        params=PARAMS,
        outputs=("yaw",),
        segments=("trunk", "foot", "rig", "body"),
        segment_defaults={"trunk": TRUNK_DEFAULTS},
        help=(
            "Trunk heading: the magnetometer is de-rotated with Kalman-filtered pitch and roll, "
            "and the continuous heading is fused with the gyroscope Z rate by a second Kalman "
            "filter (the lab's 'Double KF')."
        ),
        estimate_angle=_estimate_angle,
        apply=_apply_double_kf,
    ),
)

"""Ids, display names and lab MATLAB variable names of signals, in one place.

Display names reproduce the 2014 GaitWatch GUI lists; MATLAB names reproduce the lab
toolbox's workspace variables (``a_X_right_shank_1_C``, ``g_Y_center_trunk_1_C``,
``pitch_KF_right_shank``, ``yaw_2KF_center_trunk``) so existing scripts keep working.
"""

from __future__ import annotations

from gaitscope.devices import SENSOR_LABELS, DeviceSpec, UnitSpec

#: Single-axis calibration models (the lab's "_1" variables); others are triaxial ("_3").
UNIAXIAL_MODELS = {"two_point", "gyro_bias_scale", "none", "lookup"}
#: The lab's letter for each sensor in variable names.
LAB_SENSOR_LETTERS = {"acc": "a", "gyr": "g", "mag": "h", "pressure": "p", "reference": "r"}
#: The lab's token for each orientation algorithm in variable names.
LAB_ALGORITHM_TOKENS = {
    "acc": "acc",
    "gyro": "gyro",
    "int": "gyro",
    "hpf": "gyro",
    "kf": "KF",
    "gated_kf": "GKF",
    "mag": "mag",
    "double_kf": "2KF",
    "ekf": "EKF",
}


def raw_id(unit: str, sensor: str, axis: str) -> str:
    """``right_shank/acc/x/raw``."""
    return f"{unit}/{sensor}/{axis}/raw"


def cal_id(unit: str, sensor: str, axis: str) -> str:
    """``right_shank/acc/x/cal``."""
    return f"{unit}/{sensor}/{axis}/cal"


def angle_id(unit: str, angle: str, algorithm: str) -> str:
    """``right_shank/pitch/kf``."""
    return f"{unit}/{angle}/{algorithm}"


def _axis_text(sensor: str, axis: str) -> str:
    if axis in {"x", "y", "z"}:
        return f"{axis.upper()} axis"
    return axis.replace("_", " ").capitalize() if sensor == "pressure" else axis


def sensor_name(unit: UnitSpec, sensor: str, axis: str, calibrated: bool) -> str:
    """ "Acceleration(X axis)-Right Shank" (raw) or "...-C" (calibrated)."""
    name = f"{SENSOR_LABELS.get(sensor, sensor)}({_axis_text(sensor, axis)})-{unit.label}"
    return name + ("-C" if calibrated else "")


def angle_name(unit_label: str, angle: str, algorithm_label: str) -> str:
    """ "Pitch-KF-Right Shank"."""
    return f"{angle.capitalize()}-{algorithm_label}-{unit_label}"


def _lab_place(unit: UnitSpec) -> str:
    return f"{unit.side}_{unit.segment}"


def lab_sensor_variable(unit: UnitSpec, sensor: str, axis: str, calibrated: bool) -> str:
    """The lab toolbox's variable name: ``a_X_right_shank_1_C``, ``h_Z_center_trunk_3``."""
    spec = unit.sensors[sensor]  # type: ignore[index]
    kind = "1" if spec.calibration in UNIAXIAL_MODELS else "3"
    letter = LAB_SENSOR_LETTERS.get(sensor, sensor)
    name = f"{letter}_{axis.upper() if len(axis) == 1 else axis}_{_lab_place(unit)}_{kind}"
    return name + ("_C" if calibrated else "")


def lab_angle_variable(unit: UnitSpec, angle: str, algorithm: str) -> str:
    """``pitch_KF_right_shank``; the high-pass-filtered arm angles end in ``_f`` as the lab's."""
    token = LAB_ALGORITHM_TOKENS.get(algorithm, algorithm.upper())
    name = f"{angle}_{token}_{_lab_place(unit)}"
    return name + ("_f" if algorithm == "hpf" else "")


def unit_label(device: DeviceSpec, unit_id: str) -> str:
    """Label of a unit ("Right Shank")."""
    return device.unit(unit_id).label

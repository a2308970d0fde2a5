"""The lab's own treadmill results (GaitWatch vs Qualisys leg pitch), read for context.

``gaitwatch_lab_results/console_output.txt`` (aolivares/APA ``Evaluation``) lists, for 13
subjects at 2, 4 and 6 km/h, the thigh and shank pitch RMSE of the accelerometer angle, the
lab's Kalman filter and its leg EKF against Qualisys. The raw recordings are not available, so
GaitScope cannot reproduce them; the numbers put the pitch-rig results in context.
"""

from __future__ import annotations

import re
from pathlib import Path

from gaitscope.exceptions import ReadError

_METHODS = {
    "Acceleration-based:": "acc",
    "Kalman filter:": "kf",
    "Extended Kalman filter:": "leg_ekf",
}
_VALUE = re.compile(r"RMSE_(left|right)_(thigh|shank):\s*([0-9.]+)")


def lab_treadmill_results(path: str | Path) -> dict[str, dict[str, list[float]]]:
    """``{method: {"thigh": [...], "shank": [...]}}`` of every left and right RMSE (degrees)."""
    path = Path(path)
    try:
        lines = path.read_text(encoding="utf-8", errors="replace").splitlines()
    except OSError as exc:
        raise ReadError(path, f"cannot read the lab's results: {exc}") from None
    out: dict[str, dict[str, list[float]]] = {
        m: {"thigh": [], "shank": []} for m in _METHODS.values()
    }
    method: str | None = None
    for line in lines:
        stripped = line.strip()
        if stripped in _METHODS:
            method = _METHODS[stripped]
            continue
        match = _VALUE.search(stripped)
        if match and method is not None:
            out[method][match.group(2)].append(float(match.group(3)))
    if not out["kf"]["thigh"]:
        raise ReadError(path, "no 'RMSE_left_thigh' / 'RMSE_right_shank' lines found")
    return out

"""Coverage of the sphere of directions, and the plain-language verdict of a calibration.

Coverage follows the library's definition (``gaitscope.calibration._coverage``): a test
direction of the Fibonacci sphere is covered when a calibrated sample direction lies within
``COVERAGE_RADIUS_DEG`` of it. The six axis directions tell the user which positions are
missing: for an accelerometer a calibrated reading of +1 g on an axis means that axis points
up (docs/conventions.md: a level unit at rest reads (0, 0, −1) g, Z down), so a missing +z
means "add positions with the unit upside down".
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from gaitscope.calibration import (
    COVERAGE_RADIUS_DEG,
    Calibration,
    fibonacci_sphere,
    unit_directions,
)
from gaitscope.server._calibration_schemas import CoverageOut, CoveragePointOut, VerdictOut

#: Calibrated sample directions sent for the coverage picture.
MAX_DIRECTIONS = 2000
AXIS_DIRECTIONS: dict[str, tuple[float, float, float]] = {
    "+x": (1.0, 0.0, 0.0),
    "-x": (-1.0, 0.0, 0.0),
    "+y": (0.0, 1.0, 0.0),
    "-y": (0.0, -1.0, 0.0),
    "+z": (0.0, 0.0, 1.0),
    "-z": (0.0, 0.0, -1.0),
}

_ACC_ADVICE = {
    "+x": "Add positions with the X axis pointing straight up",
    "-x": "Add positions with the X axis pointing straight down",
    "+y": "Add positions with the Y axis pointing straight up",
    "-y": "Add positions with the Y axis pointing straight down",
    "+z": "Add positions with the unit upside down (Z axis pointing up)",
    "-z": "Add positions with the unit level, right way up (Z axis pointing down)",
}


def _mag_advice(direction: str) -> str:
    way = "along" if direction[0] == "+" else "against"
    return (
        f"Add orientations with the {direction[1].upper()} axis pointing {way} the magnetic field"
    )


def _covered(grid: NDArray[np.float64], directions: NDArray[np.float64]) -> NDArray[np.bool_]:
    if directions.shape[0] == 0:
        return np.zeros(grid.shape[0], dtype=bool)
    cos_r = np.cos(np.radians(COVERAGE_RADIUS_DEG))
    return np.asarray((grid @ directions.T).max(axis=1) >= cos_r)


def missing_axes(directions: NDArray[np.float64]) -> list[str]:
    """Axis directions (``+x`` … ``-z``) no calibrated sample direction comes near."""
    grid = np.array(list(AXIS_DIRECTIONS.values()))
    covered = _covered(grid, directions)
    return [name for name, ok in zip(AXIS_DIRECTIONS, covered, strict=True) if not ok]


def coverage(calibrated: NDArray[np.float64], fraction: float | None) -> CoverageOut:
    """The coverage picture of calibrated samples (M, 3) and the library's covered fraction."""
    directions = unit_directions(calibrated)
    grid = fibonacci_sphere()
    covered = _covered(grid, directions)
    shown = directions
    if shown.shape[0] > MAX_DIRECTIONS:
        shown = shown[np.linspace(0, shown.shape[0] - 1, MAX_DIRECTIONS).astype(int)]
    return CoverageOut(
        fraction=float(covered.mean()) if fraction is None else float(fraction),
        radius_deg=COVERAGE_RADIUS_DEG,
        grid=[
            CoveragePointOut(x=float(p[0]), y=float(p[1]), z=float(p[2]), covered=bool(c))
            for p, c in zip(grid, covered, strict=True)
        ],
        samples=np.round(shown, 4).tolist(),
        missing_axes=missing_axes(directions),
    )


def _quality_hints(cal: Calibration) -> list[str]:
    q = cal.quality
    if q is None:
        return []
    return [w[0].upper() + w[1:] for w in q.warnings if w]


def verdict(
    flow: str,
    cal: Calibration | None,
    refusal: str | None,
    missing: list[str] | None = None,
) -> VerdictOut:
    """What the screen says about the result, in one headline and a few hints."""
    if cal is None or cal.quality is None:
        return VerdictOut(
            level="refused",
            headline="The data cannot give a calibration: nothing will be saved",
            hints=[refusal or "the fit was refused"],
        )
    q = cal.quality
    level = q.verdict if q.verdict in ("good", "acceptable", "poor") else "acceptable"
    hints = _quality_hints(cal)
    if flow in ("acc3d", "mag"):
        advice = [_ACC_ADVICE[d] if flow == "acc3d" else _mag_advice(d) for d in (missing or [])]
        enough = "Enough positions" if flow == "acc3d" else "Enough orientations"
        if advice:
            headline = advice[0]
            hints = [a + "." for a in advice[1:]] + hints
        elif level == "good":
            headline = enough
        elif level == "acceptable":
            headline = f"{enough}; the fit is only acceptable"
        else:
            headline = "Poor fit: record the session again"
        return VerdictOut(level=level, headline=headline, hints=hints)
    headline = {
        "good": "Good calibration",
        "acceptable": "Acceptable calibration",
        "poor": "Poor calibration: record the session again",
    }[level]
    return VerdictOut(level=level, headline=headline, hints=hints)

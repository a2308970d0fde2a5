"""How much of the sphere of directions a calibration session covers, and where it is thin.

These numbers describe the data for the user (and shape refusal messages); whether the
parameters are determined is judged from the fit's own standard errors (``_identifiability``).
"""

from __future__ import annotations

from functools import cache

import numpy as np
from numpy.typing import NDArray

#: Angular radius (degrees) within which a sample direction covers a point of the sphere.
COVERAGE_RADIUS_DEG = 30.0
#: Number of evenly spread test directions on the sphere.
COVERAGE_POINTS = 200

AXES = ("x", "y", "z")


@cache
def fibonacci_sphere(n: int = COVERAGE_POINTS) -> NDArray[np.float64]:
    """``n`` nearly evenly spread unit vectors (the Fibonacci lattice)."""
    i = np.arange(n) + 0.5
    z = 1.0 - 2.0 * i / n
    r = np.sqrt(1.0 - z * z)
    phi = np.pi * (3.0 - np.sqrt(5.0)) * i
    return np.column_stack([r * np.cos(phi), r * np.sin(phi), z])


def unit_directions(x: NDArray[np.float64]) -> NDArray[np.float64]:
    """Rows of ``x`` scaled to unit length (zero rows dropped)."""
    norm = np.linalg.norm(x, axis=1)
    keep = norm > 0
    return np.asarray(x[keep] / norm[keep, None])


def sphere_coverage(directions: NDArray[np.float64]) -> float:
    """Fraction (0–1) of the sphere within ``COVERAGE_RADIUS_DEG`` of some direction."""
    if directions.shape[0] == 0:
        return 0.0
    grid = fibonacci_sphere()
    d = directions
    if d.shape[0] > 5000:
        d = d[np.linspace(0, d.shape[0] - 1, 5000).astype(int)]
    cos_r = np.cos(np.radians(COVERAGE_RADIUS_DEG))
    best = (grid @ d.T).max(axis=1)
    return float(np.mean(best >= cos_r))


def axis_extremes(directions: NDArray[np.float64]) -> dict[str, tuple[float, float]]:
    """Smallest and largest component of the unit directions along each axis."""
    return {
        a: (float(directions[:, i].min()), float(directions[:, i].max()))
        for i, a in enumerate(AXES)
    }


def planarity(
    samples: NDArray[np.float64],
) -> tuple[float, NDArray[np.float64], NDArray[np.float64]]:
    """Spread of the samples: ratio of the smallest to the middle principal deviation.

    Returns the ratio (near 0 when the samples lie on one plane, i.e. the directions on one
    circle), the principal deviations (largest first) and the plane's normal.
    """
    c = samples - samples.mean(axis=0)
    if c.shape[0] > 20000:
        c = c[np.linspace(0, c.shape[0] - 1, 20000).astype(int)]
    _, s, vt = np.linalg.svd(c / np.sqrt(max(c.shape[0], 1)), full_matrices=False)
    ratio = float(s[2] / s[1]) if s[1] > 0 else 0.0
    return ratio, s, vt[2]


def nearest_axis(vector: NDArray[np.float64]) -> str:
    """The sensor axis (x, y, z) closest to ``vector``'s direction."""
    return AXES[int(np.argmax(np.abs(vector)))]

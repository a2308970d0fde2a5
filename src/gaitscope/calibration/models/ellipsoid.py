"""Three-axis accelerometer and magnetometer calibration by ellipsoid fit (``ellipsoid``).

Model (docs/conventions.md): ``x = D·S⁻¹(raw − b)`` with ``S`` a symmetric 3×3 matrix (gains
and non-orthogonality, counts per physical unit), ``b`` the bias (counts) and
``D = diag(axis signs)`` from the device description; the inverse is ``raw = S·D·x + b``.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

from gaitscope.calibration.models.affine import affine
from gaitscope.calibration.models.model import Calibration, array, number, register_model
from gaitscope.exceptions import CalibrationError


@register_model
@dataclass(frozen=True, eq=False, kw_only=True)
class EllipsoidCalibration(Calibration):
    """``x = D·S⁻¹(raw − b)``.

    Attributes
    ----------
    S
        (3, 3) symmetric matrix, counts per physical unit.
    b
        (3,) bias in counts.
    signs
        (3,) axis signs (the diagonal of ``D``), from the device description.
    norm
        Reference magnitude the fit used (1 g, the local field in G), or None.
    """

    model = "ellipsoid"

    S: NDArray[np.float64]
    b: NDArray[np.float64]
    signs: NDArray[np.float64]
    norm: float | None = None

    def __post_init__(self) -> None:
        n = len(self.axes)
        if self.S.shape != (n, n) or self.b.shape != (n,) or self.signs.shape != (n,):
            raise CalibrationError(f"{self.describe()}: S, b and signs do not match {n} axes")
        if not np.all(np.abs(self.signs) == 1):
            raise CalibrationError(f"{self.describe()}: axis signs must be +1 or -1")
        if abs(np.linalg.det(self.S)) < 1e-300:
            raise CalibrationError(f"{self.describe()}: S is singular")

    @property
    def residual_rms(self) -> float | None:
        """RMS of ‖calibrated‖ − norm relative to norm, from the fit's quality report."""
        return None if self.quality is None else self.quality.residual_rms

    @property
    def coverage(self) -> float | None:
        """Fraction of the sphere of directions the fitted data covered."""
        return None if self.quality is None else self.quality.coverage

    def _apply(self, raw: NDArray[np.float64]) -> NDArray[np.float64]:
        # One 3x3 inverse and a product: a batched solve per sample is 20x slower.
        return affine(raw, np.linalg.inv(self.S) * self.signs[:, None], self.b)

    def apply_by_axis(self, raw: NDArray[np.float64]) -> NDArray[np.float64]:
        """:meth:`apply`'s values, column-major (the same kernel, the same operations)."""
        arr, _ = self._as_2d(raw, "raw values")
        m = np.linalg.inv(self.S) * self.signs[:, None]
        return affine(arr, m, self.b, column_major=True)

    def _inverse(self, values: NDArray[np.float64]) -> NDArray[np.float64]:
        return np.asarray((values * self.signs) @ self.S.T + self.b)

    def parameters(self) -> dict[str, Any]:
        """``S`` (counts per unit), ``b`` (counts), ``axis_signs`` and the reference ``norm``."""
        return {
            "S": self.S.tolist(),
            "b": self.b.tolist(),
            "axis_signs": [int(s) for s in self.signs],
            "norm": self.norm,
        }

    def parameter_units(self) -> dict[str, str]:
        """S in counts per physical unit, b in counts, the norm in the physical unit."""
        per = self._per(self.raw_unit, self.physical_unit)
        return {"S": per, "b": self.raw_unit, "axis_signs": "", "norm": self.physical_unit}

    @classmethod
    def from_parameters(
        cls, axes: tuple[str, ...], parameters: Mapping[str, Any], where: str, **common: Any
    ) -> EllipsoidCalibration:
        """Read ``S``, ``b``, optional ``axis_signs`` (default all +1) and ``norm``."""
        n = len(axes)
        S = array(parameters.get("S"), (n, n), f"{where}: parameter 'S'")
        if not np.allclose(S, S.T, rtol=1e-9, atol=1e-12 * float(np.abs(S).max())):
            raise CalibrationError(f"{where}: parameter 'S' must be symmetric")
        signs = array(
            parameters.get("axis_signs", [1] * n), (n,), f"{where}: parameter 'axis_signs'"
        )
        norm = parameters.get("norm")
        return cls(
            axes=axes,
            S=S,
            b=array(parameters.get("b"), (n,), f"{where}: parameter 'b'"),
            signs=signs,
            norm=None if norm is None else number(norm, f"{where}: parameter 'norm'"),
            **common,
        )

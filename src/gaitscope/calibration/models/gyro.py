"""Gyroscope bias and scale from a rest and known rotations (``gyro_bias_scale`` model).

Model (docs/conventions.md): ``ω = (raw − b)/k`` in °/s, per axis, with ``k`` in counts per
°/s carrying the axis sign of the device description; the inverse is ``raw = k·ω + b``.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

from gaitscope.calibration.models.model import (
    Calibration,
    per_axis,
    register_model,
)


@register_model
@dataclass(frozen=True, eq=False, kw_only=True)
class GyroCalibration(Calibration):
    """Per-axis bias and scale: ``ω = (raw − b)/k``.

    Attributes
    ----------
    k
        (n_axes,) scale in counts per physical unit (counts per °/s), sign included.
    b
        (n_axes,) bias in counts.
    angles_deg
        Calibrated angle of every rotation the fit used (°), when made by :func:`fit_gyro`.
    """

    model = "gyro_bias_scale"

    k: NDArray[np.float64]
    b: NDArray[np.float64]
    angles_deg: NDArray[np.float64] | None = None

    def _apply(self, raw: NDArray[np.float64]) -> NDArray[np.float64]:
        return (raw - self.b) / self.k

    def apply_by_axis(self, raw: NDArray[np.float64]) -> NDArray[np.float64]:
        """:meth:`apply`'s values, column-major (the same two operations per value)."""
        return self._two_ufuncs_by_axis(raw, np.subtract, self.b, np.divide, self.k)

    def _inverse(self, values: NDArray[np.float64]) -> NDArray[np.float64]:
        return values * self.k + self.b

    def parameters(self) -> dict[str, Any]:
        """``{axis: {k, b}}`` with k in counts per °/s and b in counts."""
        return {a: {"k": float(self.k[i]), "b": float(self.b[i])} for i, a in enumerate(self.axes)}

    def parameter_units(self) -> dict[str, str]:
        """k in counts per physical unit (°/s), b in counts."""
        return {"k": self._per(self.raw_unit, self.physical_unit), "b": self.raw_unit}

    @classmethod
    def from_parameters(
        cls, axes: tuple[str, ...], parameters: Mapping[str, Any], where: str, **common: Any
    ) -> GyroCalibration:
        """Read ``{axis: {k, b}}``."""
        p = per_axis(parameters, axes, ("k", "b"), where)
        return cls(axes=axes, k=p["k"], b=p["b"], **common)

"""Per-axis gain and offset of a one-axis accelerometer (``two_point`` model).

Model (docs/conventions.md): ``a = k·raw + b`` in g, per axis; the inverse is
``raw = (a − b)/k``. The gain carries the axis sign of the device description. Fitted by
:func:`gaitscope.calibration.fits.two_point.fit_two_point`.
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
class TwoPointCalibration(Calibration):
    """Per-axis gain and offset: ``a = k·raw + b``.

    Attributes
    ----------
    k
        (n_axes,) gain in physical unit per count (g/count), sign included.
    b
        (n_axes,) offset in the physical unit (g).
    """

    model = "two_point"

    k: NDArray[np.float64]
    b: NDArray[np.float64]

    def _apply(self, raw: NDArray[np.float64]) -> NDArray[np.float64]:
        return raw * self.k + self.b

    def apply_by_axis(self, raw: NDArray[np.float64]) -> NDArray[np.float64]:
        """:meth:`apply`'s values, column-major (the same two operations per value)."""
        return self._two_ufuncs_by_axis(raw, np.multiply, self.k, np.add, self.b)

    def _inverse(self, values: NDArray[np.float64]) -> NDArray[np.float64]:
        return (values - self.b) / self.k

    def parameters(self) -> dict[str, Any]:
        """``{axis: {k, b}}`` with k in g/count and b in g."""
        return {a: {"k": float(self.k[i]), "b": float(self.b[i])} for i, a in enumerate(self.axes)}

    def parameter_units(self) -> dict[str, str]:
        """k in physical unit per count, b in the physical unit."""
        return {"k": self._per(self.physical_unit, self.raw_unit), "b": self.physical_unit}

    @classmethod
    def from_parameters(
        cls, axes: tuple[str, ...], parameters: Mapping[str, Any], where: str, **common: Any
    ) -> TwoPointCalibration:
        """Read ``{axis: {k, b}}``."""
        p = per_axis(parameters, axes, ("k", "b"), where)
        return cls(axes=axes, k=p["k"], b=p["b"], **common)

"""Values that are already physical (``none``): only a unit conversion.

A generic CSV in m/s² is shown in g (the sensor's display unit): ``x = raw·f`` with
``f = SI(raw_unit)/SI(physical_unit)`` from :data:`gaitscope.constants.UNIT_TO_SI`.
"""

from __future__ import annotations

import functools
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np
from numba import njit
from numpy.typing import NDArray

from gaitscope.calibration.models.model import Calibration, register_model
from gaitscope.constants import UNIT_TO_SI
from gaitscope.exceptions import CalibrationError


def unit_factor(raw_unit: str, physical_unit: str, where: str = "calibration") -> float:
    """Factor turning a value in ``raw_unit`` into ``physical_unit`` (same SI quantity)."""
    try:
        si_raw, f_raw = UNIT_TO_SI[raw_unit]
        si_phys, f_phys = UNIT_TO_SI[physical_unit]
    except KeyError as exc:
        known = ", ".join(UNIT_TO_SI)
        raise CalibrationError(
            f"{where}: unknown unit {exc.args[0]!r}; known units: {known}"
        ) from None
    if si_raw != si_phys:
        raise CalibrationError(
            f"{where}: cannot convert {raw_unit} to {physical_unit} (different quantities)"
        )
    return f_raw / f_phys


@njit(cache=True, nogil=True)
def _scaled_xyz(raw: NDArray[np.float64], g0: float, g1: float, g2: float) -> NDArray[np.float64]:
    """``raw * [g0, g1, g2]`` for a C-contiguous (N, 3) ``raw``: one product per value, the
    three columns in one pass (NumPy's broadcast runs an inner loop of three values a row,
    its column-at-a-time multiply three strided passes)."""
    n = raw.shape[0]
    out = np.empty((n, 3))
    for i in range(n):
        out[i, 0] = raw[i, 0] * g0
        out[i, 1] = raw[i, 1] * g1
        out[i, 2] = raw[i, 2] * g2
    return out


@register_model
@dataclass(frozen=True, eq=False, kw_only=True)
class IdentityCalibration(Calibration):
    """No calibration: ``x = s·raw·f``, ``f`` converting :attr:`raw_unit` to
    :attr:`physical_unit` and ``s`` the device description's axis signs (``signs``, one per
    axis; empty means all +1), so an axis stored with ``sign: -1`` still points the right way.
    """

    model = "none"
    signs: tuple[int, ...] = ()

    def __post_init__(self) -> None:
        unit_factor(self.raw_unit, self.physical_unit, self.describe())
        if self.signs and (
            len(self.signs) != len(self.axes) or any(s not in (-1, 1) for s in self.signs)
        ):
            raise ValueError(f"{self.describe()}: signs {self.signs} must be ±1 per axis")

    @functools.cached_property
    def _gain(self) -> NDArray[np.float64] | float:
        """``f`` times the signs, made once per model (it is immutable; the ``none`` models
        of a device are shared, :func:`gaitscope.calibration._apply._identity`)."""
        f = unit_factor(self.raw_unit, self.physical_unit, self.describe())
        if not self.signs:
            return f
        gain = f * np.asarray(self.signs, dtype=np.float64)
        gain.setflags(write=False)
        return gain

    @property
    def factor(self) -> float:
        """The unit conversion factor ``f``."""
        return unit_factor(self.raw_unit, self.physical_unit, self.describe())

    def _apply(self, raw: NDArray[Any]) -> NDArray[Any]:
        gain = self._gain
        if isinstance(gain, float) or raw.ndim != 2 or raw.dtype != np.float64:
            return raw * gain
        if raw.shape[1] == 3 and raw.flags.c_contiguous:
            return _scaled_xyz(raw, float(gain[0]), float(gain[1]), float(gain[2]))
        # one column at a time: broadcasting the (k,) gain over (N, k) runs an inner loop of
        # k values per row (~3x slower); the products are the same
        out = np.empty(raw.shape, dtype=np.float64)
        for k in range(raw.shape[1]):
            np.multiply(raw[:, k], gain[k], out=out[:, k])
        return out

    def _inverse(self, values: NDArray[Any]) -> NDArray[Any]:
        return values / self._gain

    def parameters(self) -> dict[str, Any]:
        """No parameters (the axis signs when one is -1)."""
        return {"signs": list(self.signs)} if -1 in self.signs else {}

    @classmethod
    def from_parameters(
        cls, axes: tuple[str, ...], parameters: Mapping[str, Any], where: str, **common: Any
    ) -> IdentityCalibration:
        """Nothing to read but optional axis signs."""
        signs = tuple(int(v) for v in parameters.get("signs", ()))
        return cls(axes=axes, signs=signs, **common)

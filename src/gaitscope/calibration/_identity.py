"""Values that are already physical (``none``): only a unit conversion.

A generic CSV in m/s² is shown in g (the sensor's display unit): ``x = raw·f`` with
``f = SI(raw_unit)/SI(physical_unit)`` from :data:`gaitscope.constants.UNIT_TO_SI`.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

from numpy.typing import NDArray

from gaitscope.calibration._model import Calibration, register_model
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


@register_model
@dataclass(frozen=True, eq=False, kw_only=True)
class IdentityCalibration(Calibration):
    """No calibration: ``x = raw·f``, ``f`` converting :attr:`raw_unit` to :attr:`physical_unit`."""

    model = "none"

    def __post_init__(self) -> None:
        unit_factor(self.raw_unit, self.physical_unit, self.describe())

    @property
    def factor(self) -> float:
        """The unit conversion factor ``f``."""
        return unit_factor(self.raw_unit, self.physical_unit, self.describe())

    def _apply(self, raw: NDArray[Any]) -> NDArray[Any]:
        return raw * self.factor

    def _inverse(self, values: NDArray[Any]) -> NDArray[Any]:
        return values / self.factor

    def parameters(self) -> dict[str, Any]:
        """No parameters."""
        return {}

    @classmethod
    def from_parameters(
        cls, axes: tuple[str, ...], parameters: Mapping[str, Any], where: str, **common: Any
    ) -> IdentityCalibration:
        """Nothing to read."""
        return cls(axes=axes, **common)

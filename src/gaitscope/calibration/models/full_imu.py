"""The full-IMU model of the Ferraris calibration (``full_imu``).

Model (docs/conventions.md): accelerometer ``a = R_a⁻¹·K_a⁻¹·(raw_a − b_a)``; gyroscope
``ω = R_g⁻¹·K_g⁻¹·(raw_g − b_g − K_ga·a)`` where ``a`` is the calibrated acceleration in g and
``K_ga`` the gyroscope's sensitivity to acceleration (counts per g). The accelerometer file has
no ``K_ga``.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from gaitscope.calibration.models.affine import affine
from gaitscope.calibration.models.matrix import MatrixCalibration
from gaitscope.calibration.models.model import array, register_model
from gaitscope.exceptions import CalibrationError


@register_model
@dataclass(frozen=True, eq=False, kw_only=True)
class FullImuCalibration(MatrixCalibration):
    """``x = R⁻¹·K⁻¹·(raw − b − K_ga·a)`` (``K_ga`` only for gyroscopes).

    Attributes
    ----------
    K_ga
        (n, 3) gyroscope counts per g of calibrated acceleration (x, y, z), or None.
    """

    model = "full_imu"

    K_ga: NDArray[np.float64] | None = None

    @property
    def needs_acceleration(self) -> bool:
        """Whether :meth:`apply` needs the calibrated acceleration (a gyroscope with K_ga)."""
        return self.K_ga is not None and bool(np.any(self.K_ga != 0))

    def apply(self, raw: ArrayLike, acc: ArrayLike | None = None) -> NDArray[np.float64]:
        """Calibrated values (N, n); gyroscopes with ``K_ga`` need ``acc`` (N, 3) in g."""
        arr, squeeze = self._as_2d(raw, "raw values")
        if self.needs_acceleration:
            if acc is None:
                raise CalibrationError(
                    f"{self.describe()}: the gyroscope's acceleration sensitivity needs the "
                    "calibrated acceleration (N, 3) in g"
                )
            # C order, as the affine kernel's cached signature reads it (a calibrated
            # accelerometer is column-major)
            acc_arr = np.ascontiguousarray(acc, dtype=np.float64)
            if acc_arr.shape != (arr.shape[0], 3):
                raise CalibrationError(
                    f"{self.describe()}: acceleration of shape {acc_arr.shape}; expected "
                    f"({arr.shape[0]}, 3) in g"
                )
            assert self.K_ga is not None
            arr = arr - affine(acc_arr, self.K_ga)
        out = self._apply(arr)
        return out[:, 0] if squeeze else out

    def inverse(self, values: ArrayLike, acc: ArrayLike | None = None) -> NDArray[np.float64]:
        """Raw values that calibrate to ``values`` (given the calibrated ``acc`` in g)."""
        raw = super().inverse(values)
        if self.needs_acceleration:
            if acc is None:
                raise CalibrationError(
                    f"{self.describe()}: inverse needs the acceleration (N, 3) in g"
                )
            assert self.K_ga is not None
            shift = np.asarray(acc, dtype=np.float64) @ self.K_ga.T
            raw = raw + (shift[:, 0] if raw.ndim == 1 else shift)
        return raw

    def parameters(self) -> dict[str, Any]:
        """``K``, ``R``, ``b`` and, for gyroscopes, ``K_ga`` (counts per g)."""
        out = super().parameters()
        if self.K_ga is not None:
            out["K_ga"] = self.K_ga.tolist()
        return out

    def parameter_units(self) -> dict[str, str]:
        """Those of the matrix model, and K_ga in counts per g."""
        out = super().parameter_units()
        if self.K_ga is not None:
            out["K_ga"] = self._per(self.raw_unit, "g")
        return out

    @classmethod
    def from_parameters(
        cls, axes: tuple[str, ...], parameters: Mapping[str, Any], where: str, **common: Any
    ) -> FullImuCalibration:
        """Read ``K``, ``R``, ``b`` and optional ``K_ga``."""
        n = len(axes)
        k_ga = parameters.get("K_ga")
        return cls(
            axes=axes,
            K=array(parameters.get("K"), (n, n), f"{where}: parameter 'K'"),
            R=array(parameters.get("R", np.eye(n).tolist()), (n, n), f"{where}: parameter 'R'"),
            b=array(parameters.get("b"), (n,), f"{where}: parameter 'b'"),
            K_ga=None if k_ga is None else array(k_ga, (n, 3), f"{where}: parameter 'K_ga'"),
            **common,
        )

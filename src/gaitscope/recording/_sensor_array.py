"""Raw samples of one sensor of one unit."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

from gaitscope.exceptions import GaitScopeError


@dataclass(frozen=True, eq=False)
class SensorArray:
    """Raw samples of one sensor: ``values`` is (N, n_axes), read-only, in ``raw_unit``.

    Columns follow ``axes``. ``np.asarray(arr)`` gives the values; ``arr["x"]`` one axis.

    Attributes
    ----------
    unit
        Unit id (``"right_shank"``).
    sensor
        Sensor id (``"acc"``, ``"gyr"``, ``"mag"``, ``"pressure"``, ``"reference"``, ``"aux"``).
    axes
        Axis ids, one per column.
    values
        (N, n_axes) raw values; counts unless ``raw_unit`` says otherwise.
    raw_unit
        Unit of ``values`` (``"counts"`` for converter output).
    """

    unit: str
    sensor: str
    axes: tuple[str, ...]
    values: NDArray[Any]
    raw_unit: str = "counts"

    def __post_init__(self) -> None:
        if self.values.ndim != 2 or self.values.shape[1] != len(self.axes):
            raise ValueError(
                f"{self.unit}/{self.sensor}: values of shape {self.values.shape} do not match "
                f"axes {self.axes}"
            )
        self.values.setflags(write=False)

    def __array__(self, dtype: Any = None, copy: bool | None = None) -> NDArray[Any]:
        if copy:
            return np.array(self.values, dtype=dtype)
        return self.values if dtype is None else self.values.astype(dtype)

    def __getitem__(self, axis: str) -> NDArray[Any]:
        try:
            return self.values[:, self.axes.index(axis)]
        except ValueError:
            have = ", ".join(self.axes)
            raise GaitScopeError(
                f"{self.unit}/{self.sensor} has no axis {axis!r}; its axes are {have}"
            ) from None

    def __len__(self) -> int:
        return int(self.values.shape[0])

    @property
    def shape(self) -> tuple[int, ...]:
        """Shape of ``values``: (N, n_axes)."""
        return tuple(self.values.shape)

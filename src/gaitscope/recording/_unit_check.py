"""Whether a sensor's raw values look like the unit its description gives.

The norm of a 3-axis accelerometer is gravity's at rest and close to it over any recording
(its median over a walk or a day: 1 g, 9.81 m/s²), the Earth's field 25-65 µT (0.25-0.65 G)
and no body part turns at 30 rad/s (1700 °/s). A description that names the wrong unit
(data in g declared m/s², the reverse) scales every calibrated value by 9.81 without any
other sign, so the median norm, far from the declared unit's and near another's, says it.
One implementation for the description check (``gaitscope devices check``) and for reading
a recording (a ``wrong_unit`` quality flag, :func:`~gaitscope.recording._quality.check_sensor`).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from gaitscope.devices import SensorSpec


def value_unit_hints(
    where: str, sensor: str, spec: SensorSpec, values: NDArray[np.number]
) -> list[str]:
    """``"<where>: the vector's median length is 1.23 m/s^2: g, not m/s^2?"`` for each unit
    the raw values of a 3-axis ``sensor`` (``acc``, ``gyr``, ``mag``) do not look like (its
    median norm or, for a gyroscope, its peak far from the declared unit's and near another's);
    none for counts, other sensors or other shapes."""
    if spec.raw_unit == "counts" or sensor not in ("acc", "gyr", "mag"):
        return []
    if values.ndim != 2 or values.shape[1] != 3 or values.shape[0] == 0:
        return []
    values = np.asarray(values, dtype=np.float64)
    finite = np.isfinite(values).all(axis=1)
    if not finite.any():
        return []
    with np.errstate(over="ignore"):  # a cell of 1e200 (a fuzzed file): its norm is inf
        norm = float(np.median(np.linalg.norm(values[finite], axis=1)))
    peak = float(np.max(np.abs(values[finite])))
    hints = []
    if sensor == "acc" and spec.raw_unit == "g" and 6 < norm < 15:
        hints.append(f"{where}: the vector's median length is {norm:.3g} g: m/s^2, not g?")
    if sensor == "acc" and spec.raw_unit == "m/s^2" and 0.6 < norm < 1.5:
        hints.append(f"{where}: the vector's median length is {norm:.3g} m/s^2: g, not m/s^2?")
    if sensor == "gyr" and spec.raw_unit == "rad/s" and peak > 30:
        hints.append(f"{where}: peaks at {peak:.3g} rad/s: deg/s, not rad/s?")
    if sensor == "mag" and spec.raw_unit == "uT" and norm < 2:
        hints.append(f"{where}: the field's median is {norm:.3g} uT: gauss, not uT?")
    if sensor == "mag" and spec.raw_unit == "G" and norm > 5:
        hints.append(f"{where}: the field's median is {norm:.3g} G: uT, not gauss?")
    return hints

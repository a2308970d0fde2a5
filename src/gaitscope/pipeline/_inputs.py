"""The orientation inputs of one unit: its live calibrated axes, and the dead ones left out.

A channel is *dead* when the reader found it constant (or without a finite value) over the
whole recording, or when calibrating it gave no finite value (an ellipsoid calibration spreads
one dead raw axis into all three). Dead axes are never given to an algorithm: an algorithm
whose required sensor is dead is not run, and says why (:func:`skip_reason`); an optional
sensor that is dead (a magnetometer) is left out and the algorithm runs without it.
"""

from __future__ import annotations

import functools
import threading
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

from gaitscope.calibration import CalibratedArray
from gaitscope.devices import SENSOR_NOUNS
from gaitscope.orientation import AlgorithmInfo, SegmentSignals
from gaitscope.pipeline._config import UnitPlan
from gaitscope.recording import Recording


@dataclass(frozen=True)
class UnitInputs:
    """What the algorithms of one unit may use.

    Attributes
    ----------
    make
        Builds the :class:`SegmentSignals` of the live axes (None when none is live): called
        the first time :attr:`signals` is read (a unit processed without orientation reads
        them only for its moving mask, if ever).
    dead
        Sensor id → why some or all of its axes are left out (names the channels and the
        values they are stuck at).
    """

    make: Callable[[], SegmentSignals] | None
    dead: dict[str, str] = field(default_factory=dict)
    _made: list[SegmentSignals] = field(default_factory=list, init=False, repr=False, compare=False)
    _lock: threading.Lock = field(
        default_factory=threading.Lock, init=False, repr=False, compare=False
    )

    @property
    def signals(self) -> SegmentSignals | None:
        """The live axes of acc, gyr and mag (None when none is live), built once: a thread
        reading them while another builds them waits for that one (the unit's first two
        algorithms start together on the pool, and each build copies the axes it cannot
        share: 52 MB for the trunk of a 1-hour recording)."""
        if self.make is None:
            return None
        if not self._made:
            with self._lock:
                if not self._made:
                    self._made.append(self.make())
        return self._made[0]


def live_columns(values: NDArray[np.floating]) -> NDArray[np.bool_]:
    """(k,) whether each column of (N, k) ``values`` holds at least one finite value.

    The first row decides for every column whose first value is finite; only the others are
    scanned (a dead channel is NaN throughout): scanning every column of every calibrated
    sensor of a 1-hour recording cost 0.1 s of CPU per processing."""
    if values.shape[0] == 0:
        return np.zeros(values.shape[1], dtype=bool)
    live = np.isfinite(values[0])
    if live.all():  # the usual case: no column to scan
        return live
    for i in np.flatnonzero(~live):
        live[i] = bool(np.isfinite(values[1:, i]).any())
    return live


def dead_axes(cal: CalibratedArray) -> tuple[str, ...]:
    """Axes of a calibrated sensor without a single finite value."""
    finite = live_columns(cal.values)
    return tuple(a for a, ok in zip(cal.axes, finite.tolist(), strict=True) if not ok)


def dead_sentence(rec: Recording, unit: str, sensor: str, axes: tuple[str, ...]) -> str:
    """Why ``axes`` of ``sensor`` are left out, with the values the raw channels are stuck at."""
    name = SENSOR_NOUNS.get(sensor, sensor)
    flagged = rec.dead_channels()
    raw = rec.raw(unit, sensor)
    stuck = [a for a in axes if (unit, sensor, a) in flagged]
    if not stuck:
        return f"its {name} gives no finite calibrated value on {'/'.join(axes)}"
    sources = rec.device.unit(unit).sensors[sensor].axes or {}  # type: ignore[index]
    values = []
    for a in stuck:
        v = raw[a][0]
        channel = f" ({sources[a].channel})" if a in sources else ""
        values.append(f"{a}{channel} = {'NaN' if v != v else f'{v:g}'}")
    return f"its {name} is dead (constant {', '.join(values)} {raw.raw_unit})"


def unit_inputs(
    rec: Recording, plan: UnitPlan, calibrated: dict[str, CalibratedArray], frame: str
) -> UnitInputs:
    """The unit's :class:`SegmentSignals` without dead axes, and what was left out."""
    live: dict[str, dict[str, NDArray[np.float64]] | None] = {}
    dead: dict[str, str] = {}
    for sensor in ("acc", "gyr", "mag"):
        cal = calibrated.get(sensor)
        if cal is None:
            live[sensor] = None
            continue
        gone = dead_axes(cal)
        if gone:
            dead[sensor] = dead_sentence(rec, plan.unit, sensor, gone)
        axes = {
            a: cal.values[:, i]
            for i, a in enumerate(cal.axes)
            if a in ("x", "y", "z") and a not in gone
        }
        live[sensor] = axes or None
    if not any(live.values()):
        return UnitInputs(None, dead)
    return UnitInputs(
        functools.partial(
            SegmentSignals, fs=rec.fs, segment=plan.segment, frame=frame, unit=plan.unit, **live
        ),
        dead,
    )


def skip_reason(info: AlgorithmInfo, inputs: UnitInputs) -> str | None:
    """Why ``info`` cannot run on these inputs (a required sensor entirely dead), or None."""
    if not inputs.dead:
        return None
    if inputs.signals is None:
        dead = [s for s in info.requires if s in inputs.dead] or list(inputs.dead)
    else:
        dead = [s for s in info.requires if s in inputs.dead and not inputs.signals.axes(s)]
    if not dead:
        return None
    names = " and ".join(SENSOR_NOUNS.get(s, s) for s in dead)
    return f"{info.label} not run: its {names} {'is' if len(dead) == 1 else 'are'} dead"


def left_out(info: AlgorithmInfo, inputs: UnitInputs) -> list[str]:
    """Sentences for the sensors ``info`` uses that are (partly) dead and left out."""
    return [
        f"{info.label} ran without the dead axes: {inputs.dead[s]}"
        for s in (*info.requires, *info.optional)
        if s in inputs.dead
    ]

"""The signal catalogue of a processed recording: raw, calibrated, orientation, derived.

Derived signals: the knee flexion angle per side (thigh pitch − shank pitch, for every
orientation algorithm available on both segments), the total load per foot (sum of its
pressure cells), the magnetometer spike flags (0/1) and the gated-KF motion marker (0/1).

Warnings (:class:`~gaitscope.pipeline._signal.SignalWarning`): a raw signal of a dead channel
names the value it is stuck at and the algorithms not run because of it; calibrated signals
carry their sensor's (nominal calibration, estimated bias); orientation signals those of the
sensors their algorithm used, the inputs left out, and a plausibility check of each angle
against its segment's physical range (:mod:`gaitscope.pipeline._plausibility`). Calibrated
signals of dead channels (NaN throughout) are not offered.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping
from concurrent.futures import Executor, Future
from typing import TYPE_CHECKING, Any

import numpy as np

from gaitscope._threads import max_threads, pool_for
from gaitscope.orientation import get_algorithm
from gaitscope.pipeline import _naming as naming
from gaitscope.pipeline._inputs import live_columns
from gaitscope.pipeline._plausibility import check_range, physical_range
from gaitscope.pipeline._signal import Signal, SignalWarning
from gaitscope.recording import Recording

if TYPE_CHECKING:
    from gaitscope.pipeline._engine import UnitResult

ANGLE_ORDER = ("pitch", "roll", "yaw")


def _dead_warnings(rec: Recording, result: UnitResult) -> dict[tuple[str, str], SignalWarning]:
    """(sensor, axis) → the dead-channel warning of its raw signal."""
    labels = [get_algorithm(name).label for name in result.skipped]
    not_run = f"; not run on this unit (dead inputs): {', '.join(labels)}" if labels else ""
    out = {}
    for flag in rec.flags("dead_channel"):
        if flag.unit != result.unit or flag.sensor is None:
            continue
        warning = SignalWarning("dead_input", f"dead channel: {flag.message}{not_run}")
        for axis in flag.axes:
            out[(flag.sensor, axis)] = warning
    return out


def _raw_signals(rec: Recording, result: UnitResult, out: dict[str, Signal]) -> None:
    unit = result.unit
    spec = rec.device.unit(unit)
    dead = _dead_warnings(rec, result)
    for sensor in rec.sensors(unit):
        arr = rec.raw(unit, sensor)
        for axis in arr.axes:
            sid = naming.raw_id(unit, sensor, axis)
            warning = dead.get((sensor, axis))
            out[sid] = Signal(
                sid, naming.sensor_name(spec, sensor, axis, False), "Raw data", arr.raw_unit,
                rec.time, arr[axis], unit, () if warning is None else (warning,),
            )  # fmt: skip


def _spike_signals(rec: Recording, result: UnitResult, out: dict[str, Signal]) -> None:
    spec = rec.device.unit(result.unit)
    for sensor, mask in result.spikes.items():
        axes = rec.raw(result.unit, sensor).axes
        for i, axis in enumerate(axes):
            sid = f"{result.unit}/{sensor}/{axis}/spikes"
            base = naming.sensor_name(spec, sensor, axis, False)
            label, rest = base.split("(", 1)
            out[sid] = Signal(
                sid, f"{label} spikes({rest}", "Raw data", "", rec.time,
                mask[:, i].astype(np.uint8), result.unit,
            )  # fmt: skip


def _calibrated_signals(rec: Recording, result: UnitResult, out: dict[str, Signal]) -> None:
    unit = result.unit
    spec = rec.device.unit(unit)
    for sensor, cal in result.calibrated.items():
        notes = result.sensor_warnings.get(sensor, ())
        live = live_columns(cal.values)
        for i, axis in enumerate(cal.axes):
            if not live[i]:
                continue  # a dead channel: nothing to offer
            sid = naming.cal_id(unit, sensor, axis)
            out[sid] = Signal(
                sid, naming.sensor_name(spec, sensor, axis, True), "Calibrated", cal.unit,
                rec.time, cal.values[:, i], unit, notes,
            )  # fmt: skip
        if sensor == "pressure" and live.any():
            sid = f"{unit}/load/total"
            total = np.asarray(cal.values, dtype=np.float64).sum(axis=1)
            out[sid] = Signal(
                sid, f"Total load-{spec.label}", "Calibrated", cal.unit, rec.time, total, unit
            )


def input_warnings(result: UnitResult, name: str) -> tuple[SignalWarning, ...]:
    """Warnings of the sensors algorithm ``name`` used on this unit, and of inputs left out."""
    info = get_algorithm(name)
    used = [s for s in (*info.requires, *info.optional) if s in result.calibrated]
    notes = [w for s in used for w in result.sensor_warnings.get(s, ())]
    return (*notes, *result.algorithm_warnings.get(name, ()))


def _plausible(
    values: np.ndarray, segment: str, angle: str, moving: np.ndarray | None, where: str
) -> tuple[SignalWarning, ...]:
    """The range check of an angle of the ``segment``; its warning names the unit (or the
    knee) by ``where``, its label ("Right Foot: roll outside the foot's physical range …")."""
    rng = physical_range(segment, angle)
    warning = None if rng is None else check_range(values, rng, moving)
    return () if warning is None else (SignalWarning(warning.kind, f"{where}: {warning.message}"),)


#: Plausibility checks not yet done: signal id → the future of its checks' warnings (put
#: before the signal's own warnings once done).
_Pending = dict[str, "Future[tuple[SignalWarning, ...]]"]


def _orientation_signals(
    rec: Recording, result: UnitResult, out: dict[str, Signal], jobs: Executor, pending: _Pending
) -> None:
    unit = result.unit
    spec = rec.device.unit(unit)
    label = spec.label
    for name, orientation in result.orientation.items():
        algo_label = get_algorithm(name).label
        notes = input_warnings(result, name)
        for angle in sorted(orientation.angles, key=lambda a: ANGLE_ORDER.index(a)):
            sid = naming.angle_id(unit, angle, name)
            values = orientation.angles[angle]
            pending[sid] = jobs.submit(
                _plausible, values, spec.segment, angle, result.moving, label
            )
            out[sid] = Signal(
                sid, naming.angle_name(label, angle, algo_label), "Orientation", "deg",
                rec.time, values, unit, notes,
            )  # fmt: skip
        if "motion" in orientation.extra:
            sid = f"{unit}/motion/{name}"
            out[sid] = Signal(
                sid, f"Motion marker-{algo_label}-{label}", "Orientation", "", rec.time,
                np.asarray(orientation.extra["motion"]).astype(np.uint8), unit,
            )  # fmt: skip


def _knee_flexion(
    thigh_pitch: np.ndarray, shank_pitch: np.ndarray, where: str
) -> tuple[np.ndarray, tuple[SignalWarning, ...]]:
    """Knee flexion (deg: thigh pitch − shank pitch) and its plausibility check (its warning
    naming the knee by ``where``, "Right Knee")."""
    flexion = thigh_pitch - shank_pitch
    return flexion, _plausible(flexion, "knee", "flexion", None, where)


#: A knee angle being computed: id, display name, unit id, its inputs' warnings, the job.
_Knee = tuple[str, str, str, tuple[SignalWarning, ...], "Future[Any]"]


def _knee_signals(rec: Recording, results: Mapping[str, UnitResult], jobs: Executor) -> list[_Knee]:
    """The knee angles' jobs, per side and algorithm (:func:`_knee_flexion`)."""
    made: list[_Knee] = []
    device = rec.device
    for side in ("right", "left"):
        thigh = next((u for u in device.units if u.side == side and u.segment == "thigh"), None)
        shank = next((u for u in device.units if u.side == side and u.segment == "shank"), None)
        if thigh is None or shank is None or thigh.id not in results or shank.id not in results:
            continue
        t_res, s_res = results[thigh.id].orientation, results[shank.id].orientation
        for name in t_res:
            if name in s_res and "pitch" in t_res[name].angles and "pitch" in s_res[name].angles:
                sid = f"{side}_knee/flexion/{name}"
                knee = f"{side.capitalize()} Knee"
                job = jobs.submit(
                    _knee_flexion, t_res[name].angles["pitch"], s_res[name].angles["pitch"], knee
                )
                notes = dict.fromkeys(
                    (*input_warnings(results[thigh.id], name),
                     *input_warnings(results[shank.id], name))
                )  # fmt: skip
                label = f"Flexion-{get_algorithm(name).label}-{knee}"
                made.append((sid, label, f"{side}_knee", tuple(notes), job))
    return made


def _knee_results(rec: Recording, made: list[_Knee], out: dict[str, Signal]) -> None:
    for sid, label, unit_id, known, job in made:
        flexion, checks = job.result()
        out[sid] = Signal(
            sid, label, "Orientation", "deg", rec.time, flexion, unit_id, (*checks, *known)
        )


#: Threads the catalogue's plausibility checks and knee angles run on (one compiled pass or
#: one subtraction per 1-hour signal, ≈ 1-3 ms each, 38 of them for a GaitWatch card).
CATALOGUE_THREADS = 2


def build_catalogue(rec: Recording, results: Mapping[str, UnitResult]) -> dict[str, Signal]:
    """Every signal of the processed units, in the order of the 2014 lists.

    The orientation angles' plausibility checks and the knee angles run on
    :data:`CATALOGUE_THREADS` threads (the compiled check and NumPy's subtraction release the
    GIL) while the other signals are listed; the catalogue is the same in any order."""
    workers = max_threads(CATALOGUE_THREADS)
    jobs = pool_for(workers, "gaitscope-catalogue")
    with jobs:
        return _build(rec, results, jobs)


def _build(rec: Recording, results: Mapping[str, UnitResult], jobs: Executor) -> dict[str, Signal]:
    raw: dict[str, Signal] = {}
    cal: dict[str, Signal] = {}
    ori: dict[str, Signal] = {}
    pending: _Pending = {}
    for result in results.values():
        _orientation_signals(rec, result, ori, jobs, pending)
    knees = _knee_signals(rec, results, jobs)
    for result in results.values():
        _raw_signals(rec, result, raw)
        _spike_signals(rec, result, raw)
        _calibrated_signals(rec, result, cal)
    _knee_results(rec, knees, ori)
    for sid, checks in pending.items():
        signal = ori[sid]
        ori[sid] = dataclasses.replace(signal, warnings=(*checks.result(), *signal.warnings))
    for signal in (*raw.values(), *cal.values(), *ori.values()):
        signal.values.setflags(write=False)
    return {**raw, **cal, **ori}

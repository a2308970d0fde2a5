"""The processing engine: calibrate, then orient, per unit, in parallel, with a cache."""

from __future__ import annotations

import dataclasses
import functools
import hashlib
import pickle
import threading
from collections.abc import Callable
from concurrent.futures import Executor, Future
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from gaitscope._threads import max_threads, pool_for
from gaitscope.calibration import (
    CalibratedArray,
    CalibrationSet,
    RestBias,
    calibrate_unit,
    calibration_text,
    estimate_rest_bias,
    load_set,
)
from gaitscope.devices import sensor_display_name, unit_display_name
from gaitscope.exceptions import GaitScopeError
from gaitscope.orientation import SegmentOrientation, apply, get_algorithm
from gaitscope.pipeline._cache import ResultCache
from gaitscope.pipeline._catalogue import build_catalogue
from gaitscope.pipeline._config import ProcessingConfig, ProcessingPlan, UnitPlan
from gaitscope.pipeline._inputs import UnitInputs, left_out, skip_reason, unit_inputs
from gaitscope.pipeline._plausibility import moving_mask
from gaitscope.pipeline._progress import Progress, ProgressCallback
from gaitscope.pipeline._result import Result
from gaitscope.pipeline._schedule import (
    LongestFirst,
    algorithm_cost,
    calibration_priority,
    moving_mask_cost,
)
from gaitscope.pipeline._signal import SignalWarning
from gaitscope.recording import Recording

#: Calibration-set statuses that put a ``calibration`` warning on the signals they calibrate
#: and, with ``gyro_bias: auto``, make processing read the gyroscope bias on the rests.
UNTRUSTED_STATUSES = ("nominal", "unverified")

#: Results shared by every call of :func:`process` that does not pass its own cache.
DEFAULT_CACHE: ResultCache[UnitResult] = ResultCache()


@dataclass(frozen=True)
class UnitResult:
    """What processing computed for one unit.

    Attributes
    ----------
    unit
        Unit id.
    calibrated
        Calibrated sensors by sensor id (values in the sensor's display unit).
    orientation
        Orientation outputs by algorithm name.
    spikes
        Effective spike masks (automatic flags with the user's edits) by sensor id.
    warnings
        Sentences about problems found (dead channels, algorithms not run, ...).
    skipped
        Algorithm name → why it was not run (its inputs are dead).
    sensor_warnings
        Sensor id → warnings every signal calibrated from it carries (nominal calibration,
        estimated bias); orientation signals carry those of the sensors their algorithm uses.
    algorithm_warnings
        Algorithm name → warnings of its outputs (an input left out because it is dead).
    gyro_bias
        The gyroscope bias read on the recording's standing rests and subtracted, or None.
    moving_source
        Computes :attr:`moving` when it is first read (None: no live signals).
    """

    unit: str
    calibrated: dict[str, CalibratedArray]
    orientation: dict[str, SegmentOrientation]
    spikes: dict[str, NDArray[np.bool_]] = field(default_factory=dict)
    warnings: tuple[str, ...] = ()
    skipped: dict[str, str] = field(default_factory=dict)
    sensor_warnings: dict[str, tuple[SignalWarning, ...]] = field(default_factory=dict)
    algorithm_warnings: dict[str, tuple[SignalWarning, ...]] = field(default_factory=dict)
    gyro_bias: RestBias | None = None
    moving_source: Callable[[], NDArray[np.bool_] | None] | None = field(
        default=None, repr=False, compare=False
    )

    @functools.cached_property
    def moving(self) -> NDArray[np.bool_] | None:
        """(N,) True where the unit moves (:func:`~gaitscope.pipeline._plausibility.moving_mask`),
        or None without gyroscope and accelerometer; computed when first read (only the
        plausibility checks of orientation angles read it)."""
        return None if self.moving_source is None else self.moving_source()


def _moving_of(fs: float, inputs: UnitInputs) -> NDArray[np.bool_] | None:
    """:func:`moving_mask` of a unit's live gyroscope and accelerometer axes."""
    live = inputs.signals
    assert live is not None  # only made for units with live axes
    return moving_mask(
        fs,
        [live.axis("gyr", a) for a in live.axes("gyr")],
        [live.axis("acc", a) for a in live.axes("acc")],
    )


def unit_calibration_set(
    cal_set: CalibrationSet | None, rec: Recording, plan: UnitPlan
) -> CalibrationSet | None:
    """The set with the plan's per-sensor calibration files in place of the set's entries."""
    if not plan.calibration_files:
        return cal_set
    files = {(plan.unit, s): Path(p) for s, p in plan.calibration_files.items()}
    for (_, sensor), path in files.items():
        if not path.is_file():
            raise GaitScopeError(f"{path}: calibration file for {plan.unit} {sensor} not found")
    if cal_set is None:
        return CalibrationSet(
            id=f"{rec.device.id}-files", device=rec.device.id, path=Path("."), files=files
        )
    return dataclasses.replace(cal_set, files={**cal_set.files, **files}, _cache={})


#: Digests of the device descriptions seen, by object (a description is shared by every
#: recording read through it): (the description, its digest).
_DEVICE_DIGESTS: dict[int, tuple[Any, str]] = {}


def _device_digest(device: Any) -> str:
    """SHA-256 of a device description's pickle (its JSON dump would build pydantic's
    serializer, which a cached description never needs), computed once per object."""
    seen = _DEVICE_DIGESTS.get(id(device))
    if seen is not None and seen[0] is device:
        return seen[1]
    digest = hashlib.sha256(pickle.dumps(device, protocol=4)).hexdigest()
    if len(_DEVICE_DIGESTS) > 256:
        _DEVICE_DIGESTS.clear()
    _DEVICE_DIGESTS[id(device)] = (device, digest)
    return digest


#: :func:`calibration_fingerprint` of a unit without a calibration set.
_NO_CALIBRATION = hashlib.sha256().hexdigest()


def calibration_fingerprint(cal_set: CalibrationSet | None, rec: Recording, unit: str) -> str:
    """SHA-256 of the calibration entries a unit uses (changes when a file changes)."""
    if cal_set is None:  # no entry: the digest of nothing, without listing the sensors
        return _NO_CALIBRATION
    h = hashlib.sha256()
    for sensor in rec.sensors(unit):
        if cal_set.has(unit, sensor):
            h.update(sensor.encode())
            h.update(calibration_text(cal_set.get(unit, sensor), "json").encode())
    return h.hexdigest()


def _spike_masks(rec: Recording, plan: UnitPlan) -> dict[str, NDArray[np.bool_]]:
    masks: dict[str, NDArray[np.bool_]] = {}
    for sensor in rec.sensors(plan.unit):
        auto = rec.spike_mask(plan.unit, sensor)
        if auto is not None:
            masks[sensor] = auto.copy()
    for edit in plan.spikes:
        if not rec.has(plan.unit, edit.sensor):
            raise GaitScopeError(f"spike edit for {plan.unit} {edit.sensor!r}, which it lacks")
        axes = rec.raw(plan.unit, edit.sensor).axes
        if edit.axis not in axes:
            raise GaitScopeError(
                f"spike edit for {plan.unit} {edit.sensor} axis {edit.axis!r}; axes are {axes}"
            )
        mask = masks.setdefault(edit.sensor, np.zeros((rec.n_samples, len(axes)), dtype=bool))
        col = axes.index(edit.axis)
        for indices, value in ((edit.add, True), (edit.remove, False)):
            bad = [i for i in indices if not 0 <= i < rec.n_samples]
            if bad:
                raise GaitScopeError(
                    f"spike edit for {plan.unit} {edit.sensor} {edit.axis}: sample(s) {bad[:5]} "
                    f"outside 0..{rec.n_samples - 1}"
                )
            mask[indices, col] = value
    return masks


def _calibration_warnings(
    cal_set: CalibrationSet | None, rec: Recording, plan: UnitPlan, sensors: list[str]
) -> dict[str, list[SignalWarning]]:
    """A ``calibration`` warning for each sensor calibrated from a nominal/unverified set."""
    out: dict[str, list[SignalWarning]] = {s: [] for s in sensors}
    if cal_set is None or cal_set.status not in UNTRUSTED_STATUSES:
        return out
    spec = rec.device.unit(plan.unit)
    for sensor in sensors:
        if spec.sensors[sensor].calibration == "none" or sensor in plan.calibration_files:  # type: ignore[index]
            continue
        what = (
            "datasheet or estimated values, not measured on this unit"
            if cal_set.status == "nominal"
            else "measured but never verified"
        )
        out[sensor].append(
            SignalWarning(
                "calibration",
                f"{sensor_display_name(rec.device, plan.unit, sensor)} calibrated with the "
                f"{cal_set.status} calibration set "
                f"{cal_set.id!r} ({what}); calibrate the unit (gaitscope calibrate) for "
                "trustworthy values",
            )
        )
    return out


def _wants_rest_bias(cal_set: CalibrationSet | None, plan: UnitPlan) -> bool:
    if plan.gyro_bias == "rests":
        return True
    if plan.gyro_bias == "calibration" or "gyr" in plan.calibration_files:
        return False
    return cal_set is not None and cal_set.status in UNTRUSTED_STATUSES


def _subtract_rest_bias(
    rec: Recording, cal_set: CalibrationSet | None, plan: UnitPlan,
    calibrated: dict[str, CalibratedArray],
) -> tuple[RestBias | None, SignalWarning | None]:  # fmt: skip
    """Read the gyroscope bias on the standing rests and subtract it (in ``calibrated``)."""
    gyr = calibrated.get("gyr")
    if gyr is None or not _wants_rest_bias(cal_set, plan):
        return None, None
    acc = calibrated.get("acc")
    bias = estimate_rest_bias(rec.time, gyr.values, acc.values if acc else None, gyr.axes)
    why = (
        "always (gyro_bias: rests)"
        if plan.gyro_bias == "rests"
        else f"because the calibration set {getattr(cal_set, 'id', '')!r} is "
        f"{getattr(cal_set, 'status', '')}"
    )
    if bias is None:
        return None, SignalWarning(
            "bias_estimated",
            f"{sensor_display_name(rec.device, plan.unit, 'gyr')} bias not re-estimated {why}: no "
            "standing rest of 2 s or more "
            "at the recording's start or end; the calibration's bias is used",
        )
    calibrated["gyr"] = dataclasses.replace(gyr, values=gyr.values - bias.at(rec.time))
    return bias, SignalWarning(
        "bias_estimated",
        f"{unit_display_name(rec.device, plan.unit)} {bias.describe()}, {why} (subtracted)",
    )


@dataclass(frozen=True)
class _Calibrated:
    """Stage 1 of a unit: its calibrated sensors and the signals the algorithms take."""

    calibrated: dict[str, CalibratedArray]
    spikes: dict[str, NDArray[np.bool_]]
    inputs: UnitInputs
    warnings: tuple[str, ...]
    sensor_warnings: dict[str, tuple[SignalWarning, ...]]
    gyro_bias: RestBias | None
    moving: Callable[[], NDArray[np.bool_] | None] | None


def _calibrate(
    rec: Recording, cal_set: CalibrationSet | None, plan: UnitPlan, frame: str, progress: Progress
) -> _Calibrated:
    label = rec.device.unit(plan.unit).label.lower()
    progress.stage(f"Calibrating {label}")
    spikes = _spike_masks(rec, plan)
    unit_cal = calibrate_unit(
        rec, cal_set, plan.unit, spike_masks={(plan.unit, s): m for s, m in spikes.items()}
    )
    calibrated = dict(unit_cal.signals)
    notes = _calibration_warnings(cal_set, rec, plan, list(calibrated))
    bias, bias_note = _subtract_rest_bias(rec, cal_set, plan, calibrated)
    if bias_note is not None:
        notes["gyr"].append(bias_note)
    progress.advance()
    inputs = unit_inputs(rec, plan, calibrated, frame)
    moving = None if inputs.make is None else functools.partial(_moving_of, rec.fs, inputs)
    return _Calibrated(
        calibrated, spikes, inputs, tuple(unit_cal.warnings),
        {k: tuple(v) for k, v in notes.items() if v}, bias, moving,
    )  # fmt: skip


def _orient(
    rec: Recording, plan: UnitPlan, name: str, params: dict[str, Any], inputs: UnitInputs,
    progress: Progress,
) -> SegmentOrientation | str:  # fmt: skip
    """The algorithm's result, or why it was not run (its inputs are dead)."""
    label = rec.device.unit(plan.unit).label.lower()
    progress.stage(f"Orienting {label} ({name})")
    info = get_algorithm(name)
    reason = skip_reason(info, inputs)
    if reason is None:
        assert inputs.signals is not None
        try:
            reason = apply(name, inputs.signals, params)  # type: ignore[assignment]
        except GaitScopeError as exc:
            uses = [s for s in (*info.requires, *info.optional) if s in inputs.dead]
            if not uses:
                raise
            reason = f"{info.label} not run: {exc}; " + "; ".join(inputs.dead[s] for s in uses)
    progress.advance()
    return reason  # type: ignore[return-value]


@dataclass(frozen=True)
class _Queued:
    """A unit's calibration and the tasks it queued: its algorithms and its moving mask."""

    cal: _Calibrated
    outputs: list[tuple[str, Future[SegmentOrientation | str]]]
    moving: Future[NDArray[np.bool_] | None] | None


def _calibrate_and_queue(
    pool: LongestFirst, rec: Recording, cal_set: CalibrationSet | None, plan: UnitPlan,
    frame: str, progress: Progress, n_axes: int,
) -> _Queued:  # fmt: skip
    """Calibrate a unit, then queue its algorithms from this worker (the trunk's EKF starts on
    the next free worker, without waiting for the calling thread to wake up) and, beside them,
    the moving mask the catalogue's plausibility checks read for every orientation angle."""
    cal = _calibrate(rec, cal_set, plan, frame, progress)
    n = rec.n_samples
    outputs = [
        (
            name,
            pool.submit_costed(
                algorithm_cost(name, n_axes, n),
                _orient, rec, plan, name, prm, cal.inputs, progress,
            ),
        )
        for name, prm in plan.algorithms
    ]  # fmt: skip
    moving = None
    if cal.moving is not None and outputs and not pool.inline:  # inline: left to its reader
        moving = pool.submit_costed(moving_mask_cost(n_axes, n), cal.moving)
    return _Queued(cal, outputs, moving)


def _unit_result(unit: str, queued: _Queued, label: str) -> UnitResult:
    """The unit `unit`'s result from its queued tasks; its warnings name it by `label`."""
    cal = queued.cal
    orientation: dict[str, SegmentOrientation] = {}
    skipped: dict[str, str] = {}
    notes: dict[str, tuple[SignalWarning, ...]] = {}
    for name, future in queued.outputs:
        out = future.result()
        if isinstance(out, str):
            skipped[name] = out
            continue
        orientation[name] = out
        for angle in out.angles.values():  # read-only, as the signal catalogue shows them
            angle.setflags(write=False)  # (set here: the catalogue is built when first read)
        gone = left_out(get_algorithm(name), cal.inputs)
        if gone:
            notes[name] = tuple(SignalWarning("dead_input", g) for g in gone)
    moving = cal.moving
    if queued.moving is not None:
        mask = queued.moving.result()
        if mask is not None:  # every reader gets this one array: none may change it
            mask.setflags(write=False)
        moving = functools.partial(_given, mask)
    return UnitResult(
        unit, cal.calibrated, orientation, cal.spikes,
        warnings=(*cal.warnings, *(f"{label}: {r}" for r in skipped.values())),
        skipped=skipped, sensor_warnings=cal.sensor_warnings, algorithm_warnings=notes,
        gyro_bias=cal.gyro_bias, moving_source=moving,
    )  # fmt: skip


def _given(mask: NDArray[np.bool_] | None) -> NDArray[np.bool_] | None:
    """A moving mask computed already (on the pool)."""
    return mask


def _input_axes(rec: Recording, unit: str) -> int:
    """The unit's accelerometer, gyroscope and magnetometer axes (what its tasks' costs
    scale with)."""
    return sum(len(rec.raw(unit, s).axes) for s in rec.sensors(unit) if s in ("acc", "gyr", "mag"))


def _pool(workers: int) -> Executor:
    """The pool the tasks run on: ``workers`` threads, or the calling thread for one."""
    return pool_for(workers)


def process(
    recording: Recording,
    config: ProcessingConfig | dict[str, Any] | None = None,
    *,
    progress: ProgressCallback | None = None,
    cancel: threading.Event | None = None,
    cache: ResultCache[UnitResult] | None = None,
) -> Result:
    """Calibrate and orient the selected units of a recording.

    Parameters
    ----------
    recording
        The recording (raw data are not modified).
    config
        What to compute; defaults from the device description when None.
    progress
        Called as ``progress(fraction, stage)`` from worker threads ("Calibrating right shank"),
        or from the calling thread when there is a single task.
    cancel
        Set this event to stop; :class:`~gaitscope.exceptions.CancelledError` is raised at the
        next stage boundary (well under a second).
    cache
        Per-unit result cache; :data:`DEFAULT_CACHE` when None. Changing one unit's
        parameters recomputes only that unit.

    Returns
    -------
    Result
        The signal catalogue and the per-unit results.
    """
    if not isinstance(config, ProcessingConfig):
        config = ProcessingConfig.parse(config or {})
    plan: ProcessingPlan = config.resolve(recording.device, recording.units)
    cache = DEFAULT_CACHE if cache is None else cache
    base_set = (
        load_set(plan.calibration_set, roots=list(plan.calibration_roots) or None)
        if plan.calibration_set is not None
        else None
    )
    sets = {u: unit_calibration_set(base_set, recording, p) for u, p in plan.units.items()}
    total = sum(1 + len(p.algorithms) for p in plan.units.values())
    tracker = Progress(total, progress, cancel)
    tracker.check()
    sha = recording.metadata.sha256
    # the same file read through another device description (a corrected unit or sign) is
    # other data: the description is part of every key (its pickle: dumping it as JSON would
    # build pydantic's serializer, which a cached description never needs)
    device = _device_digest(recording.device)

    results: dict[str, UnitResult] = {}
    todo: dict[str, tuple[UnitPlan, tuple[str, str]]] = {}
    for unit, unit_plan in plan.units.items():
        fingerprint = calibration_fingerprint(sets[unit], recording, unit)
        key = (sha, f"{device}:{unit_plan.key(fingerprint, plan.frame)}")
        cached = cache.get(key)
        if cached is not None:
            results[unit] = cached
            tracker.advance(1 + len(unit_plan.algorithms))
        else:
            todo[unit] = (unit_plan, key)
    # Two stages on one pool: each unit's calibration, which then queues every (unit, algorithm)
    # as its own task, so that one unit with many algorithms (the trunk) does not become the
    # critical path. The ready task with the largest cost estimate runs first
    # (pipeline._schedule): the trunk's calibration, then its EKF as soon as it can start, the
    # short tasks beside them. The numba kernels release the GIL.
    n_tasks = sum(len(p.algorithms) for p, _ in todo.values())
    workers = max_threads(max(n_tasks, len(todo), 1))
    n = recording.n_samples
    axes = {u: _input_axes(recording, u) for u in todo}
    priority = {
        u: calibration_priority((a for a, _ in p.algorithms), axes[u], n)
        for u, (p, _) in todo.items()
    }
    # one task at a time (one unit, no orientation): in this thread, without starting one
    with LongestFirst(_pool(workers)) as pool:
        try:
            stage1 = {  # in priority order: the first worker takes the first one
                u: pool.submit_costed(
                    priority[u], _calibrate_and_queue,
                    pool, recording, sets[u], todo[u][0], plan.frame, tracker, axes[u],
                )
                for u in sorted(todo, key=lambda u: -priority[u])
            }  # fmt: skip
            for unit, (_, key) in todo.items():
                label = unit_display_name(recording.device, unit)
                result = _unit_result(unit, stage1[unit].result(), label)
                cache.put(key, result)
                results[unit] = result
        except BaseException:
            if cancel is not None:
                cancel.set()
            pool.shutdown(wait=True, cancel_futures=True)  # the queued tasks not started
            raise
    results = {u: results[u] for u in plan.units}
    tracker.check()
    tracker.finish("Done")
    return Result(
        recording=recording, plan=plan, units=results,
        signals=functools.partial(build_catalogue, recording, results),
    )  # fmt: skip

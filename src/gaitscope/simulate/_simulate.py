"""``simulate`` and ``simulate_calibration_session``: the simulator's entry points.

Both assemble the same pipeline: kinematics of every unit (body model and/or calibration
jig) → true sensor values → sensor models and inverse calibration → raw counts in the
device's native layout, with the ground truth. Every random draw comes from a stream named
after what it is for (``gait``, ``noise/<unit>/<sensor>`` …) seeded by ``seed``, so a seed
gives the same recording and changing one option does not reshuffle the others.
"""

from __future__ import annotations

import zlib
from collections.abc import Mapping
from datetime import datetime
from pathlib import Path
from typing import Any

import numpy as np

from gaitscope.devices import CsvFormat, DeviceSpec, load_device
from gaitscope.exceptions import ParameterError
from gaitscope.params import validate_params
from gaitscope.simulate._body import MOUNT_S, BodySettings, check_unit
from gaitscope.simulate._calibration import (
    SensorCalibration,
    default_calibrations,
    random_calibrations,
)
from gaitscope.simulate._gait import (
    EVENT_PHASES,
    RAMP_S,
    GaitSettings,
    WalkPlan,
    plan_walk,
)
from gaitscope.simulate._jets import FloatArray
from gaitscope.simulate._maneuvers import (
    MANEUVER_KINDS,
    Segment,
    maneuver_segments,
    segment_intervals,
    segments_duration,
)
from gaitscope.simulate._motions import Motions, body_motions, jig_motions
from gaitscope.simulate._native import csv_layout, gaitwatch_header, gaitwatch_table
from gaitscope.simulate._params import CSV_ONLY, SIMULATION_PARAMS
from gaitscope.simulate._pressure import load_to_counts
from gaitscope.simulate._sensors import (
    MuxResult,
    RawSensor,
    draw_drift,
    multiplex,
    sensor_model,
    to_counts,
)
from gaitscope.simulate._simulation import Simulation
from gaitscope.simulate._truth import GroundTruth

GAITWATCH_RATES_HZ = (50, 100, 200, 400)


def _stream(seed: int, name: str) -> np.random.Generator:
    return np.random.default_rng(
        np.random.SeedSequence([int(seed) & 0xFFFFFFFF, zlib.crc32(name.encode())])
    )


def _sampling_rate(device: DeviceSpec, fs_hz: float) -> float:
    fs = float(fs_hz) if fs_hz else float(device.sampling_rate_hz or 0.0)
    if fs <= 0:
        raise ParameterError(f"device {device.id!r} gives no sampling rate; pass fs_hz")
    if device.format.kind == "gaitwatch" and fs not in GAITWATCH_RATES_HZ:
        rates = ", ".join(map(str, GAITWATCH_RATES_HZ))
        raise ParameterError(f"parameter 'fs_hz' is {fs:g}; GaitWatch records at {rates} Hz")
    fmt = device.format
    if isinstance(fmt, CsvFormat) and fmt.time is not None and fmt.time.unit != "samples":
        ticks = {"s": 1.0, "ms": 1e3, "us": 1e6}[fmt.time.unit] / fs
        if abs(ticks - round(ticks)) > 1e-9:
            raise ParameterError(
                f"parameter 'fs_hz' is {fs:g}; device {device.id!r} stamps samples in whole "
                f"{fmt.time.unit}, so the period must be a whole number of them (e.g. 20, 25 Hz)"
            )
    return fs


def _field_ned(values: Mapping[str, Any]) -> FloatArray:
    inc = np.deg2rad(values["mag_inclination_deg"])
    return values["mag_field_gauss"] * np.array([np.cos(inc), 0.0, np.sin(inc)])


def _round_list(x: FloatArray, digits: int = 6) -> list[float]:
    return [round(float(v), digits) for v in x]


# -- raw counts -------------------------------------------------------------------------------
def _raw_counts(
    device: DeviceSpec,
    signals: dict[str, dict[str, FloatArray]],
    calibrations: dict[tuple[str, str], SensorCalibration],
    values: Mapping[str, Any],
    fs: float,
    seed: int,
    active_mag: np.ndarray | None,
    truth: GroundTruth,
) -> dict[tuple[str, str], RawSensor | MuxResult]:
    n = truth.n_samples
    duration = n / fs
    raws: dict[tuple[str, str], RawSensor | MuxResult] = {}
    for unit in device.units:
        for sensor, spec in unit.sensors.items():
            if sensor not in signals.get(unit.id, {}):
                continue
            true = signals[unit.id][sensor]
            cal = calibrations[(unit.id, sensor)]
            model = sensor_model(unit.segment, sensor)
            rng = _stream(seed, f"noise/{unit.id}/{sensor}")
            bias = None
            if sensor == "gyr" and values["gyro_drift_dps"] > 0:
                drift = draw_drift(
                    _stream(seed, f"drift/{unit.id}"),
                    duration,
                    true.shape[1],
                    values["gyro_drift_dps"],
                )
                bias = drift.at(truth.time)
                truth.gyro_drift[unit.id] = {
                    "time_s": drift.time.tolist(),
                    "bias_dps": drift.bias_dps.tolist(),
                    "axes": list(spec.axis_names),
                }
            if sensor == "pressure":
                baseline = np.asarray(
                    _stream(seed, f"baseline/{unit.id}").uniform(10.0, 16.0, true.shape[1])
                )
                true = load_to_counts(true, baseline)
            raw = to_counts(
                true, cal, spec, model, rng, noise_scale=values["noise_scale"], bias_dps=bias
            )
            if sensor == "pressure":
                truth.pressure_load[unit.id] = signals[unit.id][sensor]
                truth.signals.setdefault(unit.id, {})[sensor] = true
            if raw.saturated.any():
                idx = np.flatnonzero(raw.saturated.any(axis=1))
                truth.saturation.setdefault(unit.id, {})[sensor] = {
                    "count": int(idx.size),
                    "samples": idx[:1000].tolist(),
                }
            truth.calibration.setdefault(unit.id, {})[sensor] = cal.to_dict()
            if spec.multiplexed is not None:
                mux = multiplex(
                    raw.counts,
                    spec.multiplexed,
                    _stream(seed, f"mux/{unit.id}/{sensor}"),
                    drop_rate=values["mag_drop_rate"],
                    spikes_per_min=values["mag_spikes_per_min"],
                    fs=fs,
                    active=active_mag,
                )
                truth.mag_spikes += [{"unit": unit.id, **s} for s in mux.spikes]
                truth.mag_dropped[unit.id] = mux.dropped.tolist()
                raws[(unit.id, sensor)] = mux
            else:
                raws[(unit.id, sensor)] = raw
    return raws


# -- truth ------------------------------------------------------------------------------------
def _kinematic_truth(device: DeviceSpec, motions: Motions, truth: GroundTruth) -> None:
    """Angles (converted to degrees in place: ``motions`` is not used afterwards), quaternions,
    knee flexion, pelvis and heading."""
    pitch: dict[tuple[str, str], FloatArray] = {}
    for unit in device.units:
        deg = np.rad2deg(motions.euler[unit.id], out=motions.euler[unit.id])
        truth.angles[unit.id] = {"yaw": deg[0], "pitch": deg[1], "roll": deg[2]}
        if unit.id in motions.quaternions:
            truth.quaternions[unit.id] = motions.quaternions[unit.id]
        if unit.segment in ("thigh", "shank"):
            pitch[(unit.side, unit.segment)] = deg[1]
    for side in ("right", "left"):
        if (side, "thigh") in pitch and (side, "shank") in pitch:
            truth.knee_flexion[side] = pitch[(side, "thigh")] - pitch[(side, "shank")]
    if motions.pelvis is not None and motions.heading is not None:
        truth.pelvis_position = motions.pelvis
        truth.heading = np.rad2deg(motions.heading, out=motions.heading)


def _gait_truth(plan: WalkPlan, fs: float, truth: GroundTruth, t_body: float, t_end: float) -> None:
    def sample(t: FloatArray) -> list[int]:
        return [int(i) for i in np.clip(np.rint(t * fs), 0, truth.n_samples - 1)]

    turn_starts = np.array([turn.start_s for turn in plan.turns])
    for side in ("right", "left"):
        truth.events[side] = {}
        truth.event_times[side] = {}
        for event in EVENT_PHASES:
            t = plan.event_times(side, event)
            t = t[(t >= 0) & (t < t_end)]
            truth.events[side][event] = sample(t)
            truth.event_times[side][event] = _round_list(t)
        offset = 0.0 if side == "right" else 0.5
        t_ic = np.asarray(truth.event_times[side]["initial_contact"])
        cycles = np.rint(np.interp(t_ic, plan.path_time, plan.path_phase) + offset).astype(np.int64)
        points, _ = plan.landing_points(side, cycles)
        strides = []
        for i in range(len(t_ic) - 1):
            if cycles[i + 1] != cycles[i] + 1:
                continue
            t0, t1 = float(t_ic[i]), float(t_ic[i + 1])
            k = int(np.searchsorted(turn_starts, t1)) - 1  # latest turn starting before t1
            turning = k >= 0 and turn_starts[k] + plan.settings.turn_s > t0
            strides.append(
                {
                    "start": sample(np.array([t0]))[0],
                    "stop": sample(np.array([t1]))[0],
                    "start_s": round(t0, 6),
                    "stop_s": round(t1, 6),
                    "duration_s": round(t1 - t0, 6),
                    "length_m": round(float(np.linalg.norm((points[i + 1] - points[i])[:2])), 6),
                    "turning": bool(turning),
                }
            )
        truth.strides[side] = strides
    marks = [("stand", t_body)]
    marks.append(("walk", plan.walk_start_s))
    for turn in plan.turns:
        marks += [("turn", turn.start_s), ("walk", turn.start_s + plan.settings.turn_s)]
    marks.append(("stand", plan.walk_stop_s))
    for (kind, t0), (_, t1) in zip(marks, [*marks[1:], ("end", t_end)], strict=True):
        if t1 > t0:
            truth.activities.append(
                {
                    "kind": kind,
                    "start": int(np.ceil(t0 * fs - 1e-9)),
                    "stop": min(int(np.ceil(t1 * fs - 1e-9)), truth.n_samples),
                    "start_s": round(t0, 6),
                    "stop_s": round(t1, 6),
                }
            )


def _slice_truth(truth: GroundTruth, keep: np.ndarray) -> None:
    """Keep only the rows a CSV file holds; re-index events and intervals to them."""
    truth.time = truth.time[keep]
    for unit in truth.angles:
        truth.angles[unit] = {k: v[keep] for k, v in truth.angles[unit].items()}
    truth.quaternions = {k: v[keep] for k, v in truth.quaternions.items()}
    truth.knee_flexion = {k: v[keep] for k, v in truth.knee_flexion.items()}
    truth.signals = {u: {s: v[keep] for s, v in d.items()} for u, d in truth.signals.items()}
    truth.pressure_load = {k: v[keep] for k, v in truth.pressure_load.items()}
    if truth.pelvis_position is not None:
        truth.pelvis_position = truth.pelvis_position[keep]
    if truth.heading is not None:
        truth.heading = truth.heading[keep]

    def remap(i: int) -> int:
        return int(min(np.searchsorted(keep, i), keep.shape[0] - 1))

    for side, events in truth.events.items():
        for name in events:
            events[name] = [
                int(np.argmin(np.abs(truth.time - t))) for t in truth.event_times[side][name]
            ]
    for strides in truth.strides.values():
        for s in strides:
            s["start"], s["stop"] = remap(s["start"]), remap(s["stop"])
    for item in [*truth.activities, *truth.maneuvers]:
        item["start"], item["stop"] = remap(item["start"]), min(remap(item["stop"]), keep.shape[0])
    for sensors in truth.saturation.values():
        for info in sensors.values():
            kept = np.searchsorted(keep, np.asarray(info["samples"], dtype=np.int64))
            info["samples"] = sorted({int(k) for k in kept if k < keep.shape[0]})


# -- assembly ---------------------------------------------------------------------------------
def _assemble(
    device: DeviceSpec,
    time: FloatArray,
    fs: float,
    motions: Motions,
    calibrations: dict[tuple[str, str], SensorCalibration],
    values: Mapping[str, Any],
    seed: int,
    truth: GroundTruth,
    *,
    active_mag: np.ndarray | None,
    start_time: datetime | None,
    file_number: int,
    prefix: str,
) -> Simulation:
    signals = motions.signals
    for unit_id, sensors in signals.items():
        for sensor, v in sensors.items():
            if sensor != "pressure":
                truth.signals.setdefault(unit_id, {})[sensor] = v
    _kinematic_truth(device, motions, truth)
    raws = _raw_counts(device, signals, calibrations, values, fs, seed, active_mag, truth)
    n = time.shape[0]
    if device.format.kind == "gaitwatch":
        table, names = gaitwatch_table(device, n, raws)
        header = gaitwatch_header(
            device, n, fs, names, start_time=start_time, file_number=file_number, prefix=prefix
        )
        return Simulation(device, fs, truth, table=table, header=header)
    dead = {"none": (), "both": ("right", "left")}.get(values["dead_imu"], (values["dead_imu"],))
    dead_units = tuple(u.id for u in device.units if u.side in dead and u.segment == "foot")
    if values["dead_imu"] != "none" and not dead_units:
        raise ParameterError(
            f"parameter 'dead_imu': device {device.id!r} has no {values['dead_imu']} foot unit"
        )
    layout = csv_layout(
        device,
        time,
        raws,
        _stream(seed, "file"),
        dropped_gaps=values["dropped_gaps"],
        repeated_stamps=values["repeated_stamps"],
        dead_units=dead_units,
        time_start_ms=values["time_start_ms"],
    )
    truth.file_edits = layout.edits
    if layout.keep.shape[0] != n:
        _slice_truth(truth, layout.keep)
    preamble = ("WAGYRO;10",) if device.id == "wagyromag" else ()
    return Simulation(device, fs, truth, columns=layout.columns, preamble=preamble)


def _calibrations(
    device: DeviceSpec, randomize: bool, calibration: Any, seed: int, field_gauss: float
) -> dict[tuple[str, str], SensorCalibration]:
    if randomize:
        if calibration is not None:
            raise ParameterError(
                "give either calibration=<set> or randomize_calibration=True, not both"
            )
        return random_calibrations(device, _stream(seed, "calibration"), field_gauss)
    return default_calibrations(device, calibration)


def _validated(device: DeviceSpec, given: dict[str, Any]) -> dict[str, Any]:
    values = validate_params(SIMULATION_PARAMS, given, owner=f"simulate (device {device.id!r})")
    if device.format.kind != "csv":
        bad = [
            p
            for p in CSV_ONLY
            if given.get(p) not in (None, next(s.default for s in SIMULATION_PARAMS if s.name == p))
        ]
        if bad:
            raise ParameterError(
                f"simulate (device {device.id!r}): parameter(s) {', '.join(bad)} apply to CSV "
                "devices only"
            )
    return values


def simulate(
    device: str | Path | DeviceSpec = "gaitwatch",
    duration_s: float = 60.0,
    *,
    seed: int = 0,
    cadence_spm: float = 105.0,
    speed_m_s: float = 1.1,
    walkway_m: float = 10.0,
    with_calibration: bool = False,
    randomize_calibration: bool = False,
    calibration: Any = None,
    start_time: datetime | None = None,
    file_number: int = 1,
    prefix: str = "SIM",
    **params: Any,
) -> Simulation:
    """Simulate a recording of walking along a walkway, with its ground truth.

    The person stands, walks at ``cadence_spm`` and ``speed_m_s`` along a ``walkway_m``
    walkway turning 180° at its ends, and stands again; every unit of the device follows its
    body segment (docs/simulator.md). Raw counts invert the calibration models.

    Parameters
    ----------
    device
        Built-in device id (``gaitwatch``, ``ecnsole``), a YAML description or a spec; its
        units must be shank, thigh, arm, trunk or foot units.
    duration_s
        Length of the gait part (s): standing, walking, standing.
    seed
        Seed of every random draw; the same seed gives the same recording.
    cadence_spm, speed_m_s, walkway_m
        Steps per minute, walking speed (m/s), straight distance between turns (m).
    with_calibration
        Start the recording with a calibration part (static poses for the accelerometers,
        known turns about each gyroscope axis, random rotations for the magnetometer), then
        mount the units on the body.
    randomize_calibration
        Draw the calibration parameters within lab-like ranges instead of using the device's
        default calibration set.
    calibration
        A calibration set (id, folder or :class:`~gaitscope.calibration.CalibrationSet`) to
        invert instead of the device's default.
    start_time
        GaitWatch clock of the first sample (default 2014-02-03 11:10:00).
    file_number, prefix
        GaitWatch header's file number and prefix.
    **params
        Any other parameter of :data:`SIMULATION_PARAMS` (noise, drift, spikes, body, file
        faults), validated against its spec.

    Returns
    -------
    Simulation
        Raw data in the device's layout, ``.truth``, ``.write(path)``, ``.recording()``.

    Raises
    ------
    ParameterError
        For an unknown or out-of-range parameter, a duration too short to walk, a device the
        simulator cannot model.
    """
    spec = load_device(device)
    given = {
        "duration_s": duration_s,
        "cadence_spm": cadence_spm,
        "speed_m_s": speed_m_s,
        "walkway_m": walkway_m,
        **params,
    }
    values = _validated(spec, given)
    for unit in spec.units:
        check_unit(unit)
    fs = _sampling_rate(spec, values["fs_hz"])
    settings = GaitSettings(
        cadence_spm=values["cadence_spm"],
        speed_m_s=values["speed_m_s"],
        walkway_m=values["walkway_m"],
        turn_s=values["turn_s"],
        stand_start_s=values["stand_start_s"],
        stand_end_s=values["stand_end_s"],
        stride_cv=values["stride_cv"],
    )
    segments = (
        maneuver_segments(
            "full", _stream(seed, "maneuvers"), rotation_deg=values["rotation_deg"], fs=fs
        )
        if with_calibration
        else []
    )
    t_body = segments_duration(segments) + MOUNT_S if with_calibration else 0.0
    walk_start = t_body + settings.stand_start_s
    walk_stop = t_body + values["duration_s"] - settings.stand_end_s
    if walk_stop - walk_start < 2.0 * RAMP_S + 1.0:
        raise ParameterError(
            f"simulate: parameter 'duration_s' is {values['duration_s']:g} s; it must exceed the "
            f"standing before and after ({settings.stand_start_s:g} + {settings.stand_end_s:g} s) "
            f"by at least {2 * RAMP_S + 1:g} s of walking"
        )
    t_end = t_body + values["duration_s"]
    time = np.arange(round(t_end * fs), dtype=np.float64) / fs
    plan = plan_walk(
        settings,
        walk_start,
        walk_stop,
        (0.0, t_end),
        _stream(seed, "gait"),
        np.deg2rad(values["heading_deg"]),
    )
    body = BodySettings(
        trunk_lean_deg=values["trunk_lean_deg"],
        arm_swing_deg=values["arm_swing_deg"],
        impact_g=values["impact_g"],
    )
    motions = body_motions(
        spec,
        plan,
        time,
        body,
        _field_ned(values),
        segments=segments if with_calibration else None,
        t_body=t_body,
    )
    truth = GroundTruth(device=spec.id, fs=fs, time=time)
    if with_calibration:
        t_mount = t_body - MOUNT_S
        i_mount, i_body = int(np.ceil(t_mount * fs - 1e-9)), int(np.ceil(t_body * fs - 1e-9))
        chain = [*segments, Segment("mount", MOUNT_S, label="mount on the body", moving=True)]
        truth.maneuvers = segment_intervals(chain, fs, time.shape[0])
        truth.maneuvers[-1].pop("axis", None)
        truth.maneuvers[-1].pop("angle_deg", None)
        truth.activities.append(
            {"kind": "calibration", "start": 0, "stop": i_mount, "start_s": 0.0, "stop_s": t_mount}
        )
        truth.activities.append(
            {
                "kind": "mount",
                "start": i_mount,
                "stop": i_body,
                "start_s": t_mount,
                "stop_s": t_body,
            }
        )
    _gait_truth(plan, fs, truth, t_body, t_end)
    cal_source = (
        "random"
        if randomize_calibration
        else str(getattr(calibration, "id", calibration) or spec.calibration_set)
    )
    truth.parameters = {
        **values,
        "seed": seed,
        "with_calibration": with_calibration,
        "randomize_calibration": randomize_calibration,
        "calibration_source": cal_source,
        "fs": fs,
    }
    calibrations = _calibrations(
        spec, randomize_calibration, calibration, seed, values["mag_field_gauss"]
    )
    return _assemble(
        spec, time, fs, motions, calibrations, values, seed, truth,
        active_mag=None, start_time=start_time, file_number=file_number, prefix=prefix,
    )  # fmt: skip


_KIND_SENSORS = {
    "acc1d": ("acc",),
    "acc3d": ("acc",),
    "gyro": ("gyr",),
    "mag": ("mag",),
    "imu": ("acc", "gyr"),
}


def simulate_calibration_session(
    device: str | Path | DeviceSpec,
    unit: str,
    sensor: str,
    kind: str,
    *,
    seed: int = 0,
    randomize_calibration: bool = True,
    calibration: Any = None,
    rotation_deg: float = 180.0,
    noise_scale: float = 1.0,
    start_time: datetime | None = None,
    **params: Any,
) -> Simulation:
    """Simulate a calibration session: every unit on the jig, moved for one calibration.

    Parameters
    ----------
    device
        Device id, YAML description or spec.
    unit, sensor
        The unit and sensor the session calibrates (checked to exist; the truth's ``focus``).
    kind
        ``acc1d`` (±1 g two-point poses on each of the sensor's axes), ``acc3d`` (twelve
        well-spread static poses), ``gyro`` (rests and two known turns of ``rotation_deg``
        about each axis), ``mag`` (random rotations covering the sphere) or ``imu`` (six
        faces and one turn about each axis: a Ferraris session).
    seed
        Seed of every random draw.
    randomize_calibration
        Draw the true parameters within lab-like ranges (default), else use the device's
        default set (or ``calibration``).
    rotation_deg
        Angle of each known turn (°).
    noise_scale
        Multiplies the sensors' white noise.
    **params
        Other :data:`SIMULATION_PARAMS` (``gyro_drift_dps``, ``mag_spikes_per_min`` …).

    Returns
    -------
    Simulation
        ``truth.calibration[unit][sensor]`` holds the true parameters, ``truth.maneuvers``
        the intervals (static poses with their ``up_body`` direction, turns with axis and
        angle).
    """
    spec = load_device(device)
    unit_spec = spec.unit(unit)
    if sensor not in unit_spec.sensors:
        raise ParameterError(
            f"unit {unit!r} has no {sensor!r} sensor; it has {', '.join(unit_spec.sensors)}"
        )
    if kind not in _KIND_SENSORS:
        raise ParameterError(
            f"unknown calibration kind {kind!r}; expected one of {', '.join(_KIND_SENSORS)}"
        )
    if sensor not in _KIND_SENSORS[kind]:
        raise ParameterError(
            f"a {kind!r} session calibrates {' or '.join(_KIND_SENSORS[kind])}, not {sensor!r}"
        )
    assert kind in MANEUVER_KINDS
    for u in spec.units:
        check_unit(u)
    given = {"rotation_deg": rotation_deg, "noise_scale": noise_scale, **params}
    values = _validated(spec, given)
    fs = _sampling_rate(spec, values["fs_hz"])
    axes = spec.unit(unit).sensors[sensor].axis_names
    segments = maneuver_segments(
        kind,
        _stream(seed, "maneuvers"),
        acc_axes=axes,
        gyro_axes=axes,
        rotation_deg=values["rotation_deg"],
        fs=fs,
    )
    duration = segments_duration(segments) + 1.0
    time = np.arange(round(duration * fs), dtype=np.float64) / fs
    motions = jig_motions(spec, time, segments, _field_ned(values))
    truth = GroundTruth(device=spec.id, fs=fs, time=time)
    truth.maneuvers = segment_intervals(segments, fs, time.shape[0])
    truth.activities = [
        {
            "kind": "calibration",
            "start": 0,
            "stop": time.shape[0],
            "start_s": 0.0,
            "stop_s": duration,
        }
    ]
    truth.focus = {"unit": unit, "sensor": sensor, "kind": kind}
    truth.parameters = {
        **values,
        "seed": seed,
        "randomize_calibration": randomize_calibration,
        "calibration_source": "random"
        if randomize_calibration
        else str(getattr(calibration, "id", calibration) or spec.calibration_set),
        "fs": fs,
    }
    calibrations = _calibrations(
        spec, randomize_calibration, calibration, seed, values["mag_field_gauss"]
    )
    return _assemble(
        spec, time, fs, motions, calibrations, values, seed, truth,
        active_mag=None, start_time=start_time, file_number=1, prefix="CAL",
    )  # fmt: skip

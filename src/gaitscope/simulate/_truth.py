"""Ground truth of a simulated recording, and its files (``.truth.npz`` + ``.truth.json``).

Arrays have one row per sample of the recording as GaitScope reads it (``time`` equals the
recording's ``time``). Angles are in degrees, positions in metres, sensor signals in the
sensor's display unit (g, deg/s, G, counts). Event and interval indices are 0-based sample
indices of the recording; ``stop`` indices are exclusive.

The ``.npz`` file (uncompressed, for speed) holds every array under a path-like key
(``angles/right_shank/pitch``): ``time``, ``pelvis_position``, ``heading`` and
``pelvis_yaw`` as float64, the others as float32 (a relative rounding of 6e-8, far below
any sensor's resolution; the in-memory truth is float64). The ``.json`` file holds
everything else, plus an ``arrays`` index naming each array's unit, shape and type, so
either file can be read without GaitScope.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from gaitscope._io import atomic_path, write_text_atomic
from gaitscope.exceptions import GaitScopeError
from gaitscope.simulate.body.jets import FloatArray

TRUTH_FORMAT = "gaitscope-simulation-truth/1"
#: Arrays stored in double precision (the rest are float32 on disk).
FLOAT64_ARRAYS = ("time", "pelvis_position", "heading", "pelvis_yaw")


@dataclass
class GroundTruth:
    """Everything the simulator knows about a recording it made.

    Attributes
    ----------
    device
        Device id.
    fs
        Nominal sampling rate (Hz).
    time
        (N,) sample times (s), equal to the read recording's ``time``.
    angles
        ``unit → {"yaw", "pitch", "roll"} → (N,)`` true ZYX Euler angles in degrees (body →
        NED). Yaw is continuous (unwrapped) while walking. Legs have no roll; single-angle
        outputs compare with ``pitch`` (legs, arms) and ``roll`` (arms, trunk).
    quaternions
        ``unit → (N, 4)`` true orientation quaternions, scalar first, body → NED (trunk and
        feet; sign-continuous).
    knee_flexion
        ``side → (N,)`` knee flexion (°) = thigh pitch − shank pitch.
    signals
        ``unit → sensor → (N, n_axes)`` true, noise-free sensor quantities in the sensor's
        display unit and the device's axis order: specific force (g), body rate (deg/s),
        magnetic field (G), pressure-cell counts.
    pressure_load
        ``unit → (N, 4)`` cell loads in body weights (``hallux, met1, met5, heel``).
    pelvis_position
        (N, 3) pelvis (mid-hip) position (NED, m).
    heading
        (N,) walking direction (°, NED yaw, unwrapped).
    pelvis_yaw
        (N,) pelvis yaw (°): the heading plus the pelvic rotation; the hip joints sit
        ``HIP_HALF_WIDTH_M`` either side of ``pelvis_position`` along the pelvis' Y axis.
    events
        ``side → event → [sample]``: ``initial_contact``, ``foot_flat``, ``heel_off``,
        ``toe_off``, where the gait envelope is at least 0.5.
    event_times
        The same events' exact times (s).
    strides
        ``side → [{start, stop, start_s, stop_s, duration_s, length_m, turning}]`` from one
        initial contact to the next of the same foot; ``length_m`` the horizontal distance
        between the two heel contact points; ``turning`` whether a turn overlaps it.
    activities
        ``[{kind, start, stop, start_s, stop_s}]`` with kinds ``calibration``, ``mount``,
        ``stand``, ``walk``, ``turn``.
    calibration
        ``unit → sensor → {model, axes, raw_unit, physical_unit, parameters}``: the parameters
        used to make the raw counts, in calibration-file layout (docs/conventions.md).
    gyro_drift
        ``unit → {"time_s": [...], "bias_dps": [[...], ...]}``: knots of the bias random walk
        added to each gyroscope (linear between knots; 0 at the start).
    mag_spikes
        ``[{unit, sample, axis, counts}]``: magnetometer spikes injected into the raw counts
        (for the multiplexed channel, ``sample`` is the stream position carrying that axis).
    mag_dropped
        ``unit → [sample]``: stream positions holding a 'no data' value the reader drops.
    saturation
        ``unit → sensor → {"count", "samples"}``: samples clipped by the sensor's range or the
        converter (first 1000 sample indices).
    maneuvers
        ``[{kind, label, start, stop, start_s, stop_s, moving, axis, angle_deg, up_body}]``:
        calibration intervals. ``static``: a rest whose ``up_body`` is the body-frame "up"
        direction (= the accelerometer reading in g); ``rotation``: a turn of ``angle_deg``
        about the body ``axis``; ``random``: rotations about random axes; ``move`` /
        ``mount``: transitions.
    file_edits
        What was done to the written file on purpose (dropped samples, repeated time stamps,
        dead IMUs).
    parameters
        The simulation parameters (validated values) and the seed.
    focus
        For calibration sessions: the ``unit``, ``sensor`` and ``kind`` the session is for.
    """

    device: str
    fs: float
    time: FloatArray
    angles: dict[str, dict[str, FloatArray]] = field(default_factory=dict)
    quaternions: dict[str, FloatArray] = field(default_factory=dict)
    knee_flexion: dict[str, FloatArray] = field(default_factory=dict)
    signals: dict[str, dict[str, FloatArray]] = field(default_factory=dict)
    pressure_load: dict[str, FloatArray] = field(default_factory=dict)
    pelvis_position: FloatArray | None = None
    heading: FloatArray | None = None
    pelvis_yaw: FloatArray | None = None
    events: dict[str, dict[str, list[int]]] = field(default_factory=dict)
    event_times: dict[str, dict[str, list[float]]] = field(default_factory=dict)
    strides: dict[str, list[dict[str, Any]]] = field(default_factory=dict)
    activities: list[dict[str, Any]] = field(default_factory=list)
    calibration: dict[str, dict[str, dict[str, Any]]] = field(default_factory=dict)
    gyro_drift: dict[str, dict[str, Any]] = field(default_factory=dict)
    mag_spikes: list[dict[str, Any]] = field(default_factory=list)
    mag_dropped: dict[str, list[int]] = field(default_factory=dict)
    saturation: dict[str, dict[str, dict[str, Any]]] = field(default_factory=dict)
    maneuvers: list[dict[str, Any]] = field(default_factory=list)
    file_edits: dict[str, Any] = field(default_factory=dict)
    parameters: dict[str, Any] = field(default_factory=dict)
    focus: dict[str, str] | None = None

    @property
    def n_samples(self) -> int:
        """Number of samples N."""
        return int(self.time.shape[0])

    def unplaced_stops(self) -> str | None:
        """``2 of 2 pauses (10 s) were not placed: no straight of the walkway is long enough
        (lengthen walkway_m, or shorten pause_s)``, or None when every pause and
        freeze asked for (``parameters``) is in ``activities``."""
        missing = []
        for kind, plural in (("pause", "pauses"), ("freeze", "freezes")):
            asked = int(self.parameters.get(plural, 0) or 0)
            placed = sum(a["kind"] == kind for a in self.activities)
            if placed < asked:
                length = float(self.parameters.get(f"{kind}_s", 0.0))
                missing.append((f"{asked - placed} of {asked} {plural} ({length:g} s)", kind))
        if not missing:
            return None
        what = " and ".join(m for m, _ in missing)
        verb = "was" if what.startswith("1 of") and len(missing) == 1 else "were"
        shorten = " or ".join(f"{kind}_s" for _, kind in missing)
        return (f"{what} {verb} not placed: no straight of the walkway is long enough "
                f"(lengthen walkway_m, or shorten {shorten})")  # fmt: skip

    def __repr__(self) -> str:
        strides = sum(len(s) for s in self.strides.values())
        return (
            f"GroundTruth(device={self.device!r}, fs={self.fs:g} Hz, n_samples={self.n_samples}, "
            f"units={list(self.angles)}, strides={strides}, maneuvers={len(self.maneuvers)})"
        )

    # -- arrays ----------------------------------------------------------------------------
    def arrays(self) -> dict[str, tuple[FloatArray, str]]:
        """Every array by its file key, with its unit."""
        out: dict[str, tuple[FloatArray, str]] = {"time": (self.time, "s")}
        for unit, angles in self.angles.items():
            for name, values in angles.items():
                out[f"angles/{unit}/{name}"] = (values, "deg")
        for unit, q in self.quaternions.items():
            out[f"quaternions/{unit}"] = (q, "1 (w, x, y, z), body->NED")
        for side, values in self.knee_flexion.items():
            out[f"knee_flexion/{side}"] = (values, "deg")
        for unit, sensors in self.signals.items():
            for sensor, values in sensors.items():
                out[f"signals/{unit}/{sensor}"] = (values, _SIGNAL_UNITS.get(sensor, ""))
        for unit, values in self.pressure_load.items():
            out[f"pressure_load/{unit}"] = (values, "body weight")
        if self.pelvis_position is not None:
            out["pelvis_position"] = (self.pelvis_position, "m (NED)")
        if self.heading is not None:
            out["heading"] = (self.heading, "deg")
        if self.pelvis_yaw is not None:
            out["pelvis_yaw"] = (self.pelvis_yaw, "deg")
        return out

    def _metadata(self) -> dict[str, Any]:
        return {
            "format": TRUTH_FORMAT,
            "device": self.device,
            "fs": self.fs,
            "n_samples": self.n_samples,
            "events": self.events,
            "event_times": self.event_times,
            "strides": self.strides,
            "activities": self.activities,
            "calibration": self.calibration,
            "gyro_drift": self.gyro_drift,
            "mag_spikes": self.mag_spikes,
            "mag_dropped": self.mag_dropped,
            "saturation": self.saturation,
            "maneuvers": self.maneuvers,
            "file_edits": self.file_edits,
            "parameters": self.parameters,
            "focus": self.focus,
        }

    # -- files -----------------------------------------------------------------------------
    def save(self, stem: str | Path, *, overwrite: bool = True) -> tuple[Path, Path]:
        """Write ``<stem>.truth.npz`` and ``<stem>.truth.json``; return both paths."""
        stem = Path(stem)
        npz_path = stem.with_name(stem.name + ".truth.npz")
        json_path = stem.with_name(stem.name + ".truth.json")
        arrays = self.arrays()
        payload: dict[str, Any] = {
            k: np.asarray(v, dtype=np.float64 if k in FLOAT64_ARRAYS else np.float32)
            for k, (v, _) in arrays.items()
        }
        with atomic_path(npz_path, overwrite=overwrite) as tmp, open(tmp, "wb") as f:
            np.savez(f, **payload)
        meta = self._metadata()
        meta["arrays"] = {
            k: {"unit": u, "shape": list(v.shape), "dtype": str(payload[k].dtype)}
            for k, (v, u) in arrays.items()
        }
        write_text_atomic(
            json_path, json.dumps(meta, indent=1, default=_json_default) + "\n", overwrite=overwrite
        )
        return npz_path, json_path

    @classmethod
    def load(cls, path: str | Path) -> GroundTruth:
        """Read the truth written by :meth:`save` (give either file, or the recording)."""
        path = Path(path)
        name = path.name
        for suffix in (".truth.npz", ".truth.json"):
            if name.endswith(suffix):
                name = name[: -len(suffix)]
                break
        else:
            name = path.stem
        stem = path.with_name(name)
        npz_path = stem.with_name(name + ".truth.npz")
        json_path = stem.with_name(name + ".truth.json")
        for p in (npz_path, json_path):
            if not p.is_file():
                raise GaitScopeError(f"{p}: truth file not found (expected beside the recording)")
        meta = json.loads(json_path.read_text(encoding="utf-8"))
        if meta.get("format") != TRUTH_FORMAT:
            raise GaitScopeError(f"{json_path}: not a GaitScope simulation truth ({TRUTH_FORMAT})")
        truth = cls(device=meta["device"], fs=float(meta["fs"]), time=np.zeros(0))
        with np.load(npz_path) as z:
            for key in z.files:
                _place(truth, key, np.asarray(z[key], dtype=np.float64))
        for key in (
            "events", "event_times", "strides", "activities", "calibration", "gyro_drift",
            "mag_spikes", "mag_dropped", "saturation", "maneuvers", "file_edits", "parameters",
            "focus",
        ):  # fmt: skip
            setattr(
                truth,
                key,
                meta.get(key) if key == "focus" else meta.get(key) or type(getattr(truth, key))(),
            )
        return truth


_SIGNAL_UNITS = {"acc": "g", "gyr": "deg/s", "mag": "G", "pressure": "counts"}


def _place(truth: GroundTruth, key: str, value: FloatArray) -> None:
    parts = key.split("/")
    if parts[0] == "time":
        truth.time = value
    elif parts[0] == "angles":
        truth.angles.setdefault(parts[1], {})[parts[2]] = value
    elif parts[0] == "quaternions":
        truth.quaternions[parts[1]] = value
    elif parts[0] == "knee_flexion":
        truth.knee_flexion[parts[1]] = value
    elif parts[0] == "signals":
        truth.signals.setdefault(parts[1], {})[parts[2]] = value
    elif parts[0] == "pressure_load":
        truth.pressure_load[parts[1]] = value
    elif parts[0] == "pelvis_position":
        truth.pelvis_position = value
    elif parts[0] == "heading":
        truth.heading = value
    elif parts[0] == "pelvis_yaw":
        truth.pelvis_yaw = value


def _json_default(obj: Any) -> Any:
    if isinstance(obj, np.integer):
        return int(obj)
    if isinstance(obj, np.floating):
        return float(obj)
    if isinstance(obj, np.ndarray):
        return obj.tolist()
    raise TypeError(f"not JSON serialisable: {type(obj).__name__}")

"""Calibration recordings for the calibration screens: device files and public sessions.

The calibration screens calibrate from any recording the readers know (GaitWatch, ECnsole,
Wagyromag, CSV devices) and from three public calibration-session formats that are not files
of a GaitScope device (``$GAITSCOPE_DATA/calibration``; formats in the data README):

- **sunsided** sensor-fusion set 1 (MPU6050 + HMC5883L): ``mpu6050_accelerometer.mat`` (g),
  ``mpu6050_gyroscope.mat`` (°/s), ``hmc5883l_compass.mat`` (gauss); MATLAB v7.3 buffers of
  shape (4, N) — time (s), x, y, z — whose unused trailing columns are zeros. Its README says
  the MPU6050's X axis is flipped: the description gives accelerometer and gyroscope X the
  sign −1 (as the library's validation does).
- **Android** sensor logs (tyrex benchmarks, Nexus 5): ``accelerometer.txt`` (m/s²),
  ``gyroscope.txt`` (rad/s), ``magnetometer.txt`` (µT); time (s) then x y z (further columns,
  Android's own bias estimate, are ignored); the date comes from ``record.properties`` beside.
- **imucal**'s ``annotated_session.csv``: ``part, samples, acc_x..z, gyr_x..z`` in raw counts at
  204.8 Hz, rows grouped by section (sorted here by ``samples``).

Each becomes a :class:`~gaitscope.recording.Recording` of a small device description built here
(one unit, ``imu``), so the fits, the saved calibration files and their raw units work exactly as
for device recordings. One file is one sensor, except imucal's (accelerometer and gyroscope).
"""

from __future__ import annotations

import csv
import datetime as dt
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from gaitscope.devices import DeviceSpec
from gaitscope.exceptions import CalibrationError, ReadError
from gaitscope.readers import sha256_file
from gaitscope.recording import Metadata, Recording, SensorArray
from gaitscope.server._loading import read_recording
from gaitscope.server._state import AppState

#: The unit id of every calibration-session device.
SESSION_UNIT = "imu"
#: Sampling rate of imucal's example sessions (imucal's documentation).
IMUCAL_FS_HZ = 204.8
#: sunsided file name → (sensor, raw unit).
SUNSIDED_FILES = {
    "mpu6050_accelerometer.mat": ("acc", "g"),
    "mpu6050_gyroscope.mat": ("gyr", "deg/s"),
    "hmc5883l_compass.mat": ("mag", "G"),
}
#: Android sensor-log file name → (sensor, raw unit).
ANDROID_FILES = {
    "accelerometer.txt": ("acc", "m/s^2"),
    "gyroscope.txt": ("gyr", "rad/s"),
    "magnetometer.txt": ("mag", "uT"),
}
IMUCAL_COLUMNS = ("part", "samples", "acc_x", "acc_y", "acc_z", "gyr_x", "gyr_y", "gyr_z")

_CALIBRATION = {"acc": "ellipsoid", "gyr": "gyro_bias_scale", "mag": "ellipsoid"}
_UNIT = {"acc": "g", "gyr": "deg/s", "mag": "G"}


def _session_device(
    device_id: str,
    name: str,
    description: str,
    raw_units: dict[str, str],
    signs: dict[str, dict[str, int]] | None = None,
) -> DeviceSpec:
    sensors: dict[str, Any] = {}
    for sensor, raw_unit in raw_units.items():
        sign = (signs or {}).get(sensor, {})
        sensors[sensor] = {
            "axes": {a: {"channel": a, "sign": sign.get(a, 1)} for a in ("x", "y", "z")},
            "raw_unit": raw_unit,
            "unit": _UNIT[sensor],
            "calibration": _CALIBRATION[sensor],
            "optional": True,
        }
    return DeviceSpec.model_validate(
        {
            "id": device_id,
            "name": name,
            "title": "GaitScope",
            "description": description,
            "format": {"kind": "csv"},
            "units": [
                {
                    "id": SESSION_UNIT,
                    "label": "IMU",
                    "side": "center",
                    "segment": "body",
                    "body": {"x": 0.5, "y": 0.4, "width": 0.12, "height": 0.12},
                    "sensors": sensors,
                }
            ],
        }
    )


SUNSIDED_DEVICE = _session_device(
    "sunsided-mpu6050-hmc5883l",
    "MPU6050 + HMC5883L (sunsided sensor-fusion set 1)",
    "Breakout board with an InvenSense MPU6050 (accelerometer in g, gyroscope in deg/s; X axis "
    "flipped) and a Honeywell HMC5883L magnetometer (gauss), logged as MATLAB buffers.",
    {"acc": "g", "gyr": "deg/s", "mag": "G"},
    {"acc": {"x": -1}, "gyr": {"x": -1}},
)
ANDROID_DEVICE = _session_device(
    "android-phone",
    "Android phone (uncalibrated sensor log)",
    "A phone's raw accelerometer (m/s^2), gyroscope (rad/s) and magnetometer (uT), one text "
    "file per sensor: time in seconds, then x y z.",
    {"acc": "m/s^2", "gyr": "rad/s", "mag": "uT"},
)
IMUCAL_DEVICE = _session_device(
    "imucal-example",
    "imucal example IMU (Ferraris session)",
    "The IMU of imucal's annotated Ferraris session: accelerometer and gyroscope in raw counts "
    "at 204.8 Hz.",
    {"acc": "counts", "gyr": "counts"},
)
SESSION_DEVICES = (SUNSIDED_DEVICE, ANDROID_DEVICE, IMUCAL_DEVICE)


def _metadata(path: Path, fmt: str) -> Metadata:
    return Metadata(source=path, sha256=sha256_file(path), format=fmt)


def _mean_rate(time: NDArray[np.float64]) -> float:
    """Mean sampling rate (bursty loggers: the median step would overstate it)."""
    return float((time.shape[0] - 1) / (time[-1] - time[0]))


def _check_time(path: Path, time: NDArray[np.float64]) -> NDArray[np.float64]:
    if time.shape[0] < 3:
        raise ReadError(path, f"only {time.shape[0]} samples; a calibration needs more")
    bad = np.flatnonzero(np.diff(time) <= 0)
    if bad.size:
        raise ReadError(
            path,
            f"time stamps do not increase at sample {int(bad[0]) + 1} "
            f"({time[bad[0]]:.6f} s then {time[bad[0] + 1]:.6f} s); expected increasing times",
        )
    return time - time[0]


def _recording(
    path: Path,
    device: DeviceSpec,
    fmt: str,
    time: NDArray[np.float64],
    arrays: dict[str, NDArray[np.float64]],
    start_time: dt.datetime | None = None,
) -> Recording:
    time = _check_time(path, time)
    sensors = {}
    for sensor, values in arrays.items():
        raw_unit = device.unit(SESSION_UNIT).sensors[sensor].raw_unit  # type: ignore[index]
        sensors[(SESSION_UNIT, sensor)] = SensorArray(
            SESSION_UNIT, sensor, ("x", "y", "z"), np.ascontiguousarray(values), raw_unit
        )
    return Recording(
        device, time, sensors, _metadata(path, fmt), _mean_rate(time), start_time=start_time
    )


def read_sunsided(path: Path) -> Recording:
    """One sensor of a sunsided set-1 session (MATLAB v7.3 buffer: time, x, y, z)."""
    from gaitscope.calibration import load_mat_arrays

    sensor, _ = SUNSIDED_FILES[path.name]
    try:
        arrays = load_mat_arrays(path)
    except CalibrationError as exc:
        raise ReadError(path, str(exc)) from None
    buffers = [a for a in arrays.values() if a.ndim == 2 and 4 in a.shape]
    if len(buffers) != 1:
        raise ReadError(path, "expected one numeric buffer of shape (4, N): time, x, y, z")
    m = buffers[0].T if buffers[0].shape[1] == 4 and buffers[0].shape[0] != 4 else buffers[0]
    used = ~((m[0] == 0) & np.all(m[1:] == 0, axis=0))  # preallocated, unused columns
    m = m[:, used]
    return _recording(path, SUNSIDED_DEVICE, "sunsided-mat", m[0], {sensor: m[1:].T})


def _android_start(folder: Path) -> dt.datetime | None:
    try:
        text = (folder / "record.properties").read_text(encoding="utf-8", errors="replace")
    except OSError:
        return None
    for line in text.splitlines():
        key, _, value = line.partition("=")
        if key.strip() == "StartTime" and value.split():
            try:
                stamp = float(value.split()[0])
            except ValueError:
                return None
            return dt.datetime.fromtimestamp(stamp, tz=dt.UTC)
    return None


def read_android(path: Path) -> Recording:
    """One sensor of an Android sensor log (time in s, then x y z; extra columns ignored)."""
    sensor, _ = ANDROID_FILES[path.name]
    try:
        table = np.loadtxt(path, ndmin=2)
    except ValueError as exc:
        raise ReadError(path, f"expected whitespace-separated numbers ({exc})") from None
    if table.shape[1] < 4:
        raise ReadError(path, f"{table.shape[1]} columns; expected time, x, y, z")
    return _recording(
        path,
        ANDROID_DEVICE,
        "android-txt",
        table[:, 0],
        {sensor: table[:, 1:4]},
        _android_start(path.parent),
    )


def read_imucal(path: Path) -> Recording:
    """imucal's annotated Ferraris session: raw counts at 204.8 Hz, sorted by sample number."""
    with open(path, newline="", encoding="utf-8") as f:
        rows = list(csv.reader(f))
    header = [c.strip() for c in rows[0]]
    try:
        values = np.array([[float(c) for c in row[1:]] for row in rows[1:] if row], dtype=float)
    except ValueError as exc:
        raise ReadError(path, f"expected numbers after the 'part' column ({exc})") from None
    values = values[np.argsort(values[:, 0], kind="stable")]
    cols = {name: i - 1 for i, name in enumerate(header) if i > 0}
    time = values[:, cols["samples"]] / IMUCAL_FS_HZ
    arrays = {s: values[:, [cols[f"{s}_{a}"] for a in ("x", "y", "z")]] for s in ("acc", "gyr")}
    return _recording(path, IMUCAL_DEVICE, "imucal-csv", time, arrays)


def _is_hdf5(path: Path) -> bool:
    with open(path, "rb") as f:
        head = f.read(528)
    return head[512:520] == b"\x89HDF\r\n\x1a\n" or head[:8] == b"\x89HDF\r\n\x1a\n"


def _numeric_columns(path: Path) -> int:
    """Number of whitespace-separated numbers on the first line (0 if it is not all numbers)."""
    with open(path, encoding="utf-8", errors="replace") as f:
        cells = f.readline().split()
    try:
        [float(c) for c in cells]
    except ValueError:
        return 0
    return len(cells)


def _imucal_header(path: Path) -> bool:
    with open(path, encoding="utf-8", errors="replace") as f:
        first = f.readline()
    return tuple(c.strip() for c in first.split(",")) == IMUCAL_COLUMNS


def session_reader(path: Path) -> Callable[[Path], Recording] | None:
    """The reader for ``path`` when it is one of the public calibration-session formats."""
    name = path.name
    if name in SUNSIDED_FILES and _is_hdf5(path):
        return read_sunsided
    if name in ANDROID_FILES and _numeric_columns(path) >= 4:
        return read_android
    if path.suffix.lower() == ".csv" and _imucal_header(path):
        return read_imucal
    return None


_SESSION_READERS: dict[str, Callable[[Path], Recording]] = {
    SUNSIDED_DEVICE.id: read_sunsided,
    ANDROID_DEVICE.id: read_android,
    IMUCAL_DEVICE.id: read_imucal,
}


_SESSION_FILES: dict[str, dict[str, tuple[str, str]]] = {
    SUNSIDED_DEVICE.id: SUNSIDED_FILES,
    ANDROID_DEVICE.id: ANDROID_FILES,
}


def read_calibration_recording(state: AppState, path: Path, device: str | None) -> Recording:
    """A calibration recording: a public calibration session, or any file of a known device.

    Parameters
    ----------
    state
        The server's state (its devices).
    path
        The file.
    device
        A device id (a known device, or one of the calibration-session devices); detected from
        the file when None.

    Raises
    ------
    ReadError, DeviceError
        Naming the file and what was expected.
    """
    if device is not None and device in _SESSION_READERS:
        names = _SESSION_FILES.get(device)
        if names is not None and path.name not in names:
            raise ReadError(path, f"a {device} file is named one of {', '.join(names)}")
        if device == IMUCAL_DEVICE.id and not _imucal_header(path):
            raise ReadError(path, f"expected the header {','.join(IMUCAL_COLUMNS)}")
        return _SESSION_READERS[device](path)
    found = session_reader(path) if device is None else None
    if found is not None:
        return found(path)
    return read_recording(state, path, device)

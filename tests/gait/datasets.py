"""Public gait datasets for the validation benchmarks: recordings and their references.

Recordings are read through their YAML device descriptions (``benchmarks/devices/``), exactly
as a user would read them: no per-dataset reader code. The reference loaders
(:func:`uniss_passes`) stay here: references are not recordings.
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import NDArray

import gaitscope
from gaitscope.calibration import calibrate_recording
from gaitscope.constants import STANDARD_GRAVITY
from gaitscope.gait import GaitUnit
from gaitscope.recording import Recording

if TYPE_CHECKING:
    from gaitscope.validation import BroadTrial

ROOT = Path(__file__).resolve().parents[2]
UNISS_ELDERLY = ("S001", "S002", "S003", "S004")
UNISS_STROKE = ("S022", "S023", "S024")
UNISS_SUBJECTS = UNISS_ELDERLY + UNISS_STROKE


def data_root() -> Path:
    """``$GAITSCOPE_DATA`` or ``../shared/data`` beside the repository."""
    return Path(os.environ.get("GAITSCOPE_DATA", ROOT.parent / "shared" / "data"))


def uniss_dir() -> Path:
    """The UNISS-UNIGE folder of the shared data."""
    return data_root() / "gait" / "uniss_unige"


def uniss_group(subject: str) -> str:
    """``elderly`` or ``stroke``."""
    return "elderly" if subject in UNISS_ELDERLY else "stroke"


#: The UNISS-UNIGE export's description: struct paths, rate ``MIMU.Fs``, body axes.
UNISS_DEVICE_FILE = ROOT / "benchmarks" / "devices" / "uniss-unige-opal.yaml"


def uniss_recording(subject: str) -> Recording:
    """``<subject>-dataMIMU.mat`` read through :data:`UNISS_DEVICE_FILE`."""
    return gaitscope.read(uniss_dir() / f"{subject}-dataMIMU.mat", UNISS_DEVICE_FILE)


def broad_unit(trial: BroadTrial) -> GaitUnit:
    """A BROAD trial's IMU as a gait unit ``imu`` at the centre of the trunk: its gyroscope
    in deg/s and its accelerometer in g (BROAD's rad/s and m/s²), the trial's axes kept."""
    t = np.arange(trial.n_samples) / trial.fs
    gyr, acc = np.rad2deg(np.asarray(trial.gyr)), np.asarray(trial.acc) / STANDARD_GRAVITY
    return GaitUnit("imu", "IMU", "center", "trunk", trial.fs, t,
                    acc={a: acc[:, k] for k, a in enumerate("xyz")},
                    gyr={a: gyr[:, k] for k, a in enumerate("xyz")})  # fmt: skip


def body_signal(rec: Recording, unit: str, sensor: str) -> NDArray[np.float64]:
    """``unit``'s ``sensor`` in body axes (X forward, Y right, Z down) and physical units (the
    description's signs applied; raw values stay as stored in the file)."""
    return np.asarray(calibrate_recording(rec).signal(unit, sensor).values, dtype=np.float64)


@dataclass(frozen=True)
class WalkwayPass:
    """One GAITRite pass: initial contacts (s, IMU clock; feet alternate, unlabelled) and the
    strides between contacts k and k + 2 (length m, velocity m/s, duration s)."""

    subject: str
    index: int
    start_s: float
    end_s: float
    contacts: NDArray[np.float64]
    stride_length: NDArray[np.float64]
    stride_velocity: NDArray[np.float64]
    stride_duration: NDArray[np.float64]


def uniss_passes(subject: str) -> list[WalkwayPass]:
    """The GAITRite passes of one subject (``GaitRite-Elderly.mat`` / ``GaitRite-Stroke.mat``)."""
    import scipy.io

    number = int(subject[1:])
    name, first = ("GaitRite-Elderly.mat", 1) if number <= 10 else ("GaitRite-Stroke.mat", 21)
    ref = scipy.io.loadmat(uniss_dir() / name, squeeze_me=True, struct_as_record=False)
    entry = ref["GaitRite"][number - first]

    def per_pass(field: str) -> list[NDArray[np.float64]]:
        values = np.atleast_1d(getattr(entry, field))
        if values.dtype == object:
            return [np.atleast_1d(np.asarray(v, dtype=np.float64)) for v in values]
        return [values.astype(np.float64)]

    starts, ends = per_pass("Start"), per_pass("End")
    if len(starts) == 1 and starts[0].shape[0] > 1:  # several passes stored as plain vectors
        starts, ends = [np.array([s]) for s in starts[0]], [np.array([e]) for e in ends[0]]
    ic, length = per_pass("Initial_Contact"), per_pass("Stride_Length")
    velocity, duration = per_pass("Stride_Velocity"), per_pass("Stride_Duration")
    return [
        WalkwayPass(subject, k, float(starts[k][0]), float(ends[k][0]), ic[k], length[k],
                    velocity[k], duration[k])
        for k in range(len(starts))
    ]  # fmt: skip

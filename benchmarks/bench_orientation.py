"""Orientation speed: GaitScope's algorithms against vqf, imufusion and ahrs in one run.

All 3-D filters run on the same 1,000,000-sample 9-axis recording (a synthetic, smoothly
random motion at 200 Hz with noise and gyroscope bias, seed 0); the pure-Python loops of
imufusion and ahrs run on a slice and are reported per sample. Every timing is the best of
several warm runs (numba kernels compiled or loaded from the cache first). Targets (issue 4):
``kf`` ≥ 20 M samples/s; ``ekf`` and ``madgwick`` at least as fast as ``VQF.updateBatch``;
every default algorithm of the seven GaitWatch units on a 1-hour 200 Hz recording (720,000
samples) under 1 s.

    .venv/bin/python benchmarks/bench_orientation.py
"""

from __future__ import annotations

import time
from collections.abc import Callable
from typing import Any

import imufusion
import numpy as np
from ahrs.filters import EKF as AhrsEKF  # noqa: N811
from ahrs.filters import Madgwick as AhrsMadgwick
from vqf import VQF, offlineVQF

from gaitscope.devices import load_device
from gaitscope.orientation import (
    SegmentSignals,
    apply,
    estimate,
    estimate_angle,
    euler_to_quat,
    list_algorithms,
    quat_conjugate,
    quat_multiply,
    quat_rotate,
)

N = 1_000_000
FS = 200.0
GAITWATCH_N = 720_000
SLICE_FUSION = 100_000
SLICE_AHRS = 10_000
G = 9.81
FIELD = 48.0 * np.array([np.cos(np.radians(64.0)), 0.0, np.sin(np.radians(64.0))])


def motion(n: int, seed: int = 0) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Gyroscope (rad/s), accelerometer (m/s²) and magnetometer (µT) of a random motion.

    ZYX Euler angles are sums of sinusoids with random frequencies (0.05–1.5 Hz) and phases;
    the gyroscope is the exact rotation between consecutive samples.
    """
    rng = np.random.default_rng(seed)
    t = np.arange(n) / FS
    angles = []
    for amplitude in (60.0, 30.0, 40.0):  # yaw, pitch, roll amplitudes in degrees
        freqs = rng.uniform(0.05, 1.5, 4)
        phases = rng.uniform(0.0, 2 * np.pi, 4)
        angles.append(
            np.radians(amplitude / 2)
            * np.sin(2 * np.pi * freqs[:, None] * t + phases[:, None]).sum(0)
        )
    quat = euler_to_quat(*angles)
    rel = quat_multiply(quat_conjugate(quat[:-1]), quat[1:])
    half = np.arctan2(np.linalg.norm(rel[:, 1:], axis=1), rel[:, 0])
    axis = rel[:, 1:] / np.maximum(np.sin(half), 1e-15)[:, None]
    rate = np.vstack([np.zeros((1, 3)), axis * (2 * half * FS)[:, None]])
    conj = quat_conjugate(quat)
    acc = quat_rotate(conj, np.array([0.0, 0.0, -G])) + 0.05 * rng.standard_normal((n, 3))
    mag = quat_rotate(conj, FIELD) + 0.3 * rng.standard_normal((n, 3))
    gyr = rate + np.radians([0.2, -0.1, 0.15]) + 0.005 * rng.standard_normal((n, 3))
    return gyr, acc, mag


def best_of(fn: Callable[[], Any], repeat: int = 3) -> float:
    """Best wall time of ``repeat`` runs after one warm-up run, in seconds."""
    fn()
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return min(times)


def imufusion_loop(gyr: np.ndarray, acc: np.ndarray, mag: np.ndarray) -> None:
    settings = imufusion.AhrsSettings()
    settings.convention = imufusion.CONVENTION_NED  # ignored when passed to the constructor
    settings.sample_rate = FS
    ahrs = imufusion.Ahrs()
    ahrs.set_settings(settings)
    ahrs.set_sample_period(1.0 / FS)
    gyr_dps = np.degrees(gyr)
    acc_g = acc / G
    for i in range(gyr.shape[0]):
        ahrs.update(gyr_dps[i], acc_g[i], mag[i])
        ahrs.get_quaternion()


def gaitwatch_hour(gyr: np.ndarray, acc: np.ndarray, mag: np.ndarray) -> tuple[float, int]:
    """Every default algorithm of the seven GaitWatch units on 720,000 samples: (s, runs).

    The units are rebuilt in every run (their derived angles are cached per unit), so the time
    includes building them from the calibrated arrays.
    """
    n = GAITWATCH_N
    a, w, m = acc[:n] / G, np.degrees(gyr[:n]), mag[:n] / 100.0
    device = load_device("gaitwatch")

    def build() -> dict[str, SegmentSignals]:
        units: dict[str, SegmentSignals] = {}
        for unit in device.units:
            if unit.segment in ("shank", "thigh"):
                units[unit.id] = SegmentSignals(
                    fs=FS, segment=unit.segment, unit=unit.id,
                    acc={"x": a[:, 0], "z": a[:, 2]}, gyr={"y": w[:, 1]},
                )  # fmt: skip
            elif unit.segment == "arm":
                units[unit.id] = SegmentSignals(
                    fs=FS, segment="arm", unit=unit.id, gyr={"x": w[:, 0], "y": w[:, 1]}
                )
            else:
                units[unit.id] = SegmentSignals.from_arrays(
                    FS, unit.segment, acc=a, gyr=w, mag=m, unit=unit.id
                )
        return units

    runs = sum(len(device.orientation_algorithms(u.id)) for u in device.units)

    def run_all() -> None:
        for uid, signals in build().items():
            for name in device.orientation_algorithms(uid):
                apply(name, signals)

    return best_of(run_all), runs


def row(label: str, samples: int, seconds: float, reference: float | None) -> str:
    rate = samples / seconds
    ratio = f"{rate / reference:6.2f}" if reference else "     -"
    return f"| {label:<34} | {samples:>9,} | {rate / 1e6:9.2f} | {ratio} |"


def main() -> None:
    print(f"generating {N:,} samples of 9-axis data ...", flush=True)
    gyr, acc, mag = motion(N)
    gyr, acc, mag = (np.ascontiguousarray(x) for x in (gyr, acc, mag))

    vqf_s = best_of(lambda: VQF(1.0 / FS).updateBatch(gyr, acc, mag))
    vqf_rate = N / vqf_s
    lines = [
        "| algorithm | samples | M samples/s | × VQF.updateBatch |",
        "|---|---:|---:|---:|",
        row("vqf: VQF.updateBatch", N, vqf_s, vqf_rate),
        row(
            "vqf: offlineVQF", N, best_of(lambda: offlineVQF(gyr, acc, mag, 1.0 / FS), 2), vqf_rate
        ),
    ]
    for info in list_algorithms(kind="orientation"):
        if info.source != "gaitscope":
            continue
        seconds = best_of(lambda n=info.name: estimate(n, fs=FS, gyr=gyr, acc=acc, mag=mag))
        lines.append(row(f"gaitscope {info.name}", N, seconds, vqf_rate))
    rate_dps = np.degrees(gyr[:, 1])
    pitch = np.degrees(np.arctan2(-acc[:, 0], np.hypot(acc[:, 1], acc[:, 2])))
    for name in ("kf", "gyro", "int"):
        seconds = best_of(lambda n=name: estimate_angle(n, fs=FS, rate=rate_dps, angle=pitch))
        lines.append(row(f"gaitscope {name} (single angle)", N, seconds, vqf_rate))
    comps = {"x": acc[:, 0] / G, "z": acc[:, 2] / G}
    seconds = best_of(lambda: estimate_angle("gated_kf", fs=FS, rate=rate_dps, acc=comps))
    lines.append(row("gaitscope gated_kf (single angle)", N, seconds, vqf_rate))
    k = SLICE_FUSION
    seconds = best_of(lambda: imufusion_loop(gyr[:k], acc[:k], mag[:k]), 2)
    lines.append(row("imufusion: Ahrs.update loop", k, seconds, vqf_rate))
    k = SLICE_AHRS
    seconds = best_of(lambda: AhrsMadgwick(gyr=gyr[:k], acc=-acc[:k], mag=mag[:k], frequency=FS), 1)
    lines.append(row("ahrs: Madgwick", k, seconds, vqf_rate))
    seconds = best_of(
        lambda: AhrsEKF(gyr=gyr[:k], acc=-acc[:k], mag=mag[:k] / 100.0, frequency=FS, frame="NED"),
        1,
    )
    lines.append(row("ahrs: EKF", k, seconds, vqf_rate))
    print("\n".join(lines))

    hour_s, runs = gaitwatch_hour(gyr, acc, mag)
    print(
        f"\nGaitWatch 1 hour at 200 Hz ({GAITWATCH_N:,} samples): {runs} default unit-level "
        f"runs on the 7 units in {hour_s:.3f} s "
        f"(target < 1 s: {'met' if hour_s < 1 else 'NOT met'})"
    )


if __name__ == "__main__":
    main()

"""`gaitscope process` on a simulated 1-hour 200 Hz GaitWatch recording (issue 5 targets).

* end to end, process start included, all units, default algorithms, written to Parquet:
  target under 3 s wall;
* the ``process()`` call itself, warm: target under 1 s;
* rendering a 3×3 figure of 1-hour signals to PNG (min–max decimation): "about a second".

    .venv/bin/python benchmarks/bench_process.py

The recording is simulated once and kept in ``.benchmarks/`` (gitignored).
"""

from __future__ import annotations

import statistics
import subprocess
import sys
import time
from pathlib import Path

import gaitscope
from gaitscope.exports import render_layout
from gaitscope.layout import Layout
from gaitscope.pipeline import ResultCache, process
from gaitscope.simulate import simulate

ROOT = Path(__file__).resolve().parents[1]
CACHE = ROOT / ".benchmarks"
RECORDING = CACHE / "GaitWatch_1h.sd"


def recording() -> Path:
    """The 1-hour card image, simulated on first use."""
    if not RECORDING.exists():
        print("simulating a 1-hour 200 Hz GaitWatch recording (once)...", flush=True)
        simulate("gaitwatch", 3600.0, seed=11).write(RECORDING, format="sd")
    return RECORDING


def main() -> None:
    path = recording()
    rec = gaitscope.read(path)
    process(rec, cache=ResultCache())  # warm: numba kernels loaded
    warm = []
    for _ in range(5):
        t0 = time.perf_counter()
        process(rec, cache=ResultCache())
        warm.append(time.perf_counter() - t0)
    out = CACHE / "hour.parquet"
    cmd = [
        str(Path(sys.executable).parent / "gaitscope"),
        "process",
        str(path),
        "--out",
        str(out),
        "--force",
    ]
    subprocess.run(cmd, check=True, capture_output=True)  # warm the OS file cache
    wall = []
    for _ in range(7):  # this VM's first touches of fresh memory vary by ±0.5 s: take 7
        t0 = time.perf_counter()
        subprocess.run(cmd, check=True, capture_output=True)
        wall.append(time.perf_counter() - t0)
    result = process(rec)
    ids = [
        f"{u}/pitch/kf" for u in ("right_shank", "right_thigh", "left_shank", "left_thigh")
    ] + ["right_knee/flexion/kf", "left_knee/flexion/kf", "trunk/yaw/ekf", "trunk/pitch/ekf",
         "right_arm/pitch/hpf"]  # fmt: skip
    layout = Layout.parse({"figures": [{"rows": 3, "cols": 3, "cells": [[i] for i in ids]}]})

    def lookup(sid: str):  # type: ignore[no-untyped-def]
        s = result.signal(sid)
        return s.time, s.values, s.name, s.unit

    render_layout(layout, lookup, CACHE / "fig.png", "png")  # warm matplotlib
    figure = []
    for _ in range(3):
        t0 = time.perf_counter()
        render_layout(layout, lookup, CACHE / "fig.png", "png")
        figure.append(time.perf_counter() - t0)
    n = rec.n_samples
    print(f"1-hour GaitWatch recording: {n} samples x 7 units, default algorithms")
    print(
        f"  process() warm: median {statistics.median(warm):.3f} s, best {min(warm):.3f} s "
        f"(target < 1 s)"
    )
    print(
        f"  gaitscope process -> Parquet, wall: median {statistics.median(wall):.3f} s, "
        f"best {min(wall):.3f} s, worst {max(wall):.3f} s (target < 3 s)"
    )
    print(
        f"  3x3 figure of 1-hour signals to PNG (A4, 150 dpi): median "
        f"{statistics.median(figure):.3f} s (target about 1 s)"
    )


if __name__ == "__main__":
    main()

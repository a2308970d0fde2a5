"""Trunk turns with the lower back's accelerometer left out vs with it (UNISS-UNIGE).

``GAITSCOPE_DATA=../shared/data .venv/bin/python benchmarks/gait_trunk_turns_gyro.py``.

Each of the 7 recordings is read twice with the shipped device description: as it is, and
with only the lower back's accelerometer declared m/s^2 (its data are g), so the reader flags
it ``wrong_unit`` and the gait analysis leaves it out; the trunk's turns then come from its
gyroscope about its own vertical (:mod:`gaitscope.gait.turns.gyro_vertical`). Printed per
recording: the turns found each way, the turns matched (overlapping, same direction), the
largest relative angle difference and start/duration differences of the matched ones, the
angle between the gyroscope's axis and the accelerometer's mean vertical while walking, and
the warnings about the lower back (VALIDATION.md, "Trunk turns without the accelerometer").
Nothing here is fitted: the turn detector's defaults are used as they are.
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from tests.gait.datasets import UNISS_DEVICE_FILE, UNISS_SUBJECTS, uniss_dir

import gaitscope
from gaitscope import process
from gaitscope.devices import DeviceSpec, load_device
from gaitscope.gait import GaitConfig, analyse, units_from_result
from gaitscope.gait.turns.gyro_vertical import turning_axis


def _back_in_wrong_unit(device: DeviceSpec) -> DeviceSpec:
    """``device`` with the lower back's accelerometer declared m/s^2 (its data are g)."""
    units = [
        u.model_copy(update={"sensors": {**u.sensors, "acc": u.sensors["acc"].model_copy(
            update={"raw_unit": "m/s^2"})}}) if u.id == "lower_back" else u
        for u in device.units
    ]  # fmt: skip
    return device.model_copy(update={"units": units})


def _tilt_deg(result: gaitscope.pipeline.Result) -> float:
    """Angle (°) between the gyroscope's turning axis and the accelerometer's mean vertical."""
    back = units_from_result(result)["lower_back"]
    params = GaitConfig().resolve().params_of("trunk_turns")
    axis = turning_axis(back, params["turn_filter_hz"], params["peak_rate_dps"])
    acc = np.array([np.nanmean(back.axis("acc", a)) for a in "xyz"])
    down = -acc / np.linalg.norm(acc)  # specific force points up at rest
    return float(np.degrees(np.arccos(np.clip(abs(axis @ down), -1.0, 1.0))))


def main() -> None:
    good = load_device(UNISS_DEVICE_FILE)
    bad = _back_in_wrong_unit(good)
    print("| recording | turns with acc / without | matched | max angle diff | max start diff "
          "(s) | max duration diff (s) | axis vs acc vertical (°) |")  # fmt: skip
    print("|---|---|---|---|---|---|---|")
    totals = [0, 0, 0]
    all_rel: list[float] = []
    for s in UNISS_SUBJECTS:
        file = uniss_dir() / f"{s}-dataMIMU.mat"
        ref_result = process(gaitscope.read(file, good))
        ref = analyse(ref_result)
        got = analyse(process(gaitscope.read(file, bad)))
        a, b = ref.turns, got.turns
        rel, dstart, ddur = [], [], []
        for i in range(len(a)):
            for j in range(len(b)):
                same_way = np.sign(a["angle_deg"][i]) == np.sign(b["angle_deg"][j])
                if same_way and a["start_s"][i] < b["end_s"][j] and b["start_s"][j] < a["end_s"][i]:
                    rel.append(abs(b["angle_deg"][j] / a["angle_deg"][i] - 1.0))
                    dstart.append(abs(b["start_s"][j] - a["start_s"][i]))
                    ddur.append(abs(b["duration_s"][j] - a["duration_s"][i]))
                    break
        totals[0] += len(a)
        totals[1] += len(b)
        totals[2] += len(rel)
        all_rel += rel

        def top(v: list[float]) -> float:
            return max(v) if v else float("nan")

        print(f"| {s} | {len(a)} / {len(b)} | {len(rel)} | {100 * top(rel):.1f} % | "
              f"{top(dstart):.2f} | {top(ddur):.2f} | {_tilt_deg(ref_result):.1f} |")  # fmt: skip
        for w in got.warnings:
            if w.startswith("Lower Back:") and s == UNISS_SUBJECTS[0]:
                print(f"\n{s} warning: {w}\n")
    print(f"\ntotal: {totals[0]} turns with the accelerometer, {totals[1]} without, "
          f"{totals[2]} matched; angle difference median {100 * np.median(all_rel):.1f} %, "
          f"max {100 * max(all_rel):.1f} %")  # fmt: skip


if __name__ == "__main__":
    main()

"""The shank's swing direction check on real and simulated shanks, as mounted and reversed.

``GAITSCOPE_DATA=../shared/data .venv/bin/python benchmarks/gait_swing_direction.py``: for every
shank of the seven UNISS-UNIGE recordings and of simulated GaitWatch walks (default and
Parkinsonian walkers, hanging and planted legs), the walking rate's skewness and share above
zero (:func:`gaitscope.gait.events._swing_direction.walking_shape`) as mounted and with the
rate reversed, and whether the unit is called reversed (VALIDATION.md, "Reversed shanks").
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
from tests.gait.datasets import UNISS_SUBJECTS, uniss_dir, uniss_recording

from gaitscope import process
from gaitscope.gait import units_from_result
from gaitscope.gait._signal import fill_gaps, lowpass
from gaitscope.gait.events._swing_direction import reversed_note, walking_shape
from gaitscope.gait.events.shank_gyro import PARAMS
from gaitscope.pipeline import Result
from gaitscope.simulate import simulate

SWING_HZ = next(p.default for p in PARAMS if p.name == "swing_filter_hz")


def _cells(rate: np.ndarray, fs: float) -> str:
    shape = walking_shape(rate, fs)
    if shape is None:
        return "– | – | no verdict"
    called = "**reversed**" if reversed_note("", rate, fs) else "as mounted"
    return f"{shape[0]:+.2f} | {shape[1]:.2f} | {called}"


def _rows(name: str, result: Result) -> list[str]:
    rows = []
    for unit_id, unit in units_from_result(result).items():
        if unit.segment != "shank" or not unit.gyr or "y" not in unit.gyr:
            continue
        rate = lowpass(fill_gaps(unit.gyr["y"]), SWING_HZ, unit.fs)
        rows.append(f"| {name} | {unit_id} | {_cells(rate, unit.fs)} | {_cells(-rate, unit.fs)} |")
    return rows


def main() -> None:
    print("| recording | unit | skewness | share > 0 | called | reversed: skewness | share > 0 "
          "| called |")  # fmt: skip
    print("|---|---|---|---|---|---|---|---|")
    if uniss_dir().is_dir():
        for subject in UNISS_SUBJECTS:
            for row in _rows(f"UNISS {subject}", process(uniss_recording(subject))):
                print(row)
    for preset in ("default", "parkinson"):
        for legs in ("hanging", "planted"):
            for seed in (1, 2, 3):
                extra = {"preset": preset} if preset != "default" else {}
                sim = simulate("gaitwatch", 120.0, seed=seed, leg_model=legs, **extra)
                for row in _rows(f"simulated {preset}, {legs} legs, seed {seed}",
                                 process(sim.recording())):  # fmt: skip
                    print(row)


if __name__ == "__main__":
    main()

"""How much of gravity each unit's gyroscope keeps still (the gyroscope scale check).

``GAITSCOPE_DATA=../shared/data .venv/bin/python benchmarks/gait_gravity_held.py``.

A unit whose gyroscope keeps less than
:data:`gaitscope.gait.parameters._gravity_held.MIN_GRAVITY_HELD_G` of gravity over 4-s windows
(the median of the windows' mean specific force turned by the gyroscope) has its gyroscope
dropped. This prints that value for every unit with a gyroscope and an accelerometer of the
real recordings (UNISS-UNIGE, gaitmap, ECnsole gw02, the Wagyromag pitch rig — also with its
gyroscope's sign reversed —, BROAD) and of simulated walks with every gyroscope scaled 1, 2,
4 and 8 times (VALIDATION.md, "A gyroscope's scale against gravity").
"""

from __future__ import annotations

import dataclasses
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from tests.gait.datasets import (
    UNISS_DEVICE_FILE,
    UNISS_SUBJECTS,
    broad_unit,
    data_root,
    uniss_dir,
)
from tests.gait.foot_datasets import DEVICES, gaitmap_dir

import gaitscope
from gaitscope import process
from gaitscope.gait import GaitUnit, units_from_result
from gaitscope.gait.parameters._gravity_held import MIN_GRAVITY_HELD_G, gravity_held
from gaitscope.simulate import simulate


def _units(path: Path, device: Path | None = None) -> dict[str, GaitUnit]:
    rec = gaitscope.read(path, device) if device is not None else gaitscope.read(path)
    return units_from_result(process(rec))


def _held(units: dict[str, GaitUnit]) -> dict[str, float]:
    return {n: gravity_held(u) for n, u in units.items() if np.isfinite(gravity_held(u))}


def _scaled(unit: GaitUnit, gain: float) -> GaitUnit:
    return dataclasses.replace(unit, gyr={a: gain * v for a, v in (unit.gyr or {}).items()})


def main() -> None:
    root = data_root()
    print(f"level: {MIN_GRAVITY_HELD_G:g} g\n")
    print("| recording | unit | gravity held (g) |\n|---|---|---|")
    real: list[float] = []
    rows: list[tuple[str, dict[str, float]]] = []
    for s in UNISS_SUBJECTS:
        rows.append((f"UNISS-UNIGE {s}", _held(_units(uniss_dir() / f"{s}-dataMIMU.mat",
                                                       UNISS_DEVICE_FILE))))  # fmt: skip
    rows.append(("gaitmap", _held(_units(gaitmap_dir() / "imu_sample.csv",
                                         DEVICES / "gaitmap-imu.yaml"))))  # fmt: skip
    rows.append(("ECnsole gw02", _held(_units(root / "ecnsole" / "gw02.csv"))))
    for path in sorted((root / "wagyromag_pitch").glob("*.CSV")):
        units = _units(path)
        rows.append((f"Wagyromag {path.stem}", _held(units)))
        flipped = {n: dataclasses.replace(u, gyr={a: -v if a == "y" else v for a, v in
                                                  (u.gyr or {}).items()})
                   for n, u in units.items()}  # fmt: skip
        rows.append((f"Wagyromag {path.stem}, gyroscope y reversed", _held(flipped)))
    from gaitscope.validation import load_broad

    for trial in load_broad(root):
        rows.append((f"BROAD {trial.name}", {"imu": gravity_held(broad_unit(trial))}))
    for name, held in rows:
        for unit, value in held.items():
            print(f"| {name} | {unit} | {value:.4f} |")
            if "reversed" not in name:
                real.append(value)
    print(f"\nreal: {min(real):.4f}–{max(real):.4f} g over {len(real)} units")
    print("\n| simulated walk | unit | ×1 | ×2 | ×4 | ×8 |\n|---|---|---|---|---|---|")
    for label, device, kw in (("GaitWatch seed 3", "gaitwatch", {"seed": 3}),
                              ("GaitWatch seed 2, Parkinsonian", "gaitwatch",
                               {"seed": 2, "preset": "parkinson"}),
                              ("ECnsole seed 1", "ecnsole", {"seed": 1})):  # fmt: skip
        units = units_from_result(process(simulate(device, 60.0, **kw).recording()))
        for name, unit in units.items():
            values = [gravity_held(_scaled(unit, g)) for g in (1.0, 2.0, 4.0, 8.0)]
            if np.isfinite(values[0]):
                print(f"| {label} | {name} | " + " | ".join(f"{v:.3f}" for v in values) + " |")


if __name__ == "__main__":
    main()

"""The shank's and thigh's own pitch level on simulated GaitWatch walks against the simulator's
truth, with the leg's rotation at mid-stance removed from the anchors' tilt (the default,
``leg_angles``' ``anchor_rotation: remove``) and kept (the accelerometer as read).

``.venv/bin/python benchmarks/gait_segment_pitch.py`` (about 2 minutes). Seeds 1-3, 60 s,
default settings (the GaitWatch description's mounting), both leg models of the simulator.
Each measured stride matched to one of the truth's steady strides (both contacts within
150 ms); its curve (101 points) minus the truth's pitch over the same contacts: the mean over
the cycle per stride (mean ± SD over strides) and the largest absolute error at any point of
any stride, in degrees. Knee = thigh − shank, the same way.
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from tests.gait.simulated import curve_errors

from gaitscope import gait, process
from gaitscope.gait import GaitConfig
from gaitscope.simulate import simulate

SEEDS = (1, 2, 3)
WALKERS = {"default walker": {}, "Parkinsonian preset": {"preset": "parkinson"}}
MODELS = ("planted", "hanging")
MODES = {"remove": "rotation removed (default)", "keep": "accelerometer as read"}
SEGMENTS = ("shank", "thigh", "knee")


def main() -> None:
    print("| legs | walker | tilt at mid-stance | strides | shank: level ± SD (max) deg "
          "| thigh: level ± SD (max) deg | knee: level ± SD (max) deg |")  # fmt: skip
    print("|---|---|---|---|---|---|---|")
    for model in MODELS:
        for walker, params in WALKERS.items():
            got = {m: {s: ([], 0.0) for s in SEGMENTS} for m in MODES}
            for seed in SEEDS:
                sim = simulate("gaitwatch", 60.0, seed=seed, leg_model=model, **params)
                processed = process(sim.recording())
                for mode in MODES:
                    config = GaitConfig.model_validate(
                        {"parameters": {"leg_angles": {"anchor_rotation": mode}}}
                    )
                    result = gait.analyse(processed, config)
                    for seg in SEGMENTS:
                        levels, worst = curve_errors(sim.truth, result, seg)
                        old_levels, old_worst = got[mode][seg]
                        got[mode][seg] = (old_levels + levels, max(old_worst, worst))
            for mode, label in MODES.items():
                cells = []
                for seg in SEGMENTS:
                    e, worst = np.asarray(got[mode][seg][0]), got[mode][seg][1]
                    cells.append(f"{e.mean():+.2f} ± {e.std(ddof=1):.2f} ({worst:.2f})")
                n = len(got[mode]["shank"][0])
                print(f"| {model} | {walker} | {label} | {n} | " + " | ".join(cells) + " |",
                      flush=True)  # fmt: skip


if __name__ == "__main__":
    main()

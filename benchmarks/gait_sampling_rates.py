"""Shank events of simulated GaitWatch walks at every rate GaitWatch records (50-400 Hz).

``.venv/bin/python benchmarks/gait_sampling_rates.py`` (about 4 minutes): seeds 1-3, 120 s,
default settings; each measured stride's initial and final contact against the truth's
nearest of the same side within 150 ms (error = GaitScope - truth, ms), and the share of
contacts more than 60 ms late (the impact missed, the rate's minimum taken instead).
"""

from __future__ import annotations

import numpy as np

from gaitscope import gait, process
from gaitscope.simulate import simulate

RATES = (50.0, 100.0, 200.0, 400.0)
WALKERS = {"default walker": {}, "Parkinsonian preset": {"preset": "parkinson"}}


def _errors(found: np.ndarray, true: np.ndarray) -> list[float]:
    out = []
    for t in found[np.isfinite(found)]:
        j = int(np.argmin(np.abs(true - t)))
        if abs(true[j] - t) < 0.15:
            out.append(1000.0 * (t - true[j]))
    return out


def main() -> None:
    print("| walker | rate Hz | contacts | IC error ± SD ms | IC mean abs ms | IC > 60 ms late % "
          "| FC mean abs ms |")  # fmt: skip
    print("|---|---|---|---|---|---|---|")
    for walker, params in WALKERS.items():
        for fs in RATES:
            ic, fc = [], []
            for seed in (1, 2, 3):
                sim = simulate("gaitwatch", 120.0, seed=seed, fs_hz=fs, **params)
                st = gait.analyse(process(sim.recording())).strides
                for side in ("left", "right"):
                    rows = (np.asarray(st["side"]) == side) & ~np.asarray(st["excluded"], bool)
                    ev = sim.truth.event_times[side]
                    ic += _errors(np.asarray(st["ic_s"])[rows], np.asarray(ev["initial_contact"]))
                    fc += _errors(np.asarray(st["fc_s"])[rows], np.asarray(ev["toe_off"]))
            e, f = np.asarray(ic), np.asarray(fc)
            late = 100 * np.mean(e > 60)
            print(f"| {walker} | {fs:.0f} | {e.size} | {e.mean():+.1f} ± {e.std(ddof=1):.1f} | "
                  f"{np.abs(e).mean():.1f} | {late:.0f} | {np.abs(f).mean():.1f} |",
                  flush=True)  # fmt: skip


if __name__ == "__main__":
    main()

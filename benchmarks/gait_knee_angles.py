"""Knee angles of simulated GaitWatch walks against the simulator's truth, at every rate
GaitWatch records (50, 100, 200, 400 Hz), from the gyroscope anchored at mid-stance (the
default) and from the lab's KF (``angle_source: orientation``).

``.venv/bin/python benchmarks/gait_knee_angles.py`` (about 3 minutes). Per walker, rate and
source: the knee flexion at initial contact and its peak in swing of every measured stride
matched to one of the truth's steady strides (both contacts within 150 ms), as mean error ±
SD and mean absolute error in degrees. Seeds 1–3, 60 s each.
"""

from __future__ import annotations

import numpy as np

from gaitscope import gait, process
from gaitscope.gait import GaitConfig
from gaitscope.simulate import simulate

RATES = (50.0, 100.0, 200.0, 400.0)
SEEDS = (1, 2, 3)
WALKERS = {"default walker": {}, "Parkinsonian preset": {"preset": "parkinson"}}
SOURCES = ("mid_stance", "orientation")
MATCH_S = 0.15


def _errors(truth: object, result: gait.GaitResult) -> tuple[list[float], list[float]]:
    st = result.strides
    ic_err, peak_err = [], []
    for side in ("left", "right"):
        steady = [s for s in truth.strides[side] if s["steady"]]  # type: ignore[attr-defined]
        starts = np.array([s["start_s"] for s in steady])
        stops = np.array([s["stop_s"] for s in steady])
        rows = np.flatnonzero(~np.asarray(st["excluded"], bool) & (np.asarray(st["side"]) == side))
        for i in rows:
            j = int(np.argmin(np.abs(starts - st["ic_s"][i])))
            if (
                abs(starts[j] - st["ic_s"][i]) > MATCH_S
                or abs(stops[j] - st["next_ic_s"][i]) > MATCH_S
            ):
                continue
            if np.isfinite(st["knee_flexion_ic"][i]):
                ic_err.append(st["knee_flexion_ic"][i] - steady[j]["knee_flexion_ic_deg"])
                peak_err.append(
                    st["knee_flexion_swing_peak"][i] - steady[j]["knee_flexion_swing_peak_deg"]
                )
    return ic_err, peak_err


def _cell(errors: list[float]) -> str:
    e = np.asarray(errors)
    return f"{e.mean():+.2f} ± {e.std(ddof=1):.2f} ({np.abs(e).mean():.2f})"


def main() -> None:
    print("| walker | rate Hz | angles from | strides | knee at contact: error ± SD (MAE) deg "
          "| peak knee in swing: error ± SD (MAE) deg |")  # fmt: skip
    print("|---|---|---|---|---|---|")
    for walker, params in WALKERS.items():
        for fs in RATES:
            results = {s: ([], []) for s in SOURCES}
            for seed in SEEDS:
                sim = simulate("gaitwatch", 60.0, seed=seed, fs_hz=fs, **params)
                processed = process(sim.recording())
                for source in SOURCES:
                    config = GaitConfig.model_validate(
                        {"parameters": {"leg_angles": {"angle_source": source}}}
                    )
                    ic, peak = _errors(sim.truth, gait.analyse(processed, config))
                    results[source][0].extend(ic)
                    results[source][1].extend(peak)
            for source in SOURCES:
                ic, peak = results[source]
                name = "gyroscope anchored at mid-stance" if source == "mid_stance" else "KF"
                print(f"| {walker} | {fs:.0f} | {name} | {len(ic)} | {_cell(ic)} | {_cell(peak)} |",
                      flush=True)  # fmt: skip


if __name__ == "__main__":
    main()

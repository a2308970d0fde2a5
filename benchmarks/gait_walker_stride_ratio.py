"""How far real strides lie from their walker's median stride (the walker plausibility check).

``GAITSCOPE_DATA=../shared/data .venv/bin/python benchmarks/gait_walker_stride_ratio.py``.

A stride length over :data:`gaitscope.gait.parameters._plausible.WALKER_FACTOR` times its
side's median measured stride is not reported (a missed or spurious contact, a freeze's
trembling taken for a step). For gaitmap's feet and the UNISS-UNIGE shanks (every subject),
this prints per side the measured strides with a length, the largest length and speed over
their side's median, and how many strides each candidate factor would drop — over the whole
recording and inside the GAITRite walkway passes only (VALIDATION.md, "A stride beyond the
walker's"). The check itself is switched off (a factor of infinity) so that it drops none.
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from tests.gait.datasets import UNISS_SUBJECTS, uniss_passes, uniss_recording
from tests.gait.foot_datasets import read_gaitmap

import gaitscope
from gaitscope.gait import analyse
from gaitscope.gait.parameters import _plausible

FACTORS = (1.5, 1.75, 2.0, 2.5, 3.0)


def _row(name: str, st: object, passes: list[tuple[float, float]] | None) -> None:
    length = np.asarray(st["stride_length"])  # type: ignore[index]
    speed = np.asarray(st["gait_speed"])  # type: ignore[index]
    ic, nxt = np.asarray(st["ic_s"]), np.asarray(st["next_ic_s"])  # type: ignore[index]
    for side in ("left", "right"):
        keep = (np.asarray(st["side"]) == side) & ~np.asarray(st["excluded"])  # type: ignore[index]
        keep &= np.isfinite(length)
        if passes is not None:
            keep &= np.any([(ic >= a - 0.01) & (nxt <= b + 0.01) for a, b in passes], axis=0)
        if not keep.any():
            continue
        r = length[keep] / np.median(length[keep])
        v = speed[keep] / np.median(speed[keep])
        drops = " ".join(f"{int((r > f).sum())}" for f in FACTORS)
        print(f"| {name} | {side} | {int(keep.sum())} | {r.max():.2f} | {v.max():.2f} | {drops} |")


def main() -> None:
    _plausible.WALKER_FACTOR = float("inf")  # measure every stride
    print(
        "| recording | side | strides | max length/median | max speed/median | dropped at "
        + " / ".join(f"{f:g}" for f in FACTORS)
        + " |"
    )
    print("|---|---|---|---|---|---|")
    gait = analyse(gaitscope.process(read_gaitmap()), {"disabled": ["pressure_insole"]})
    _row("gaitmap", gait.strides, None)
    for subject in UNISS_SUBJECTS:
        gait = analyse(gaitscope.process(uniss_recording(subject)))
        _row(subject, gait.strides, None)
        _row(f"{subject} (walkway)", gait.strides,
             [(p.start_s, p.end_s) for p in uniss_passes(subject)])  # fmt: skip


if __name__ == "__main__":
    main()

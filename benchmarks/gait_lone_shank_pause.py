"""The lone shank's pause factor, held out subject by subject (UNISS-UNIGE).

``GAITSCOPE_DATA=../shared/data .venv/bin/python benchmarks/gait_lone_shank_pause.py``.

A leg unit without the other leg's events cannot see a missed swing: two strides merge into
one of about twice the median. Such a side's strides of more than
:data:`gaitscope.gait._strides.ALONE_PAUSE_FACTOR` times its median are left out as a pause,
a freeze or a missed swing. This script asks whether the shipped factor would be chosen on
subjects it has not seen. For each of the 14 real shanks analysed alone (the factor switched
off), every measured stride's duration over its side's median is one of:

* a real stride: the two shanks analysed together measure it too (turns and the slow strides
  before a stop included) — it should be kept; those inside a GAITRite pass are shown apart;
* a merged pair: two consecutive measured strides of one bout added up, the stride a missed
  swing between them would give — it must be left out.

Leaving one subject out, the factor is chosen on the other six on a grid (1.30 to 2.00 by
0.01) by the largest smaller-of-real-kept-and-merged-caught share pooled over them, the
median of the tied factors (the widest margin on both sides); the held-out subject's shares at
that factor are the figure. The shipped factor's shares are printed beside it (not held out),
and the factor the same rule chooses on all seven subjects (VALIDATION.md, "A lone shank's
pause factor").
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
from tests.gait.datasets import UNISS_SUBJECTS, uniss_dir, uniss_passes, uniss_recording
from tests.gait.recordings import subset

import gaitscope.gait._strides as strides_module
from gaitscope import process
from gaitscope.gait import analyse

GRID = np.round(np.arange(1.30, 2.0001, 0.01), 2)
SHIPPED = strides_module.ALONE_PAUSE_FACTOR


def _measured(
    strides: object, side: str | None = None
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(initial contact, next initial contact, bout) of the measured strides (of ``side``)."""
    keep = ~np.asarray(strides["excluded"], dtype=bool)  # type: ignore[index]
    if side is not None:
        keep &= np.asarray(strides["side"]) == side  # type: ignore[index]
    return tuple(np.asarray(strides[k])[keep] for k in ("ic_s", "next_ic_s", "bout"))  # type: ignore[index,return-value]


def _ratios(subject: str) -> dict[str, np.ndarray]:
    """Each lone shank's measured strides over its median (the factor switched off): those
    the two shanks together also measure (``real``; turns included), those of them inside a
    walkway pass (``walkway``), and consecutive pairs added up (``merged``)."""
    recording = uniss_recording(subject)
    passes = [(p.contacts.min() - 0.05, p.contacts.max() + 0.05) for p in uniss_passes(subject)]
    both = analyse(process(subset(recording, units=("left_shank", "right_shank")))).strides
    out: dict[str, list[float]] = {"real": [], "walkway": [], "merged": []}
    for side in ("left", "right"):
        lone = analyse(process(subset(recording, units=(f"{side}_shank",)))).strides
        ic, nxt, bout = _measured(lone)
        if ic.shape[0] < 3:
            continue
        ref_ic, ref_next, _ = _measured(both, side)
        ratio = (nxt - ic) / float(np.median(nxt - ic))
        real = np.array(
            [np.any((np.abs(ref_ic - a) < 0.02) & (np.abs(ref_next - b) < 0.02))
             for a, b in zip(ic, nxt, strict=True)]
        )  # fmt: skip
        inside = np.array(
            [any(lo <= a and b <= hi for lo, hi in passes) for a, b in zip(ic, nxt, strict=True)]
        )
        out["real"].extend(ratio[real])
        out["walkway"].extend(ratio[inside])
        follows = (np.abs(ic[1:] - nxt[:-1]) < 1e-9) & (bout[1:] == bout[:-1])
        out["merged"].extend((ratio[:-1] + ratio[1:])[follows])
    return {k: np.asarray(v) for k, v in out.items()}


def _shares(data: dict[str, np.ndarray], factor: float) -> tuple[float, float, float]:
    """(% of real strides kept, % of walkway strides kept, % of merged pairs left out)."""
    return (
        100.0 * float(np.mean(data["real"] <= factor)),
        100.0 * float(np.mean(data["walkway"] <= factor)),
        100.0 * float(np.mean(data["merged"] > factor)),
    )


def _choose(data: dict[str, np.ndarray]) -> float:
    """The grid's factor with the largest smaller of real strides kept and merged pairs left
    out; the middle of the tied ones."""
    scores = np.array([min(_shares(data, f)[0], _shares(data, f)[2]) for f in GRID])
    return float(np.median(GRID[scores == scores.max()]))


def _pool(parts: list[dict[str, np.ndarray]]) -> dict[str, np.ndarray]:
    return {k: np.concatenate([p[k] for p in parts]) for k in ("real", "walkway", "merged")}


def main() -> None:
    if not uniss_dir().is_dir():
        raise SystemExit(f"UNISS-UNIGE data not found at {uniss_dir()}")
    strides_module.ALONE_PAUSE_FACTOR = float("inf")
    data = {s: _ratios(s) for s in UNISS_SUBJECTS}
    print(
        f"| held out | strides both shanks measure (walkway) | merged pairs | largest real / "
        f"smallest merged ratio | chosen on the others | kept % (walkway) | caught % | shipped "
        f"{SHIPPED}: kept % (walkway) | caught % |"
    )
    print("|---|---|---|---|---|---|---|---|---|")
    held_parts, shipped_parts = [], []
    for subject, d in data.items():
        factor = _choose(_pool([data[o] for o in data if o != subject]))
        held, shipped = _shares(d, factor), _shares(d, SHIPPED)
        held_parts.append({"real": d["real"] / factor, "walkway": d["walkway"] / factor,
                           "merged": d["merged"] / factor})  # fmt: skip
        shipped_parts.append(d)
        print(
            f"| {subject} | {d['real'].size} ({d['walkway'].size}) | {d['merged'].size} | "
            f"{d['real'].max():.2f} / {d['merged'].min():.2f} | {factor:.2f} | "
            f"{held[0]:.1f} ({held[1]:.1f}) | {held[2]:.1f} | {shipped[0]:.1f} "
            f"({shipped[1]:.1f}) | {shipped[2]:.1f} |"
        )
    held = _shares(_pool(held_parts), 1.0)
    shipped = _shares(_pool(shipped_parts), SHIPPED)
    print(
        f"| pooled | | | | | {held[0]:.1f} ({held[1]:.1f}) | {held[2]:.1f} | {shipped[0]:.1f} "
        f"({shipped[1]:.1f}) | {shipped[2]:.1f} |"
    )
    print(
        f"\nThe same rule on all subjects (not held out): {_choose(_pool(list(data.values()))):.2f}"
    )


if __name__ == "__main__":
    main()

"""Freezing episodes in walkers without Parkinson's disease, with and without the walked-through
check (UNISS-UNIGE: elderly and post-stroke walkers on a GAITRite walkway).

``GAITSCOPE_DATA=../shared/data .venv/bin/python benchmarks/gait_freeze_walked_through.py``.
None of these walkers has freezing of gait; the walkway's passes are walking by definition.
For each subject: the freezing episodes the fused freeze index reports, their total time, and
the part of it inside walkway passes, with the check that drops episodes both legs walked
through (:mod:`gaitscope.gait.episodes._walked_through`) and with it switched off.
"""

from __future__ import annotations

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from tests.gait.datasets import UNISS_SUBJECTS, uniss_dir, uniss_passes, uniss_recording

import gaitscope.gait._analyse as analyse_module
from gaitscope import process
from gaitscope.gait import analyse

CHECK = analyse_module.drop_walked_through


def _episodes(subject: str, result: object) -> tuple[int, float, float]:
    ep = analyse(result).episodes  # type: ignore[arg-type]
    spans = list(zip(ep["start_s"], ep["end_s"], strict=True))
    inside = 0.0
    for p in uniss_passes(subject):
        a, b = float(p.contacts.min()), float(p.contacts.max())
        inside += sum(max(0.0, min(b, e) - max(a, s)) for s, e in spans)
    return len(spans), float(sum(e - s for s, e in spans)), inside


def main() -> None:
    if not uniss_dir().is_dir():
        raise SystemExit(f"UNISS-UNIGE data not found at {uniss_dir()}")
    print("| subject | episodes (s), check off | inside passes s | episodes (s), check on "
          "| inside passes s |")  # fmt: skip
    print("|---|---|---|---|---|")
    total = [0, 0.0, 0.0, 0, 0.0, 0.0]
    for subject in UNISS_SUBJECTS:
        result = process(uniss_recording(subject))
        analyse_module.drop_walked_through = lambda found, *_: (found, None)  # type: ignore[assignment]
        off = _episodes(subject, result)
        analyse_module.drop_walked_through = CHECK
        on = _episodes(subject, result)
        total = [x + y for x, y in zip(total, (*off, *on), strict=True)]
        print(
            f"| {subject} | {off[0]} ({off[1]:.0f}) | {off[2]:.1f} | {on[0]} ({on[1]:.0f}) | "
            f"{on[2]:.1f} |"
        )
    print(
        f"| all | {total[0]} ({total[1]:.0f}) | {total[2]:.1f} | {total[3]} ({total[4]:.0f}) | "
        f"{total[5]:.1f} |"
    )


if __name__ == "__main__":
    main()

"""Which freezing-of-gait episodes the analysis may trust without strides to check them.

Where strides exist, the walked-through check rejects a false episode; where only steps whose
sides are unknown exist (a lower back without a gyroscope), only a detector run on what it was
validated on (Daphnet's accelerometers: a shank among its units, none with a gyroscope) cuts
walking bouts, and episodes from other units carry one note saying they are unchecked.
"""

from __future__ import annotations

from collections.abc import Mapping

from gaitscope._words import counted
from gaitscope.gait._pool import Job
from gaitscope.gait._types import Episodes, GaitUnit

#: The segment a freezing detector's units must include for its episodes to cut walking bouts
#: of steps: the configurations validated on Daphnet (VALIDATION.md) all have a shank.
FREEZE_VALIDATED_SEGMENT = "shank"


def freezes_cutting_bouts(
    episode_jobs: list[Job[Episodes]], units: Mapping[str, GaitUnit]
) -> tuple[tuple[float, float], ...]:
    """``(start_s, end_s)`` of every freezing-of-gait episode credible without strides
    (waiting for the detectors): the walking bouts of steps whose sides are unknown leave them
    out. Without strides the walked-through check cannot reject a false episode, so only a
    detector run on what it was validated on counts: Daphnet's accelerometers (a shank among
    its units, none with a gyroscope). Its episodes on a trunk alone (never validated; more
    false episodes on UNISS-UNIGE's walkers, and blind to the simulated freezes), or beside
    leg units whose gyroscopes could have given the strides that check them, cut no walking.
    """
    return tuple(
        (e.start_s, e.end_s)
        for job in episode_jobs
        if validated_freezing(job.result().unit.split("+"), units)
        for e in job.result().episodes
        if e.kind == "freezing"
    )


def validated_freezing(names: list[str], units: Mapping[str, GaitUnit]) -> bool:
    """Whether the units ``names`` of a freezing detector are the kind it was validated on:
    a shank among them and no gyroscope (accelerometers only, as Daphnet's)."""
    found = [units[n] for n in names if n in units]
    return (
        len(found) == len(names)
        and any(u.segment == FREEZE_VALIDATED_SEGMENT for u in found)
        and all(u.gyr is None for u in found)
    )


def unchecked_freezing(episodes: list[Episodes], units: Mapping[str, GaitUnit]) -> list[str]:
    """One note when freezing episodes came, without strides to check them, from units the
    detector was not validated on (:func:`validated_freezing`): the trunk alone, or units
    with gyroscopes."""
    groups = [g for g in episodes if not validated_freezing(g.unit.split("+"), units)]
    n = sum(e.kind == "freezing" for g in groups for e in g.episodes)
    if n == 0:
        return []
    used = [units[name] for g in groups for name in g.unit.split("+") if name in units]
    found = counted(n, "episode")
    if all(u.segment == "trunk" for u in used):
        return [
            "Freezing of gait from the trunk alone is not validated (it marks ordinary slow "
            f"walking as freezing): the {found} found are unchecked"
        ]
    names = list(dict.fromkeys(u.label for u in used))
    labels = names[0] if len(names) == 1 else f"{', '.join(names[:-1])} and {names[-1]}"
    return [
        f"Freezing of gait from {labels} without strides to check it is not validated: the "
        f"{found} found are unchecked"
    ]

"""A sensor a check left out of a unit, said once: why, and what of the plan it costs.

A unit's accelerometer the reader flagged ``wrong_unit``, a gyroscope whose rates no walking
gives or whose rotation does not keep gravity still, is dropped before any algorithm runs
(``GaitUnit.dropped``: sensor → the note saying why). :func:`dropped_note` makes that note
one line naming, in plain words, what the plan's algorithms would have given from it; the
algorithms that then lack the sensor on that unit say nothing of their own
(:func:`unless_dropped`).
"""

from __future__ import annotations

from collections.abc import Set
from typing import TYPE_CHECKING

from gaitscope.gait._types import GaitUnit

if TYPE_CHECKING:
    from gaitscope.gait._config import GaitPlan


def _plain(label: str) -> str:
    """A label in a sentence: its first letter in lower case unless an acronym starts it."""
    first = label.split(" ", 1)[0]
    return label if first.isupper() else label[:1].lower() + label[1:]


#: The knee's other segment: a shank's or a thigh's lost angles include the knee's when the
#: same side has a unit of it (the leg angles' label names both segments).
_KNEE_PARTNER = {"shank": "thigh", "thigh": "shank"}


def _label_on(info_name: str, label: str, unit: GaitUnit, present: Set[tuple[str, str]]) -> str:
    """``label`` in a sentence, the leg angles said as what this unit's loss costs: "shank
    angles", "shank and knee angles" when its side has a thigh unit too."""
    partner = _KNEE_PARTNER.get(unit.segment)
    if info_name != "leg_angles" or partner is None:
        return _plain(label)
    knee = " and knee" if (unit.side, partner) in present else ""
    return f"{unit.segment}{knee} angles"


def lost_to(
    unit: GaitUnit, sensor: str, plan: GaitPlan, present: Set[tuple[str, str]] = frozenset()
) -> list[str]:
    """Labels of the plan's algorithms for the unit's segment that require ``sensor``, in
    the plan's order (event detectors, turns, parameters, episodes), each once (``present``:
    the recording's units as (side, segment))."""
    families = (*plan.events.get(unit.segment, ()), *plan.turns, *plan.parameters, *plan.episodes)
    labels = [
        _label_on(info.name, info.label, unit, present) for info, _ in families
        if info.applies_to(unit.segment) and sensor in info.requires
    ]  # fmt: skip
    return list(dict.fromkeys(labels))


def dropped_note(
    unit: GaitUnit, sensor: str, why: str, plan: GaitPlan,
    present: Set[tuple[str, str]] = frozenset(),
) -> str:  # fmt: skip
    """``why`` (ending "… is not used"), then ", nor the orientation's angles made with it"
    and what the plan loses: "Lower Back: … is not used, nor the orientation's angles made
    with it: no trunk steps (vertical acceleration) or trunk sway from this unit; its turns
    are measured from its gyroscope alone"."""
    lost = lost_to(unit, sensor, plan, present)
    note = f"{why}, nor the orientation's angles made with it"
    if lost:
        listed = lost[0] if len(lost) == 1 else f"{', '.join(lost[:-1])} or {lost[-1]}"
        note += f": no {listed} from this unit"
    # a detector that takes it optionally (the shank's heel-strike impact) runs on, its
    # contacts from the gyroscope alone (UNISS S001's right shank: stride times 17 ms off the
    # walkway, 5 ms with it; the gyroscope's optional use, the trunk steps' sides, is said by
    # the step notes)
    if sensor == "acc" and any(
        sensor in info.optional and "gyr" in info.requires
        and all(unit.has(s) for s in info.requires)
        for info, _ in plan.events.get(unit.segment, ())
    ):  # fmt: skip
        note += "; its steps are still timed from its gyroscope, less precisely"
    turns_here = any(info.applies_to(unit.segment) for info, _ in plan.turns)
    if sensor == "acc" and unit.side not in ("left", "right") and turns_here and unit.has("gyr"):
        note += "; its turns are measured from its gyroscope alone"
    return note


def unless_dropped(unit: GaitUnit, note: str, *sensors: str) -> list[str]:
    """``[note]`` (an algorithm's "needs … ; not measured"), or none when a check dropped one
    of the ``sensors`` it needs from the unit (any sensor when none is named: the angles go
    with either): its :func:`dropped_note` already says what is not measured."""
    gone = set(unit.dropped) & set(sensors) if sensors else set(unit.dropped)
    return [] if gone else [note]

"""Turns from a foot IMU: the heading the foot turns from one stance to the next.

The foot's own events (:mod:`gaitscope.gait.events.foot_imu`, default settings) give its
zero-velocity instants (mid-stances); between consecutive ones the trajectory kernel of
:mod:`gaitscope.gait.parameters.foot_trajectory` integrates the heading turned. A stride
that turns more than ``min_stride_deg`` is a turning stride; consecutive turning strides
form a turn, kept when they turn ``min_angle_deg`` in all. A turn runs from the mid-stance
its first turning stride starts from to the mid-stance its last one ends at: the span over
which its angle, the heading turned (positive clockwise seen from above: a right turn), was
integrated, as a trunk turn's angle is its rate integrated from its start to its end
(:mod:`.trunk_turns`). Its peak rate is the fastest stride's mean turning rate. The foot's
strides that take part in it are those whose next contact falls inside it
(:func:`gaitscope.gait._analyse.analyse_units` marks them turning).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from gaitscope.gait._registry import register
from gaitscope.gait._types import GaitUnit, Turn
from gaitscope.gait.events.foot_imu import dead_gyroscope, default_events
from gaitscope.gait.parameters.foot_trajectory import stance_headings
from gaitscope.params import ParamSpec

PARAMS = (
    ParamSpec(
        name="min_stride_deg", label="Turning stride", default=20.0, min=1.0, max=180.0,
        unit="deg", help="Heading change between two stances above which a stride turns.",
    ),
    ParamSpec(
        name="min_angle_deg", label="Smallest turn", default=45.0, min=1.0, max=720.0,
        unit="deg", help="Total heading change a run of turning strides needs to be a turn.",
    ),
)  # fmt: skip


def detect_turns(unit: GaitUnit, params: dict[str, Any]) -> list[Turn]:
    """Turns of one foot (see the module docstring)."""
    if not unit.has("acc", ("x", "y", "z")) or dead_gyroscope(unit) is not None:
        return []
    events = default_events(unit)
    still = events.of("mid_stance")
    if still.shape[0] < 2:
        return []
    heading = stance_headings(unit, still)
    turning = np.abs(heading) > params["min_stride_deg"]
    turns: list[Turn] = []
    k = 0
    while k < turning.shape[0]:
        if not turning[k]:
            k += 1
            continue
        j = k
        while j + 1 < turning.shape[0] and turning[j + 1]:
            j += 1
        angle = float(np.sum(heading[k : j + 1]))
        if abs(angle) >= params["min_angle_deg"]:
            rates = np.abs(heading[k : j + 1]) / np.diff(still[k : j + 2])
            turns.append(Turn(float(still[k]), float(still[j + 1]), angle,
                              float(np.max(rates)), unit.unit, "foot_heading_turns"))  # fmt: skip
        k = j + 1
    return turns


register(
    name="foot_heading_turns",
    label="Turns (foot IMU heading)",
    family="turns",
    segments=("foot",),
    requires=("acc", "gyr"),
    params=PARAMS,
    outputs=("turns",),
    help="Runs of strides in which a foot IMU's heading turns (integrated between its "
    "zero-velocity instants); the turn's angle is the heading turned.",
    references=("Mariani B et al. (2010) J Biomech 43:2999-3006",),
)(detect_turns)

"""Walking: gait phase, start and stop, 180° turns at the walkway's ends, pelvis path, events.

The walker stands still, starts walking (the gait amplitude ramps up over ``RAMP_S``), walks
straight along the walkway (north first, x of the NED frame), turns 180° at each end (right
turn at the far end, left turn at the near end: the heading stays in [0°, 180°]) and stops.

* **Phase** ``φ(t)`` counts gait cycles of the right leg (0 at a right initial contact);
  the left leg runs half a cycle later. Its rate is the stride frequency (cadence/120 Hz)
  with a slow random modulation whose standard deviation is ``stride_cv`` of the mean, so
  stride times vary from stride to stride.
* **Envelope** ``a(t)`` goes smoothly (C²) from 0 (standing) to 1 (walking) and back; every
  gait oscillation is multiplied by it, so standing is exactly static.
* **Stops**: standing pauses and freezes of gait (:class:`Stop`) in the middle of straights,
  the envelope dipping to 0 for their duration; in a freeze the legs tremble (knee flexion
  ±``FREEZE_TREMBLE_DEG`` at ``FREEZE_TREMBLE_HZ``, :mod:`.legs`). Turns after a stop come
  later by the time it cost.
* **Turns** take ``turn_s`` seconds: heading changes by ±180° along a quintic step, walking
  speed drops to ``TURN_SPEED_RATIO`` of the straight speed and step amplitude by
  ``TURN_AMPLITUDE_DROP`` (both with C² bumps).
* **Pelvis** (mid-hip point): the centreline (speed integrated along the heading) plus a
  vertical bob at step frequency (highest at mid-stance), a lateral sway towards the stance
  leg at stride frequency and a forward surge at step frequency; pelvic rotation (yaw) at
  stride frequency.

Event phases of every leg cycle: initial contact 0, foot flat ``FOOT_FLAT``, heel off
``HEEL_OFF``, toe off ``TOE_OFF``. Events are reported where the envelope is at least 0.5.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any, TypeVar

import numpy as np

from gaitscope.simulate.body.curves import smoothstep
from gaitscope.simulate.body.gait_constants import (
    HIP_HALF_WIDTH_M,
    PELVIS_BOB_M,
    PELVIS_HEIGHT_M,
    PELVIS_ROTATION_DEG,
    PELVIS_SURGE_M,
    PELVIS_SWAY_M,
    TOE_OFF,
    side_phase_offset,
    side_sign,
)
from gaitscope.simulate.body.jets import FloatArray, Jet, blend
from gaitscope.simulate.body.rotations import Motion, attach, euler_motion
from gaitscope.simulate.body.walk_plan import GaitSettings, WalkPlan

T = TypeVar("T")


@dataclass(frozen=True)
class Gait:
    """The walking model evaluated on the recording's time grid.

    Attributes
    ----------
    plan
        The schedule it was evaluated from.
    time
        (N,) sample times (s).
    envelope, amplitude, phase, heading, turning, speed
        Jets of :class:`WalkPlan`'s functions at ``time``.
    centre
        (N, 3) centreline point on the floor (NED, m).
    pelvis
        (N, 3) pelvis (mid-hip) point (NED, m).
    pelvis_yaw
        Pelvis yaw (rad): heading plus pelvic rotation (the hanging legs' yaw: :meth:`leg_yaw`).
    pelvis_motion
        Pelvis orientation (yaw only).
    """

    plan: WalkPlan
    time: FloatArray
    envelope: Jet
    amplitude: Jet
    phase: Jet
    heading: Jet
    turning: Jet
    speed: Jet
    centre: Jet
    pelvis: Jet
    pelvis_yaw: Jet
    pelvis_motion: Motion
    memo: dict[Any, Any] = field(default_factory=dict, repr=False, compare=False)

    def cached(self, key: Any, make: Callable[[], T]) -> T:
        """``make()``, computed once per evaluated gait (shared by the units of one body)."""
        if key not in self.memo:
            self.memo[key] = make()
        return self.memo[key]

    @property
    def settings(self) -> GaitSettings:
        """The walking parameters."""
        return self.plan.settings

    def leg_phase(self, side: str) -> Jet:
        """Gait phase (cycles) of one leg."""
        return self.phase + side_phase_offset(side)

    def leg_yaw(self, side: str) -> Jet:
        """Yaw (rad) of one leg's sagittal plane: the pelvis yaw for the hanging legs; for the
        planted legs the heading at the leg's landing, held through its stance (the planted
        foot holds the leg's yaw while the pelvis rotates over the hip) and turned to the next
        landing's heading over the swing (:func:`_stance_held_yaw`)."""
        if self.settings.leg_model != "planted":
            return self.pelvis_yaw
        return self.cached(("leg_yaw", side), lambda: _stance_held_yaw(self, side))

    def hip(self, side: str) -> Jet:
        """(N, 3) position jet of one hip joint (NED, m)."""
        lever = np.array([0.0, side_sign(side) * HIP_HALF_WIDTH_M, 0.0])
        return self.cached(("hip", side), lambda: attach(self.pelvis, self.pelvis_motion, lever))


def _stance_held_yaw(gait: Gait, side: str) -> Jet:
    """The heading at each leg cycle's landing (:meth:`WalkPlan.landing_points`, the planted
    foot's yaw without its toe out) from initial contact to toe off, then a ``smoothstep`` of
    the swing's progress to the next landing's heading (the foot's own swing yaw, C² at both
    ends); blended with the heading by the gait envelope (standing: the heading).

    On straight walking it equals the heading. In a turn the heading keeps rotating through a
    stance whose foot stays put: a leg plane turning with it (65° from its foot by toe off at
    the end of a 180° turn) made the toes' push-off solve reach past the foot (noise-free peaks
    up to 40 g and 890 °/s at the shanks and thighs, default walker, seeds 1–5 of 120 s; now
    at most 12.3 g and 486 °/s)."""
    phase = gait.leg_phase(side)
    cycle = np.floor(phase.v).astype(np.int64)
    k0 = int(cycle.min())
    _, headings = gait.plan.landing_points(side, np.arange(k0, int(cycle.max()) + 2))
    j = cycle - k0
    swing = ((phase - cycle) - TOE_OFF) * (1.0 / (1.0 - TOE_OFF))
    yaw = swing.apply(smoothstep) * (headings[j + 1] - headings[j]) + headings[j]
    return blend(gait.envelope, yaw, gait.heading)


def evaluate_gait(plan: WalkPlan, time: FloatArray) -> Gait:
    """Evaluate the walk on the sample times ``time`` (s)."""
    n = time.shape[0]
    amp = plan.amplitude(time)
    phase = plan.phase(time)
    heading = plan.heading(time)
    speed = plan.speed(time)
    vel_x, vel_y = speed * heading.cos(), speed * heading.sin()
    # Centreline: value integrated on the fine grid, derivatives analytic (v·e_f, its rate).
    c = plan.centre_at(time)
    zeros = np.zeros(n)
    centre = Jet(
        c,
        np.column_stack([vel_x.v, vel_y.v, zeros]),
        np.column_stack([vel_x.d1, vel_y.d1, zeros]),
    )
    # Pelvis offsets in the heading frame: forward surge, lateral sway, height above floor.
    cycle = phase * (2.0 * np.pi)
    surge = amp * (cycle * 2.0).sin() * PELVIS_SURGE_M
    sway = amp * cycle.sin() * PELVIS_SWAY_M
    height = amp * (cycle * 2.0).cos() * (-PELVIS_BOB_M) + PELVIS_HEIGHT_M
    lever = Jet(
        np.column_stack([surge.v, sway.v, -height.v]),
        np.column_stack([surge.d1, sway.d1, -height.d1]),
        np.column_stack([surge.d2, sway.d2, -height.d2]),
    )
    zero = Jet.constant(zeros)
    pelvis = attach(centre, euler_motion(heading, zero, zero), lever)
    pelvis_yaw = heading - amp * cycle.cos() * np.deg2rad(PELVIS_ROTATION_DEG)
    return Gait(
        plan=plan,
        time=time,
        envelope=plan.envelope(time),
        amplitude=amp,
        phase=phase,
        heading=heading,
        turning=plan.turning(time),
        speed=speed,
        centre=centre,
        pelvis=pelvis,
        pelvis_yaw=pelvis_yaw,
        pelvis_motion=euler_motion(pelvis_yaw, zero, zero),
    )

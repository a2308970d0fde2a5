"""Push-off of the planted leg model: the foot rolls over its toes as the leg needs.

The foot has two segments: the foot proper (heel to the metatarsal heads, the MTP joint,
``TOE_PIVOT_M`` from the heel) and the toes (``TOE_LENGTH_M``, MTP joint to the toe tip).
From heel off the foot rolls about the metatarsal heads with the toes flat: the MTP joint
dorsiflexes by the planted model's foot-pitch spline (:func:`.feet.planted_foot_pitch`, 35° at
toe off on a 1.25 m stride). From ``PUSH_OFF_START`` the toes also roll, about their tip on
the floor, by the angle the leg needs: the knee's flexion moves smoothly (``smoothstep`` of the
phase, C²) from what the foot with flat toes gives to its normative flexion
(:data:`.legs.KNEE_FLEXION`), reached at ``PUSH_OFF_FULL`` and kept to toe off. So the ankle
keeps rising and moving forwards through toe off, as in real gait (a rigid foot about a fixed
metatarsal point brings the ankle over the pivot, where it stops rising: the knee stopped
flexing and the swing rotated the shank back a second time). The foot's pitch is the toes'
pitch plus the MTP dorsiflexion's (the foot unit and the ankle follow the same two segments).

The solve is closed form in the foot's vertical plane: with the ankle at distance ``r`` from
the toe tip at ``γ`` above the backward horizontal (flat toes) and the hip at ``(hₓ, h_z)``
from the tip (distance ``h``, direction ``β``), a hip–ankle distance ``D`` puts the ankle at
``φ = arccos((D² − r² − h²)/(2rh)) − β``, the toes pitched by ``γ − φ``. The toes only roll
heel-up (a smooth minimum with 0, ``ROLL_SMOOTH_DEG`` wide) and the cosine is softly kept off
±1 (``MAX_ROLL_COS``), where turns and starts ask for more than the toes can give.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from gaitscope.simulate.body.curves import smoothstep
from gaitscope.simulate.body.gait import Gait
from gaitscope.simulate.body.ik import arccos, atan2, scalar, soft_limit, sqrt
from gaitscope.simulate.body.jets import FloatArray, Jet

IndexArray = NDArray[np.intp]

#: Toe segment: metatarsal heads to the toe tip (m).
TOE_LENGTH_M = 0.06
#: Phase from which the toes roll about their tip as the leg needs.
PUSH_OFF_START = 0.40
#: Phase from which the knee has its normative flexion, up to toe off.
PUSH_OFF_FULL = 0.55
#: Width of the smooth minimum that keeps the toes from rolling into the floor (°).
ROLL_SMOOTH_DEG = 0.5
#: Largest |cos| of the hip–tip–ankle configuration the solve may ask for (reach limit).
MAX_ROLL_COS = 0.97


def recip(x: Jet) -> Jet:
    """``1 / x``."""
    f = 1.0 / x.v
    return x.compose(f, -f * f, 2.0 * f**3)


def solved_toe_pitch(
    gait: Gait,
    side: str,
    idx: IndexArray,
    u: Jet,
    pitch: Jet,
    tip: FloatArray,
    foot_yaw: FloatArray,
) -> Jet:
    """Toe segment pitch (rad, negative: MTP joint lifted) at the samples ``idx`` of ``gait``.

    ``u`` and ``pitch`` are the phase and the spline's foot pitch (rad) there, ``tip`` (n, 3)
    the toe tips on the floor (NED, m) and ``foot_yaw`` (n,) the feet's yaw (rad).
    """
    from gaitscope.simulate.body.feet import TOE_PIVOT_M
    from gaitscope.simulate.body.leg_chain import ANKLE_FROM_HEEL_M, SHANK_LENGTH_M
    from gaitscope.simulate.body.legs import THIGH_LENGTH_M, hanging_leg_angles

    l1, l2 = THIGH_LENGTH_M, SHANK_LENGTH_M
    bx = ANKLE_FROM_HEEL_M[0] - TOE_PIVOT_M
    bz = ANKLE_FROM_HEEL_M[2]
    c, s = pitch.cos(), pitch.sin()
    # The ankle from the tip with flat toes, in the foot's plane (forward, up; m).
    c_fwd = c * bx + s * bz - TOE_LENGTH_M
    c_up = s * bx - c * bz
    r = sqrt(c_fwd * c_fwd + c_up * c_up)
    gamma = atan2(c_up, c_fwd * -1.0)
    hip = gait.hip(side).take(idx)
    psi = gait.leg_yaw(side).take(idx)
    knee_n = hanging_leg_angles(gait, side)[1].take(idx)
    # The hip–ankle distance at which the knee has its normative flexion (m).
    normative = sqrt(knee_n.cos() * (2.0 * l1 * l2) + (l1 * l1 + l2 * l2))
    # The hip from the toe tip, in the foot's plane (forward, up; m).
    ef_x, ef_y = np.cos(foot_yaw), np.sin(foot_yaw)
    rx, ry, rz = scalar(hip, 0) - tip[:, 0], scalar(hip, 1) - tip[:, 1], scalar(hip, 2) - tip[:, 2]
    hx = rx * ef_x + ry * ef_y
    hz = rz * -1.0
    h = sqrt(hx * hx + hz * hz)
    beta = atan2(hz, hx)
    # Hip–ankle distances with flat toes: in the foot's plane, and in the leg's (its yaw),
    # where the leg is solved.
    d_foot = sqrt((c_fwd - hx) * (c_fwd - hx) + (c_up - hz) * (c_up - hz))
    ax = c_fwd * ef_x - rx
    ay = c_fwd * ef_y - ry
    az = (c_up + rz) * -1.0
    fwd_leg = ax * psi.cos() + ay * psi.sin()
    d_leg = sqrt(fwd_leg * fwd_leg + az * az)
    w = ((u - PUSH_OFF_START) * (1.0 / (PUSH_OFF_FULL - PUSH_OFF_START))).apply(smoothstep)
    d = d_foot + w * (normative - d_leg)
    q = (d * d - r * r - h * h) * recip(r * h) * 0.5
    # Where the leg asks for more than the toes can give (turns, starts), the ankle stops
    # short smoothly: the cosine is softly kept off ±1.
    sign = np.sign(np.sin(gamma.v + beta.v))  # the branch of the flat-toed foot
    q = soft_limit(q * -sign, MAX_ROLL_COS) * -sign
    phi = arccos(q) * sign - beta
    toe = gamma - phi
    # The toes roll heel-up only (never into the floor): a smooth minimum of the roll and 0.
    eps = np.deg2rad(ROLL_SMOOTH_DEG)
    return (toe - sqrt(toe * toe + eps * eps)) * 0.5 + 0.5 * eps

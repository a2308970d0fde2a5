"""Thighs and shanks: sagittal pitch curves of a normal gait cycle, and the leg chain.

Pitch θ is the rotation about the segment's Y axis (right); positive swings the distal end
forward (docs/conventions.md). Over a gait cycle (0 = initial contact) the thigh goes from
about +25° at initial contact to about −10° at toe off (60 % of the cycle) and back; the knee
flexes about 18° in loading response and peaks at about 60° in swing; the shank pitch is
``thigh − knee flexion`` exactly (so the truth's knee angle is their difference).

Key points are typical adult values (after Winter's normative sagittal kinematics) read at a
dozen phases; the curves are the first ten harmonics of a periodic spline through them.
Their oscillation around the cycle mean scales with the stride length (thigh with the square
root of stride/1.25 m, the knee with its 0.3 power), and with the gait amplitude (start,
stop, turns).

The leg chain: hip joint (pelvis ± half the hip width) → thigh (length ``THIGH_LENGTH_M``)
→ knee → shank, with no roll; its yaw is :meth:`.gait.Gait.leg_yaw`. Each heel strike shakes
the sensors briefly (:mod:`.impacts`). With ``leg_model="planted"`` (the default) the angles
are solved from the planted feet (:mod:`.leg_chain`); with ``"hanging"`` the chain hangs from
the prescribed pelvis path on the normative curves, so the shank's lower end is not planted
in stance: it slides backwards by a few decimetres per second (the feet, modelled on their own
in :mod:`.feet`, are planted).
"""

from __future__ import annotations

import numpy as np

from gaitscope.simulate.body.curves import FourierCurve
from gaitscope.simulate.body.gait import Gait
from gaitscope.simulate.body.gait_constants import (
    FREEZE_TREMBLE_DEG,
    FREEZE_TREMBLE_HZ,
    REFERENCE_STRIDE_M,
    side_sign,
)
from gaitscope.simulate.body.impacts import impact_offset, with_offset
from gaitscope.simulate.body.jets import Jet
from gaitscope.simulate.body.kinematics import UnitKinematics, from_euler
from gaitscope.simulate.body.rotations import Motion, attach, euler_motion

#: Thigh pitch (°) over the gait cycle.
THIGH_PITCH = FourierCurve.through(
    [
        (0.00, 25.0), (0.10, 23.0), (0.20, 16.0), (0.30, 7.0), (0.40, -1.0), (0.50, -9.0),
        (0.55, -11.0), (0.60, -10.0), (0.65, -6.0), (0.72, 4.0), (0.80, 17.0), (0.87, 25.0),
        (0.93, 27.0), (0.97, 26.0),
    ]
)  # fmt: skip
#: Knee flexion (°) over the gait cycle.
KNEE_FLEXION = FourierCurve.through(
    [
        (0.00, 3.0), (0.05, 10.0), (0.14, 18.0), (0.25, 13.0), (0.38, 6.0), (0.45, 7.0),
        (0.50, 10.0), (0.55, 19.0), (0.60, 34.0), (0.65, 50.0), (0.72, 60.0), (0.78, 55.0),
        (0.85, 38.0), (0.92, 16.0), (0.97, 4.0),
    ]
)  # fmt: skip
#: Standing pose (°).
STAND_THIGH_DEG = 3.0
STAND_KNEE_DEG = 4.0
#: Thigh length, hip to knee (m).
THIGH_LENGTH_M = 0.43
#: Sensor positions in segment axes (m): thigh unit from the hip, shank unit from the knee,
#: on the lateral side (Y is multiplied by the side's sign).
THIGH_SENSOR_M = np.array([0.04, 0.07, 0.22])
SHANK_SENSOR_M = np.array([0.03, 0.05, 0.16])


def _curve_scales(gait: Gait) -> tuple[float, float]:
    ratio = gait.settings.stride_m / REFERENCE_STRIDE_M
    thigh = float(np.clip(np.sqrt(ratio), 0.6, 1.25))
    return thigh, thigh**0.6


def leg_angles(gait: Gait, side: str) -> tuple[Jet, Jet]:
    """Thigh pitch and knee flexion jets (rad) of one leg, by the walk's ``leg_model``."""
    return gait.cached(("leg_angles", side), lambda: _leg_angles(gait, side))


def hanging_leg_angles(gait: Gait, side: str) -> tuple[Jet, Jet]:
    """The normative thigh pitch and knee flexion curves (rad), without the freeze tremble."""
    return gait.cached(("hanging_leg_angles", side), lambda: _hanging(gait, side))


def _hanging(gait: Gait, side: str, tremble: bool = False) -> tuple[Jet, Jet]:
    thigh_scale, knee_scale = _curve_scales(gait)
    phase = gait.leg_phase(side)
    thigh = phase.apply(THIGH_PITCH.scaled(thigh_scale))
    knee = phase.apply(KNEE_FLEXION.scaled(knee_scale))
    amp = gait.amplitude
    thigh = (thigh - STAND_THIGH_DEG) * amp + STAND_THIGH_DEG
    knee = (knee - STAND_KNEE_DEG) * amp + STAND_KNEE_DEG
    if tremble:
        knee = knee + _tremble_deg(gait, side)
    return thigh * np.deg2rad(1.0), knee * np.deg2rad(1.0)


def _tremble_deg(gait: Gait, side: str) -> Jet:
    """Freezing: the knees tremble in place (the two legs in antiphase), degrees."""
    offset = 0.0 if side == "right" else 0.5
    wave = ((Jet.time(gait.time) * FREEZE_TREMBLE_HZ + offset) * (2.0 * np.pi)).sin()
    return gait.plan.freezing(gait.time) * wave * FREEZE_TREMBLE_DEG


def _leg_angles(gait: Gait, side: str) -> tuple[Jet, Jet]:
    if gait.settings.leg_model != "planted":
        return _hanging(gait, side, tremble=bool(gait.plan.stops))
    from gaitscope.simulate.body.leg_chain import planted_leg_angles

    thigh, knee = planted_leg_angles(gait, side)
    if gait.plan.stops:
        knee = knee + _tremble_deg(gait, side) * np.deg2rad(1.0)
    return thigh, knee


def _lever(base: np.ndarray, side: str) -> np.ndarray:
    return base * np.array([1.0, side_sign(side), 1.0])


def _thigh_motion(gait: Gait, side: str) -> Motion:
    thigh, _ = leg_angles(gait, side)
    zero = Jet.constant(np.zeros_like(thigh.v))
    return gait.cached(
        ("thigh_motion", side), lambda: euler_motion(gait.leg_yaw(side), thigh, zero)
    )


def thigh_kinematics(gait: Gait, side: str, impact_g: float = 0.0) -> UnitKinematics:
    """The thigh unit of one leg (``impact_g``: heel-strike shock at the shank, g)."""
    thigh, knee = leg_angles(gait, side)
    zero = Jet.constant(np.zeros_like(thigh.v))
    motion = _thigh_motion(gait, side)
    lever = with_offset(_lever(THIGH_SENSOR_M, side), impact_offset(gait, side, "thigh", impact_g))
    sensor = attach(gait.hip(side), motion, lever)
    return from_euler(gait.leg_yaw(side), thigh, zero, sensor, motion, knee_flexion=knee.v)


def shank_kinematics(gait: Gait, side: str, impact_g: float = 0.0) -> UnitKinematics:
    """The shank unit of one leg (shank pitch = thigh pitch − knee flexion; ``impact_g``:
    peak heel-strike shock, g)."""
    thigh, knee = leg_angles(gait, side)
    shank = thigh - knee
    zero = Jet.constant(np.zeros_like(thigh.v))
    knee_joint = attach(
        gait.hip(side), _thigh_motion(gait, side), np.array([0.0, 0.0, THIGH_LENGTH_M])
    )
    motion = euler_motion(gait.leg_yaw(side), shank, zero)
    lever = with_offset(_lever(SHANK_SENSOR_M, side), impact_offset(gait, side, "shank", impact_g))
    sensor = attach(knee_joint, motion, lever)
    return from_euler(gait.leg_yaw(side), shank, zero, sensor, motion, knee_flexion=knee.v)

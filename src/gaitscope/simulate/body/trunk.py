"""The trunk: forward lean, sway in roll and pitch, rotation in yaw, and the walking turns.

The trunk rotates about the pelvis point (the lumbar pivot). The upper trunk (the shoulders
and arms hang from it) has the angles (ZYX, rad):

* yaw ψ = walking heading (with its 180° turns) + trunk rotation, ±``ROTATION_DEG`` at
  stride frequency;
* pitch θ = −lean (a forward lean tips the body's Z axis backwards, i.e. negative pitch)
  + ±``PITCH_SWAY_DEG`` at step frequency (two oscillations per stride);
* roll φ = sway towards the stance leg at stride frequency (positive roll = leaning right,
  largest at right mid-stance) ±``ROLL_SWAY_DEG``, plus a small step-frequency harmonic.

Medio-lateral sway is physically at stride frequency (the body leans over the right foot,
then over the left); antero-posterior sway at step frequency.

The trunk unit, worn on the lower back, follows the pelvis instead: the same pitch, but its
roll is the pelvic obliquity, the pelvis dropping on the swing side in single support (the
stance leg's hip abductors let it sag, Trendelenburg-like) while the upper trunk leans over
the stance leg (the lumbar spine bends between them), and its yaw turns against the upper
trunk's rotation::

    φ_lb = −(OBLIQUITY_DEG·sin θ + OBLIQUITY_THIRD_DEG·sin 3θ),  θ = 2π(phase − OBLIQUITY_PHASE)
    ψ_lb = heading − LOWER_BACK_ROTATION_DEG·sin 2π(phase − LOWER_BACK_ROTATION_PHASE)

The roll is negative (left side down) from early right single support to early left single
support: a rounded square wave, the pelvis rolling over to the swing side in the 0.15 s or so
after each contact and staying there until the next one. The lower back turns left (negative
yaw rate) from 0.17 of the cycle after a left contact to 0.17 after a right one, then right,
facing the heading 0.08 of the cycle before each contact. Both are the mean cycle of the
UNISS-UNIGE elderly lower backs (S001–S004, strides from the walkway's right contacts,
benchmarks/sim_trunk_roll.py): roll's first harmonic 3.3° crossing zero at 0.148 of the cycle
(subjects 2.0–4.5°, 0.11–0.18), its third 1.3° (0.8–1.7°; a third of the first is taken, as in
a square wave); yaw's
first harmonic 2.4° (median; subjects 1.8–3.9°) crossing zero at −0.08 (S001–S003 −0.13 to
−0.07; S004 +0.18). A symmetric gait has no even harmonics (half a cycle later the pelvis is
the mirror image). The hips do not follow the lower back: they keep the pelvic rotation of
:mod:`.gait` and no obliquity (the legs have no ab/adduction).
"""

from __future__ import annotations

import numpy as np

from gaitscope.simulate.body.gait import Gait
from gaitscope.simulate.body.jets import Jet
from gaitscope.simulate.body.kinematics import UnitKinematics, from_euler
from gaitscope.simulate.body.rotations import Motion, attach, euler_motion

ROTATION_DEG = 3.0
PITCH_SWAY_DEG = 1.5
ROLL_SWAY_DEG = 3.0
ROLL_STEP_HARMONIC_DEG = 0.5
#: Sensor box on the lower back, from the pelvis point in trunk axes (m).
TRUNK_SENSOR_M = np.array([-0.08, 0.0, -0.20])
#: Shoulder joints from the pelvis point in trunk axes (m); Y is multiplied by the side's sign.
SHOULDER_M = np.array([0.0, 0.18, -0.45])
#: Pelvic obliquity (the lower back's roll): first and third harmonics (°), and the phase of
#: the gait cycle (from the right initial contact) where it crosses zero towards the left.
OBLIQUITY_DEG = 3.3
OBLIQUITY_THIRD_DEG = 1.1
OBLIQUITY_PHASE = 0.15
#: The lower back's rotation (°) and the phase where it crosses zero turning left.
LOWER_BACK_ROTATION_DEG = 2.4
LOWER_BACK_ROTATION_PHASE = -0.08


def trunk_angles(gait: Gait, lean_deg: float) -> tuple[Jet, Jet, Jet]:
    """Yaw, pitch and roll jets (rad) of the trunk; ``lean_deg`` forward lean (°)."""
    return gait.cached(("trunk_angles", lean_deg), lambda: _trunk_angles(gait, lean_deg))


def _trunk_angles(gait: Gait, lean_deg: float) -> tuple[Jet, Jet, Jet]:
    amp = gait.amplitude
    cycle = gait.phase * (2.0 * np.pi)
    deg = np.deg2rad(1.0)
    yaw = gait.heading + amp * cycle.sin() * (ROTATION_DEG * deg)
    pitch = amp * (cycle * 2.0 + 0.3).cos() * (PITCH_SWAY_DEG * deg) - lean_deg * deg
    roll = amp * (cycle.sin() * ROLL_SWAY_DEG + (cycle * 2.0).sin() * ROLL_STEP_HARMONIC_DEG) * deg
    return yaw, pitch, roll


def trunk_motion(gait: Gait, lean_deg: float) -> Motion:
    """Orientation, body rate and angular acceleration of the trunk."""
    return gait.cached(
        ("trunk_motion", lean_deg), lambda: euler_motion(*trunk_angles(gait, lean_deg))
    )


def lower_back_yaw_roll(gait: Gait) -> tuple[Jet, Jet]:
    """Yaw and roll (rad) of the lower back (see the module docstring)."""
    deg = np.deg2rad(1.0)
    theta = (gait.phase - OBLIQUITY_PHASE) * (2.0 * np.pi)
    sway = theta.sin() * OBLIQUITY_DEG + (theta * 3.0).sin() * OBLIQUITY_THIRD_DEG
    turn = ((gait.phase - LOWER_BACK_ROTATION_PHASE) * (2.0 * np.pi)).sin()
    yaw = gait.heading - gait.amplitude * turn * (LOWER_BACK_ROTATION_DEG * deg)
    return yaw, gait.amplitude * sway * -deg


def trunk_kinematics(gait: Gait, lean_deg: float) -> UnitKinematics:
    """The trunk unit, on the lower back: the trunk's pitch, the lower back's yaw and roll."""
    _, pitch, _ = trunk_angles(gait, lean_deg)
    yaw, roll = lower_back_yaw_roll(gait)
    motion = euler_motion(yaw, pitch, roll)
    sensor = attach(gait.pelvis, motion, TRUNK_SENSOR_M)
    return from_euler(yaw, pitch, roll, sensor, motion)


def shoulder(gait: Gait, lean_deg: float, side_sign: float) -> Jet:
    """(N, 3) position jet of one shoulder joint (NED, m)."""
    lever = SHOULDER_M * np.array([1.0, side_sign, 1.0])
    return attach(gait.pelvis, trunk_motion(gait, lean_deg), lever)

"""Imports every built-in gait algorithm module so that each registers itself (in app order)."""

# ruff: noqa: I001  (the import order is the order the app lists the algorithms in)

from gaitscope.gait.events import shank_gyro
from gaitscope.gait.events import trunk_acc
from gaitscope.gait.turns import trunk_turns
from gaitscope.gait.bouts import walking
from gaitscope.gait.parameters import temporal
from gaitscope.gait.parameters import shank_stride_length
from gaitscope.gait.parameters import pendulum_step_length
from gaitscope.gait.parameters import leg_angles
from gaitscope.gait.parameters import arm_swing
from gaitscope.gait.parameters import trunk_sway
from gaitscope.gait.events import foot_imu
from gaitscope.gait.parameters import foot_trajectory
from gaitscope.gait.events import pressure_insole
from gaitscope.gait.turns import foot_heading
from gaitscope.gait.turns import stride_rhythm
from gaitscope.gait.parameters import pressure_loading
from gaitscope.gait.episodes import freezing
from gaitscope.gait.episodes import freeze_index

#: The modules in app order: the registry lists their algorithms in this order whichever
#: module was imported first.
MODULES = (
    shank_gyro, trunk_acc, trunk_turns, walking, temporal, shank_stride_length,
    pendulum_step_length, leg_angles, arm_swing, trunk_sway, foot_imu, foot_trajectory,
    pressure_insole, foot_heading, stride_rhythm, pressure_loading, freezing, freeze_index,
)  # fmt: skip

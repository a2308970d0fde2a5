"""Imports every built-in algorithm module so that each registers itself (in GUI order)."""

# ruff: noqa: I001  (the import order is the order the GUI lists the algorithms in)

from gaitscope.orientation import (  # noqa: F401
    _acc,
    _gyro,
    _int,
    _hpf,
    _kf,
    _gated_kf,
    _mag,
    _double_kf,
    _ekf,
    _kf3,
    _madgwick,
    _mahony,
    _complementary,
    _vqf,
    _vqf_magref,
)

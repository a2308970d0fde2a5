"""Jet helpers of the planted leg model: the functions its inverse kinematics needs (square
root, arccos, atan2, a soft reach limit) and the projection into a leg's sagittal plane."""

from __future__ import annotations

import numpy as np

from gaitscope.simulate.body.gait import Gait
from gaitscope.simulate.body.jets import Jet

#: The knee never straightens beyond this flexion (°): the reach is softly limited.
MIN_KNEE_DEG = 4.0
#: Share of the full reach below which the soft limit does not act.
SOFT_START = 0.97


def scalar(v: Jet, k: int) -> Jet:
    return Jet(v.v[:, k], v.d1[:, k], v.d2[:, k])


def sqrt(x: Jet) -> Jet:
    f = np.sqrt(np.maximum(x.v, 1e-12))
    return x.compose(f, 0.5 / f, -0.25 / f**3)


def arccos(c: Jet) -> Jet:
    cc = np.clip(c.v, -1.0 + 1e-12, 1.0 - 1e-12)
    q = 1.0 - cc * cc
    return c.compose(np.arccos(cc), -1.0 / np.sqrt(q), -cc / q**1.5)


def atan2(y: Jet, x: Jet) -> Jet:
    r2 = x.v * x.v + y.v * y.v
    num = x.v * y.d1 - y.v * x.d1
    d1 = num / r2
    dnum = x.v * y.d2 - y.v * x.d2
    dr2 = 2.0 * (x.v * x.d1 + y.v * y.d1)
    return Jet(np.arctan2(y.v, x.v), d1, (dnum * r2 - num * dr2) / (r2 * r2))


def soft_limit(d: Jet, d_max: float) -> Jet:
    """``d`` unchanged below ``SOFT_START·d_max``, approaching ``d_max`` smoothly above (C∞
    join: value, slope 1 and curvature 0 match)."""
    u0 = SOFT_START
    w = 1.0 - u0
    x = (d.v / d_max - u0) / w
    t = np.tanh(np.maximum(x, 0.0))
    above = x > 0.0
    f = np.where(above, (u0 + w * t) * d_max, d.v)
    df = np.where(above, 1.0 - t * t, 1.0)
    ddf = np.where(above, -2.0 * t * (1.0 - t * t) / (w * d_max), 0.0)
    return d.compose(f, df, ddf)


def leg_plane(gait: Gait, side: str, hip: Jet, point: Jet) -> tuple[Jet, Jet]:
    """Forward and downward components (m) of ``point − hip`` in the frame of one leg's yaw
    (:meth:`Gait.leg_yaw`)."""
    rel = point - hip
    psi = gait.leg_yaw(side)
    fwd = scalar(rel, 0) * psi.cos() + scalar(rel, 1) * psi.sin()
    return fwd, scalar(rel, 2)

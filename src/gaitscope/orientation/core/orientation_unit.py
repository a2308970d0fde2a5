"""Unit-level runner of the 3-D algorithms: lab units in, SI to the estimator, angles out."""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

from gaitscope.constants import STANDARD_GRAVITY
from gaitscope.orientation._registry import AlgorithmInfo, UnitRunner, get_algorithm
from gaitscope.orientation.core.angle_unit import need
from gaitscope.orientation.core.signals import Orientation, SegmentOrientation, SegmentSignals
from gaitscope.params import ParamSpec

DEG = math.pi / 180.0


def to_segment_orientation(
    name: str, signals: SegmentSignals, params: dict[str, Any], result: Orientation
) -> SegmentOrientation:
    """Wrap an :class:`Orientation` as the unit-level result (angles in NED ZYX degrees)."""
    angles = result.body_angles_deg
    return SegmentOrientation(
        algorithm=name,
        angles={k: angles[k] for k in ("yaw", "pitch", "roll")},
        quat=result.quat,
        frame=result.frame,
        extra=dict(result.extra),
        flags=dict(result.flags),
        params=dict(params),
        segment=signals.segment,
        fs=signals.fs,
    )


def orientation_runner(name: str) -> UnitRunner:
    """The ``apply`` of a registered 3-D algorithm whose ``estimate`` takes SI arrays."""

    def run(signals: SegmentSignals, params: dict[str, Any]) -> SegmentOrientation:
        need(name, signals, "acc", ("x", "y", "z"))
        need(name, signals, "gyr", ("x", "y", "z"))
        info = get_algorithm(name)
        assert info.estimate is not None
        mag = signals.vector("mag") if signals.has("mag", ("x", "y", "z")) else None
        gyr = signals.vector("gyr")  # new arrays: converted in place, no second copy
        gyr *= DEG
        acc = signals.vector("acc")
        acc *= STANDARD_GRAVITY
        result = info.estimate(
            gyr,
            acc,
            mag,
            signals.fs,
            signals.frame,
            params,
        )
        return to_segment_orientation(name, signals, params, result)

    run.__name__ = f"_apply_{name}"
    run.__doc__ = f"Run {name!r} on one unit (acc g → m/s², gyr °/s → rad/s)."
    return run


def orientation_algorithm(
    *,
    name: str,
    label: str,
    params: tuple[ParamSpec, ...],
    help: str,
    estimate: Callable[..., Any],
    outputs: tuple[str, ...] = ("yaw", "pitch", "roll"),
    offline: bool = False,
    apply: UnitRunner | None = None,
) -> AlgorithmInfo:
    """The :class:`AlgorithmInfo` of a 3-D filter that takes acc + gyr (+ optional mag) in SI.

    Every such filter shares its inputs, its 3-D kind and its unit-level runner
    (:func:`orientation_runner`, unless it gives its own ``apply``: the EKF reads a unit's
    calibrated columns in place); only its name, label, parameters, help and ``estimate``
    differ.
    """
    return AlgorithmInfo(
        name=name,
        label=label,
        kind="orientation",
        requires=("acc", "gyr"),
        optional=("mag",),
        params=params,
        outputs=outputs,
        help=help,
        estimate=estimate,
        offline=offline,
        apply=orientation_runner(name) if apply is None else apply,
    )

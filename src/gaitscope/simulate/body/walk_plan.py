"""The walk's schedule (:class:`WalkPlan`, :func:`plan_walk`): walking settings, start and
stop, standing pauses and freezes, 180° turns, the phase and the walking path on a fine grid —
everything :func:`gaitscope.simulate.body.gait.evaluate_gait` evaluates on a recording's
time grid (see :mod:`gaitscope.simulate.body.gait` for the model)."""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cached_property
from typing import TypeVar

import numpy as np
from numpy.typing import NDArray
from scipy.interpolate import CubicHermiteSpline

from gaitscope.simulate.body.curves import bump, smoothstep
from gaitscope.simulate.body.gait_constants import (
    EVENT_PHASES,
    FOOT_HALF_WIDTH_M,
    HEEL_AHEAD,
    PLANTED_HEEL_AHEAD,
    RAMP_S,
    TURN_AMPLITUDE_DROP,
    TURN_SPEED_RATIO,
    side_phase_offset,
    side_sign,
)
from gaitscope.simulate.body.jets import FloatArray, Jet

T = TypeVar("T")
#: Grid step (s) of the numerical integration of the walking path (positions only).
_PATH_STEP_S = 0.005


@dataclass(frozen=True)
class GaitSettings:
    """Walking parameters (validated values of the simulation parameters).

    Attributes
    ----------
    cadence_spm
        Steps per minute.
    speed_m_s
        Straight walking speed (m/s).
    walkway_m
        Straight distance walked between turns (m).
    turn_s
        Duration of a 180° turn (s).
    stand_start_s, stand_end_s
        Standing still before walking and after stopping (s).
    stride_cv
        Coefficient of variation of the phase rate (stride-to-stride variability).
    pauses, pause_s
        Number and duration (s) of standing pauses during the walk.
    freezes, freeze_s
        Number and duration (s) of freezing-of-gait episodes.
    leg_model
        ``planted`` (the default): the legs stand on the planted feet and the pelvis height
        follows them (:mod:`.leg_chain`); ``hanging``: they hang from the prescribed pelvis path
        on the normative angle curves (the shanks' lower ends slide in stance).
    """

    cadence_spm: float = 105.0
    speed_m_s: float = 1.1
    walkway_m: float = 10.0
    turn_s: float = 2.5
    stand_start_s: float = 5.0
    stand_end_s: float = 3.0
    stride_cv: float = 0.02
    pauses: int = 0
    pause_s: float = 4.0
    freezes: int = 0
    freeze_s: float = 3.0
    leg_model: str = "planted"

    @property
    def stride_hz(self) -> float:
        """Stride frequency (Hz): two steps per stride."""
        return self.cadence_spm / 120.0

    @property
    def stride_m(self) -> float:
        """Straight-walking stride length (m)."""
        return self.speed_m_s / self.stride_hz


@dataclass(frozen=True)
class Turn:
    """A 180° turn: start time (s) and direction (+1 right / clockwise, −1 left)."""

    start_s: float
    direction: int


@dataclass(frozen=True)
class Stop:
    """A stop during the walk: a standing ``pause`` or a ``freeze`` (legs trembling in place).

    The gait envelope falls from 1 to 0 over ``RAMP_S`` from ``start_s``, stays 0 for
    ``duration_s`` and rises back over ``RAMP_S``: the walker is below half speed from
    ``start_s + RAMP_S/2`` for ``duration_s + RAMP_S`` seconds.
    """

    start_s: float
    duration_s: float
    kind: str

    @property
    def end_s(self) -> float:
        """When the envelope starts rising again (s)."""
        return self.start_s + RAMP_S + self.duration_s

    def dip(self, t: FloatArray) -> Jet:
        """0 outside the stop, 1 while standing, C² ramps between."""
        tj = Jet.time(t)
        down = ((tj - self.start_s) * (1.0 / RAMP_S)).apply(smoothstep)
        up = ((tj - self.end_s) * (1.0 / RAMP_S)).apply(smoothstep)
        return down - up


@dataclass(frozen=True)
class WalkPlan:
    """The walking schedule; every quantity can be evaluated at any time.

    Attributes
    ----------
    settings
        The walking parameters.
    walk_start_s, walk_stop_s
        Start of the envelope's ramp-up and end of its ramp-down (s).
    turns
        The turns, in time order.
    stops
        Pauses and freezes, in time order (none overlaps a turn).
    heading0_rad
        Initial walking direction (NED yaw, rad).
    waves
        (3, K) frequency (Hz), phase (rad) and rate amplitude (cycles/s) of the slow
        modulations of the gait phase rate.
    path_time, path_xy, path_phase
        Fine grid (s) on which the centreline (m) and the right-leg phase are tabulated.
    """

    settings: GaitSettings
    walk_start_s: float
    walk_stop_s: float
    turns: tuple[Turn, ...]
    heading0_rad: float
    waves: FloatArray
    path_time: FloatArray = field(repr=False)
    path_xy: FloatArray = field(repr=False)
    path_phase: FloatArray = field(repr=False)
    stops: tuple[Stop, ...] = ()
    _event_memo: dict[tuple[str, str], tuple[FloatArray, FloatArray]] = field(
        default_factory=dict, repr=False, compare=False
    )

    # -- analytic time functions ----------------------------------------------------------
    def envelope(self, t: FloatArray) -> Jet:
        """Gait envelope: 0 standing, 1 walking, C² ramps of ``RAMP_S``."""
        tj = Jet.time(t)
        up = ((tj - self.walk_start_s) * (1.0 / RAMP_S)).apply(smoothstep)
        down = ((tj - (self.walk_stop_s - RAMP_S)) * (1.0 / RAMP_S)).apply(smoothstep)
        out = up - down
        for stop in self.stops:
            out = out * (1.0 - stop.dip(t))
        return out

    def freezing(self, t: FloatArray) -> Jet:
        """1 while the walker freezes (legs trembling), 0 otherwise, C² ramps."""
        out = Jet.constant(np.zeros(np.shape(t)))
        for stop in self.stops:
            if stop.kind == "freeze":
                out = out + stop.dip(t)
        return out

    def _turn_progress(self, t: FloatArray) -> tuple[Jet, NDArray[np.intp]]:
        """Normalised time into the latest turn started at ``t`` (jet) and that turn's index
        (−1 before the first turn). Turns never overlap, so only the latest can be active."""
        t = np.asarray(t, dtype=np.float64)
        starts = np.array([turn.start_s for turn in self.turns])
        k = np.searchsorted(starts, t, side="right") - 1
        start = np.where(k >= 0, starts[np.maximum(k, 0)] if starts.size else 0.0, np.inf)
        x = (Jet.time(t) - start) * (1.0 / self.settings.turn_s)
        x = Jet(np.where(k >= 0, x.v, -1.0), x.d1, x.d2)
        return x, k

    def turning(self, t: FloatArray) -> Jet:
        """The current turn's C² bump (1 at the middle of a turn, 0 outside turns)."""
        x, _ = self._turn_progress(t)
        return x.apply(bump)

    def heading(self, t: FloatArray) -> Jet:
        """Walking direction (rad, NED yaw, unwrapped)."""
        x, k = self._turn_progress(t)
        directions = np.array([turn.direction for turn in self.turns], dtype=np.float64)
        done = np.concatenate(([0.0], np.cumsum(directions))) * np.pi  # after j completed turns
        current = np.where(k >= 0, directions[np.maximum(k, 0)] if directions.size else 0.0, 0.0)
        step = x.apply(smoothstep)
        return step * (current * np.pi) + (done[np.maximum(k, 0)] * (k >= 0) + self.heading0_rad)

    def speed(self, t: FloatArray) -> Jet:
        """Centreline walking speed (m/s)."""
        slow = 1.0 - (1.0 - TURN_SPEED_RATIO) * self.turning(t)
        return self.envelope(t) * slow * self.settings.speed_m_s

    def amplitude(self, t: FloatArray) -> Jet:
        """Scale of every gait oscillation: envelope times the turn reduction."""
        return self.envelope(t) * (1.0 - TURN_AMPLITUDE_DROP * self.turning(t))

    def phase(self, t: FloatArray) -> Jet:
        """Right-leg gait phase (cycles); 0 at the start of walking."""
        tau = Jet.time(t) - self.walk_start_s
        out = tau * self.settings.stride_hz
        for nu, rho, rate in self.waves.T:
            w = 2.0 * np.pi * nu
            out = out + ((tau * w + rho).sin() - np.sin(rho)) * (rate / w)
        return out

    # -- tabulated ---------------------------------------------------------------------------
    def centre_at(self, t: FloatArray) -> FloatArray:
        """(len(t), 3) centreline points on the floor at times ``t`` (NED, m)."""
        t = np.asarray(t, dtype=np.float64)
        out = np.zeros((t.shape[0], 3))
        out[:, :2] = self._path_spline(t)
        return out

    @cached_property
    def _path_spline(self) -> CubicHermiteSpline:
        """Cubic Hermite interpolation of the path with its exact velocities."""
        speed, heading = self.speed(self.path_time).v, self.heading(self.path_time).v
        velocity = np.column_stack([speed * np.cos(heading), speed * np.sin(heading)])
        return CubicHermiteSpline(self.path_time, self.path_xy, velocity)

    def time_of_phase(self, phase: FloatArray) -> FloatArray:
        """Times (s) at which the right-leg phase takes the values ``phase`` (cycles)."""
        return np.interp(phase, self.path_phase, self.path_time)

    def event_times(self, side: str, event: str, *, min_envelope: float = 0.5) -> FloatArray:
        """Times (s) of one event of one leg where the envelope is at least ``min_envelope``.

        The event happens when the leg's phase ``φ + offset(side)`` equals ``k + phase(event)``.
        """
        key = (side, event)
        if key not in self._event_memo:
            self._event_memo[key] = self._events(side, event)
        t, envelope = self._event_memo[key]
        return t[envelope >= min_envelope]

    def _events(self, side: str, event: str) -> tuple[FloatArray, FloatArray]:
        """Every occurrence of an event over the tabulated range, and the envelope there."""
        shift = EVENT_PHASES[event] - side_phase_offset(side)
        lo, hi = self.path_phase[0], self.path_phase[-1]
        k = np.arange(np.ceil(lo - shift), np.floor(hi - shift) + 1)
        t = self.time_of_phase(k + shift)
        return t, self.envelope(t).v

    def landing_points(self, side: str, cycles: NDArray[np.int64]) -> tuple[FloatArray, FloatArray]:
        """Heel contact points (K, 3) on the floor and headings (K,) of leg cycles ``cycles``.

        The heel of cycle ``k`` lands when the leg's phase equals ``k``, beside the centreline
        (``±FOOT_HALF_WIDTH_M``) and ahead of it by ``HEEL_AHEAD`` (planted legs:
        ``PLANTED_HEEL_AHEAD``) of the current stride length.
        """
        t = self.time_of_phase(cycles.astype(np.float64) - side_phase_offset(side))
        heading = self.heading(t).v
        share = PLANTED_HEEL_AHEAD if self.settings.leg_model == "planted" else HEEL_AHEAD
        ahead = share * self.speed(t).v / self.settings.stride_hz
        ef = np.column_stack([np.cos(heading), np.sin(heading), np.zeros_like(heading)])
        er = np.column_stack([-np.sin(heading), np.cos(heading), np.zeros_like(heading)])
        points = (
            self.centre_at(t) + ef * ahead[:, None] + er * (side_sign(side) * FOOT_HALF_WIDTH_M)
        )
        return points, heading


def _schedule_stops(
    s: GaitSettings, turns: tuple[Turn, ...], start: float, stop: float, rng: np.random.Generator
) -> tuple[tuple[Stop, ...], tuple[Turn, ...]]:
    """Pauses and freezes in the middle of straights (evenly spread, in random order), and the
    turns delayed by the time each stop costs (so the walkway keeps its length)."""
    kinds = ["pause"] * s.pauses + ["freeze"] * s.freezes
    if not kinds:
        return (), turns
    kinds = [kinds[i] for i in rng.permutation(len(kinds))]
    bounds = [start + RAMP_S, *[x for t in turns for x in (t.start_s, t.start_s + s.turn_s)]]
    bounds.append(stop - RAMP_S)
    straights = list(zip(bounds[::2], bounds[1::2], strict=True))
    stops: list[Stop] = []
    shifted = list(turns)
    used: set[int] = set()
    for k, kind in enumerate(kinds):
        duration = s.pause_s if kind == "pause" else s.freeze_s
        lost = duration + RAMP_S
        first = int((k + 0.5) * len(straights) / len(kinds)) % len(straights)
        order = [*range(first, len(straights)), *range(first - 1, -1, -1)]
        for j in (j for j in order if j not in used):
            a, b = straights[j]
            if b - a < lost + 2 * RAMP_S + 1.0:
                continue
            delay = sum(x.duration_s + RAMP_S for x in stops if x.start_s < a)
            begin = 0.5 * (a + b) + delay - 0.5 * lost - RAMP_S
            if begin + lost + 2 * RAMP_S > stop - RAMP_S + delay:
                continue
            stops.append(Stop(begin, duration, kind))
            used.add(j)
            shifted = [
                Turn(t.start_s + lost, t.direction) if t.start_s > begin else t for t in shifted
            ]
            break
    shifted = [t for t in shifted if t.start_s + s.turn_s <= stop - RAMP_S]
    return tuple(sorted(stops, key=lambda x: x.start_s)), tuple(shifted)


def _schedule_turns(s: GaitSettings, start: float, stop: float) -> tuple[Turn, ...]:
    """Turn start times: a turn begins each time the walkway's length has been walked."""
    probe = WalkPlan(
        s, start, stop, (), 0.0, np.zeros((3, 0)), np.zeros(1), np.zeros((1, 2)), np.zeros(1)
    )
    tf = np.arange(start, stop, _PATH_STEP_S)
    if tf.shape[0] < 2:
        return ()
    v = s.speed_m_s * probe.envelope(tf).v
    dist = np.concatenate(([0.0], np.cumsum(0.5 * (v[1:] + v[:-1]) * _PATH_STEP_S)))
    turns: list[Turn] = []
    if dist[-1] < s.walkway_m:
        return ()
    t_turn = float(np.interp(s.walkway_m, dist, tf))
    direction = 1
    while t_turn + s.turn_s <= stop - RAMP_S:
        turns.append(Turn(t_turn, direction))
        direction = -direction
        t_turn = t_turn + s.turn_s + s.walkway_m / s.speed_m_s
    return tuple(turns)


def plan_walk(
    settings: GaitSettings,
    walk_start_s: float,
    walk_stop_s: float,
    t_range: tuple[float, float],
    rng: np.random.Generator,
    heading0_rad: float = 0.0,
) -> WalkPlan:
    """Schedule the walk and tabulate its path and phase over ``t_range`` (s).

    Parameters
    ----------
    settings
        Walking parameters.
    walk_start_s, walk_stop_s
        When the envelope leaves 0 and when it is back at 0 (s).
    t_range
        The recording's first and last sample time (s).
    rng
        Random generator for the stride-to-stride variability.
    heading0_rad
        Initial walking direction (NED yaw, rad).
    """
    s = settings
    n_waves = 4
    waves = np.vstack(
        [
            rng.uniform(0.04, 0.3, n_waves),
            rng.uniform(0.0, 2.0 * np.pi, n_waves),
            np.full(n_waves, s.stride_cv * s.stride_hz * np.sqrt(2.0 / n_waves)),
        ]
    )
    turns = _schedule_turns(s, walk_start_s, walk_stop_s)
    stops, turns = _schedule_stops(s, turns, walk_start_s, walk_stop_s, rng)
    lo = min(t_range[0], walk_start_s) - 2.0 / s.stride_hz
    hi = max(t_range[1], walk_stop_s) + 2.0 / s.stride_hz
    tf = np.arange(lo, hi + _PATH_STEP_S, _PATH_STEP_S)
    plan = WalkPlan(
        s, walk_start_s, walk_stop_s, turns, heading0_rad, waves, tf, np.zeros((1, 2)),
        np.zeros(1), stops,
    )  # fmt: skip
    speed, heading = plan.speed(tf).v, plan.heading(tf).v
    vx, vy = speed * np.cos(heading), speed * np.sin(heading)
    xy = np.zeros((tf.shape[0], 2))
    xy[1:, 0] = np.cumsum(0.5 * (vx[1:] + vx[:-1]) * _PATH_STEP_S)
    xy[1:, 1] = np.cumsum(0.5 * (vy[1:] + vy[:-1]) * _PATH_STEP_S)
    return WalkPlan(
        s, walk_start_s, walk_stop_s, turns, heading0_rad, waves, tf, xy, plan.phase(tf).v, stops
    )

"""``analyse``: events per unit → strides per side → bouts and turns → parameters → summary."""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping
from concurrent.futures import Executor, ThreadPoolExecutor
from typing import TYPE_CHECKING, Any

import numpy as np
from numba import njit

from gaitscope._threads import InlineExecutor, max_threads
from gaitscope._words import counted
from gaitscope.exceptions import GaitScopeError
from gaitscope.gait._absent import estimate, lacks_its_units
from gaitscope.gait._bout_rows import apply_bouts
from gaitscope.gait._config import GaitConfig, GaitPlan, plan_of_mapping
from gaitscope.gait._dropped import dropped_note
from gaitscope.gait._inputs import units_from_result
from gaitscope.gait._pool import SHARED_WORKERS, Job, shared_pool, submit
from gaitscope.gait._registry import GaitAlgorithmInfo
from gaitscope.gait._result import GaitResult, ParameterInfo
from gaitscope.gait._step_notes import no_bout_note, step_notes
from gaitscope.gait._strides import build_strides, choose_sources, resolve_coinciding_swings
from gaitscope.gait._summary import summarise
from gaitscope.gait._table import Table
from gaitscope.gait._tables import (
    bouts_table,
    episodes_table,
    events_table,
    overall_table,
    turns_table,
)
from gaitscope.gait._types import (
    SIDES,
    BoutOutput,
    CycleSet,
    Episodes,
    Events,
    GaitContext,
    GaitUnit,
    StepBouts,
    StrideColumn,
    StrideFrame,
    Turn,
)
from gaitscope.gait._value_catalogue import parameter_decimals
from gaitscope.gait.episodes._walked_through import drop_walked_through
from gaitscope.gait.parameters._gravity_held import gravity_not_held
from gaitscope.gait.parameters._plausible import implausible_rate, plausible_turns

if TYPE_CHECKING:
    from gaitscope.pipeline import ProcessingConfig, Result
    from gaitscope.recording import Recording

STRIDE_BASE_COLUMNS: dict[str, tuple[str, str]] = {
    "stride": ("", "Row index, from 0 (the app numbers strides from 1)."),
    "side": ("", "left or right."),
    "bout": ("", "Walking bout index, from 0; -1: in no bout (the app and the report number "
             "bouts from 1)."),
    "source": ("", "Event detector and unit the stride's events come from."),
    "ic_s": ("s", "Initial contact starting the stride."),
    "fc_s": ("s", "Final contact (toe off) inside the stride."),
    "next_ic_s": ("s", "Next initial contact of the same side (end of the stride)."),
    "mid_swing_s": ("s", "Mid-swing inside the stride."),
    "opposite_ic_s": ("s", "The other foot's initial contact inside the stride."),
    "opposite_fc_s": ("s", "The other foot's final contact inside the stride."),
    "turning": ("", "Whether the stride overlaps a turn (excluded from straight-walking "
                "statistics, still measured)."),
    "excluded": ("", "Whether the stride is not measured (its parameters are NaN)."),
    "reason": ("", "Why the stride is excluded (empty when measured)."),
}  # fmt: skip
_BASE_UNITS = {k: u for k, (u, _) in STRIDE_BASE_COLUMNS.items()}
_BASE_DESCRIPTIONS = {k: d for k, (_, d) in STRIDE_BASE_COLUMNS.items()}


#: Below this many samples (summed over the units) the jobs run in the calling thread: each
#: takes well under a millisecond, less than handing it to a worker costs under load.
INLINE_SAMPLES = 100_000


def analyse(
    source: Result | Recording,
    config: GaitConfig | Mapping[str, Any] | None = None,
    *,
    processing: ProcessingConfig | Mapping[str, Any] | None = None,
) -> GaitResult:
    """Gait analysis of a processed recording (or of a recording, processed first).

    Parameters
    ----------
    source
        A :class:`~gaitscope.pipeline.Result` (from :func:`gaitscope.process`), or a
        :class:`~gaitscope.recording.Recording`, which is processed with ``processing``.
    config
        Which gait algorithms run with which parameters (:class:`GaitConfig`, or a mapping
        validated as one); when None, the processing configuration's ``gait`` section
        (registry defaults where it sets nothing), with the device description's ``gait``
        defaults (its mounting) under what the configuration sets.
    processing
        Processing configuration used when ``source`` is a recording.

    Returns
    -------
    GaitResult
        Stride table, events, bouts, turns, summary, cycles, provenance and warnings.

    Raises
    ------
    GaitScopeError
        An invalid configuration, or a recording with fewer than two samples. A recording
        without walking is not an error: its result has no strides and says why.
    """
    from gaitscope.pipeline import Result, process
    from gaitscope.recording import Recording

    if isinstance(source, Recording):
        source = process(source, processing)  # type: ignore[arg-type]
    if not isinstance(source, Result):
        raise GaitScopeError(
            f"gait analysis needs a processed Result or a Recording; got {type(source).__name__}"
        )
    if config is None:
        config = source.plan.gait  # the processing configuration's gait section
    device = source.recording.device
    where = f"device {device.id!r} gait defaults"
    if isinstance(config, GaitConfig):
        cfg = config.with_defaults(dict(device.gait), where) if device.gait else config
        plan = cfg.resolve()
    else:  # a mapping: validated and resolved once per distinct mapping
        plan = plan_of_mapping(config or {}, device.gait, where)
    units = units_from_result(source, plan.orientation)
    return analyse_units(units, plan)


#: The sensors an algorithm requires, in the warnings' words.
SENSOR_WORDS = {"acc": "an accelerometer", "gyr": "a gyroscope", "mag": "a magnetometer",
                "pressure": "pressure cells"}  # fmt: skip


def _run_events(
    units: Mapping[str, GaitUnit], plan: GaitPlan, warnings: list[str], pool: Executor
) -> tuple[dict[tuple[str, str], Events], dict[str, GaitAlgorithmInfo]]:
    """Every event detector on every unit of its segments, in parallel (the kernels release
    the GIL)."""
    jobs: dict[tuple[str, str], Job[Events]] = {}
    infos: dict[str, GaitAlgorithmInfo] = {}
    for unit in units.values():
        lacking = []  # said only when no detector runs on the unit (a pressure-only foot
        # needs no word about its missing gyroscope: its events come from pressure)
        for info, params in plan.events.get(unit.segment, ()):
            missing = [s for s in info.requires if not unit.has(s)]
            if missing and not set(missing) <= set(unit.dropped):  # (a drop is said once)
                needs = " and ".join(SENSOR_WORDS.get(m, m) for m in missing)
                lacking.append(f"{unit.label}: {info.label} need {needs}, which the unit lacks")
            if missing:
                continue
            jobs[(unit.unit, info.name)] = submit(pool, info.run, unit, dict(params))  # type: ignore[arg-type]
            infos[info.name] = info
        if not any(key[0] == unit.unit for key in jobs):
            warnings.extend(lacking)
    events = {key: job.result() for key, job in jobs.items()}
    for ev in events.values():
        warnings.extend(ev.warnings)
    return events, infos


#: Said when no unit can show the walker's turns (no turn detector suits any of them).
TURN_BLIND = (
    "no unit here shows the walker's turns (that needs a trunk unit with a gyroscope, or the "
    "feet's units): turning strides are counted as straight walking"
)


#: Said when no event detector can run because checks left out the sensors they need.
NOTHING_LEFT = (
    "nothing is measured: the checks left out, on every unit, the sensors needed to find steps "
    "(see the notes above), so no stride, step, turn or walking bout could be looked for"
)


#: Said when the configuration disables every walking-bout detector.
BOUTS_NOT_ASSESSED = (
    "walking bouts not assessed (the walking-bout detector is disabled): no walking time, "
    "distance or bout is given, and every stride counts as walking"
)


def _submit_turns(
    units: Mapping[str, GaitUnit], plan: GaitPlan, pool: Executor
) -> list[Job[list[Turn]]]:
    """Each turn detector on the first trunk unit it suits (one with an accelerometer first:
    gravity gives its vertical), or on every foot unit it suits."""
    jobs = []
    for info, params in plan.turns:
        for unit in sorted(units.values(), key=lambda u: not u.has("acc")):
            if not info.applies_to(unit.segment) or not all(unit.has(s) for s in info.requires):
                continue
            jobs.append(submit(pool, info.run, unit, dict(params)))  # type: ignore[arg-type]
            if unit.side not in SIDES:
                break  # a trunk unit sees the walker's turns: the first suitable one is enough
    return jobs


def _submit_episodes(
    units: Mapping[str, GaitUnit], plan: GaitPlan, pool: Executor
) -> list[Job[Episodes]]:
    """Each episode detector on every unit it suits (or once on all of them when it fuses
    units): they need the units alone, so they run beside the event detectors."""
    jobs: list[Job[Episodes]] = []
    for info, params in plan.episodes:
        suited = [
            u for u in units.values()
            if info.applies_to(u.segment) and all(u.has(s) for s in info.requires)
        ]  # fmt: skip
        calls = [suited] if info.multi_unit and suited else suited
        jobs.extend(submit(pool, info.run, arg, dict(params)) for arg in calls)  # type: ignore[arg-type]
    return jobs


def _mark_turning(strides: StrideFrame, turns: list[Turn], units: Mapping[str, GaitUnit]) -> None:
    """Strides overlapping a turn turn; a turn seen by one foot's unit marks that foot's
    strides whose next contact falls inside it (start < next contact <= end: the strides
    whose mid-stance-to-mid-stance heading makes up its angle, not the one whose loading
    phase its last mid-stance ends)."""
    groups: dict[str, list[Turn]] = {}
    for turn in turns:
        side = units[turn.unit].side if turn.unit in units else "center"
        groups.setdefault(side if side in SIDES else "", []).append(turn)
    for side, group in groups.items():
        starts = np.array([t.start_s for t in group])
        ends = np.array([t.end_s for t in group])
        if side:
            nxt = strides.next_ic
            hit = overlaps_any(nxt, nxt, starts, ends) | np.isin(nxt, ends)
            strides.turning[hit & (strides.side == side)] = True
        else:
            strides.turning[overlaps_any(strides.ic, strides.next_ic, starts, ends)] = True


def overlaps_any(
    lo: np.ndarray, hi: np.ndarray, starts: np.ndarray, ends: np.ndarray
) -> np.ndarray:
    """Whether each span ``(lo, hi)`` overlaps some interval ``(starts[j], ends[j])``
    (``lo < ends[j]`` and ``hi > starts[j]``; NaN overlaps nothing): the intervals sorted by
    start, the latest end among those starting before ``hi`` compared with ``lo``."""
    if starts.shape[0] == 0:
        return np.zeros(lo.shape[0], dtype=bool)
    if starts.shape[0] <= FEW_INTERVALS:  # a few turns: every pair, in one numba pass
        return _overlaps_pairwise(
            *(np.ascontiguousarray(v, dtype=np.float64) for v in (lo, hi, starts, ends))
        )
    order = np.argsort(starts, kind="stable")
    reach = np.fmax.accumulate(ends[order])  # NaN ends reach nothing
    k = np.searchsorted(starts[order], hi, side="left")  # intervals starting before hi
    out = (k > 0) & (reach[np.maximum(k - 1, 0)] > lo)
    return np.asarray(out & ~np.isnan(hi))


#: Up to this many intervals :func:`overlaps_any` checks every pair (fewer operations than
#: its sort and search for the few turns of a recording).
FEW_INTERVALS = 16


@njit(cache=True, nogil=True)
def _overlaps_pairwise(
    lo: np.ndarray, hi: np.ndarray, starts: np.ndarray, ends: np.ndarray
) -> np.ndarray:
    """:func:`overlaps_any` by its definition: ``lo < ends[j]`` and ``hi > starts[j]`` for
    some ``j`` (a NaN compares False: it overlaps nothing)."""
    out = np.zeros(lo.shape[0], dtype=np.bool_)
    for i in range(lo.shape[0]):
        for j in range(starts.shape[0]):
            if lo[i] < ends[j] and hi[i] > starts[j]:
                out[i] = True
                break
    return out


#: Whether the walker's turns are only those that overlap walking, clipped to it (False: every
#: turn found, in calibration manoeuvres and standing too, as before issue 14 §6).
WALKING_TURNS_ONLY = True


def walking_turns(turns: list[Turn], strides: StrideFrame, bouts: Any) -> list[Turn]:
    """The turns that overlap walking — a walking bout (``start_s``, ``end_s``) or a measured
    stride (contact to next contact) — each clipped to the walking it overlaps (from the
    first such span's start to the last one's end; its angle and peak rate are the whole
    turn's): a turn in calibration manoeuvres or while standing is no walker's turn."""
    if not turns:
        return []
    hit, first, last = _walking_reach(
        np.array([b.start_s for b in bouts], dtype=np.float64),
        np.array([b.end_s for b in bouts], dtype=np.float64),
        np.ascontiguousarray(strides.ic, dtype=np.float64),
        np.ascontiguousarray(strides.next_ic, dtype=np.float64),
        np.ascontiguousarray(strides.excluded, dtype=np.bool_),
        np.array([t.start_s for t in turns], dtype=np.float64),
        np.array([t.end_s for t in turns], dtype=np.float64),
    )  # fmt: skip
    out = []
    for turn, overlaps, lo, hi in zip(
        turns, hit.tolist(), first.tolist(), last.tolist(), strict=True
    ):
        if not overlaps:
            continue
        start = lo if lo > turn.start_s else turn.start_s  # max(turn.start_s, lo)
        end = hi if hi < turn.end_s else turn.end_s  # min(turn.end_s, hi)
        out.append(
            turn if start is turn.start_s and end is turn.end_s
            else dataclasses.replace(turn, start_s=start, end_s=end)
        )  # fmt: skip
    return out


@njit(cache=True, nogil=True)
def _walking_reach(
    bout_start: np.ndarray, bout_end: np.ndarray, ic: np.ndarray, next_ic: np.ndarray,
    excluded: np.ndarray, start: np.ndarray, end: np.ndarray,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:  # fmt: skip
    """For each turn ``(start[j], end[j])``: whether a walking span overlaps it (a bout, or a
    stride not ``excluded`` from its contact to its next; ``lo < end[j]`` and ``hi > start[j]``,
    a NaN overlapping nothing), and the smallest start and largest end of those that do."""
    n = start.shape[0]
    hit = np.zeros(n, dtype=np.bool_)
    first = np.full(n, np.inf)
    last = np.full(n, -np.inf)
    for j in range(n):
        for k in range(bout_start.shape[0] + ic.shape[0]):
            if k < bout_start.shape[0]:
                lo, hi = bout_start[k], bout_end[k]
            else:
                i = k - bout_start.shape[0]
                if excluded[i]:
                    continue
                lo, hi = ic[i], next_ic[i]
            if lo < end[j] and hi > start[j]:
                hit[j] = True
                first[j] = min(first[j], lo)
                last[j] = max(last[j], hi)
    return hit, first, last


#: Largest gap (s) between two feet's turns of one walker that are one turn when the walker's
#: stride time is unknown (no measured stride): about one stride.
TURN_MERGE_GAP_S = 1.0


def _same_turn(a: Turn, b: Turn, gap_s: float) -> bool:
    """Two feet's turns that are one: one detector, no unit in common (a merged turn holds
    each foot's once), and overlapping, or turning
    the same way less than ``gap_s`` apart (the feet alternate: one foot's last turning
    stride can end before the other's first one starts)."""
    if a.algorithm != b.algorithm or set(a.unit.split("+")) & set(b.unit.split("+")):
        return False  # a unit's next turn is another turn, even after a merge
    if a.start_s < b.end_s and b.start_s < a.end_s:
        return True
    return bool(
        np.sign(a.angle_deg) == np.sign(b.angle_deg)
        and a.start_s < b.end_s + gap_s and b.start_s < a.end_s + gap_s
    )  # fmt: skip


def _union(a: Turn, b: Turn) -> Turn:
    angles = [x for x in (a.angle_deg, b.angle_deg) if np.isfinite(x)]
    units = list(dict.fromkeys(a.unit.split("+") + b.unit.split("+")))
    return Turn(
        min(a.start_s, b.start_s), max(a.end_s, b.end_s),
        float(np.mean(angles)) if angles else float("nan"),
        float(np.fmax(a.peak_rate_dps, b.peak_rate_dps)), "+".join(units), b.algorithm,
    )  # fmt: skip


def walker_turns(
    turns: list[Turn], units: Mapping[str, GaitUnit], gap_s: float = TURN_MERGE_GAP_S
) -> list[Turn]:
    """The walker's turns: the turns one detector found on the two feet's units that are the
    same turn (overlapping, or the same direction less than ``gap_s`` apart: a stride) are one
    turn (their union, the mean of the feet's angles and the larger peak rate)."""
    out: list[Turn] = []
    for turn in sorted(turns, key=lambda t: t.start_s):
        side = units[turn.unit].side if turn.unit in units else "center"
        if side not in SIDES:  # a trunk unit's turn joins none (no pass over the others)
            out.append(turn)
            continue
        for k, seen in enumerate(out):
            first = units.get(seen.unit.split("+")[0])
            if first is not None and first.side in SIDES and _same_turn(seen, turn, gap_s):
                out[k] = _union(seen, turn)
                break
        else:
            out.append(turn)
    return out


def _stride_time_s(strides: StrideFrame) -> float:
    """The median time (s) of the measured strides, :data:`TURN_MERGE_GAP_S` without any."""
    return float(
        _median_duration(
            np.ascontiguousarray(strides.ic, dtype=np.float64),
            np.ascontiguousarray(strides.next_ic, dtype=np.float64),
            np.ascontiguousarray(strides.excluded, dtype=np.bool_), TURN_MERGE_GAP_S,
        )
    )  # fmt: skip


@njit(cache=True, nogil=True)
def _median_duration(
    ic: np.ndarray, next_ic: np.ndarray, excluded: np.ndarray, default: float
) -> float:
    """``np.median`` of the finite ``next_ic - ic`` of the rows not ``excluded`` (the middle
    one sorted, or the two middle ones' sum halved), ``default`` without any."""
    duration = np.empty(ic.shape[0])
    m = 0
    for k in range(ic.shape[0]):
        d = next_ic[k] - ic[k]
        if not excluded[k] and np.isfinite(d):
            duration[m] = d
            m += 1
    if m == 0:
        return default
    duration[:m].sort()
    half = m // 2
    return float(duration[half] if m % 2 else (duration[half - 1] + duration[half]) / 2.0)


def _without_implausible_gyroscopes(units: Mapping[str, GaitUnit]) -> Mapping[str, GaitUnit]:
    """``units`` with every gyroscope whose rates no walking gives, or whose rotation does not
    keep its accelerometer's gravity still (a wrong scale under any rate limit), dropped, the
    reason in its ``dropped`` (its unit's algorithms that need it do not run: no value, not a
    wrong one)."""
    out = dict(units)
    for name, unit in units.items():
        note = implausible_rate(unit.label, dict(unit.gyr) if unit.gyr else None)
        if note is None:
            note = gravity_not_held(unit)
        if note is not None:
            # its orientation integrated the same rates: its angles go too
            dropped = {**unit.dropped, "gyr": note}
            out[name] = dataclasses.replace(unit, gyr=None, angles={}, dropped=dropped)
    return out


def analyse_units(units: Mapping[str, GaitUnit], plan: GaitPlan) -> GaitResult:
    """Gait analysis of prepared :class:`GaitUnit` inputs with a resolved plan (a unit whose
    gyroscope reads rates no walking gives, or disagrees with its accelerometer, has it left
    out: :func:`~gaitscope.gait.parameters._plausible.implausible_rate`,
    :func:`~gaitscope.gait.parameters._gravity_held.gravity_not_held`)."""
    warnings: list[str] = [w for u in units.values() for w in u.warnings]
    units = _without_implausible_gyroscopes(units)
    present = {(u.side, u.segment) for u in units.values()}
    warnings += [
        dropped_note(u, s, why, plan, present)
        for u in units.values()
        for s, why in u.dropped.items()
    ]
    workers = max_threads(4)
    if workers == 1 or sum(u.n_samples for u in units.values()) < INLINE_SAMPLES:
        return _analyse_with(units, plan, warnings, InlineExecutor())
    if workers >= SHARED_WORKERS:  # no thread limit below the shared pool's size
        return _analyse_with(units, plan, warnings, shared_pool())
    with ThreadPoolExecutor(max_workers=workers) as pool:  # a study task's own limit
        return _analyse_with(units, plan, warnings, pool)


def _analyse_with(
    units: Mapping[str, GaitUnit], plan: GaitPlan, warnings: list[str], pool: Executor
) -> GaitResult:
    episode_jobs = _submit_episodes(units, plan, pool)
    turn_jobs = _submit_turns(units, plan, pool)
    events, infos = _run_events(units, plan, warnings, pool)
    turns = sorted((t for job in turn_jobs for t in job.result()), key=lambda t: t.start_s)
    turns, turn_notes = plausible_turns(turns, {k: u.label for k, u in units.items()})
    warnings.extend(turn_notes)
    return _analyse_events(
        units, plan, events, infos, turns, warnings, pool, episode_jobs,
        turn_blind=bool(plan.turns) and not turn_jobs,
    )  # fmt: skip


def _blanked(columns: list[Any], unmeasured: np.ndarray) -> list[np.ndarray]:
    """Each column as a new float64 array, NaN on the ``unmeasured`` rows: the rows of one
    (k, n) array, blanked at once, when every column has the n rows of the mask."""
    n = unmeasured.shape[0]
    if not all((c.shape if type(c) is np.ndarray else np.shape(c)) == (n,) for c in columns):
        out = [np.array(c, dtype=np.float64) for c in columns]
        for v in out:
            v[unmeasured] = np.nan
        return out
    stacked = np.array(columns, dtype=np.float64).reshape(len(columns), n)
    stacked[:, unmeasured] = np.nan
    return list(stacked)


def _not_estimated(col: StrideColumn, info: GaitAlgorithmInfo, ran: bool) -> ParameterInfo:
    """The provenance of a column no estimator measured: ``info`` lacked its units (a shank
    estimator on a recording without shanks), so it names no algorithm and no parameters.
    ``ran``: an estimator of the column whose units are here ran and measured nothing (20 Hz
    feet: the foot trajectory withheld), which its notes say; the lacking unit is not why."""
    segments = " or ".join(sorted(info.segments))
    why = " (see the recording's notes)" if ran else f": no {segments} unit"
    return ParameterInfo(
        col.name, col.label, col.unit, "", {}, f"Not measured{why}.", col.circular,
        col.sides_comparable,
    )  # fmt: skip


#: The segment a freezing detector's units must include for its episodes to cut walking bouts
#: of steps: the configurations validated on Daphnet (VALIDATION.md) all have a shank.
FREEZE_VALIDATED_SEGMENT = "shank"


def _freezes(
    episode_jobs: list[Job[Episodes]], units: Mapping[str, GaitUnit]
) -> tuple[tuple[float, float], ...]:
    """``(start_s, end_s)`` of every freezing-of-gait episode credible without strides
    (waiting for the detectors): the walking bouts of steps whose sides are unknown leave them
    out. Without strides the walked-through check cannot reject a false episode, so only a
    detector run on what it was validated on counts: Daphnet's accelerometers (a shank among
    its units, none with a gyroscope). Its episodes on a trunk alone (never validated; more
    false episodes on UNISS-UNIGE's walkers, and blind to the simulated freezes), or beside
    leg units whose gyroscopes could have given the strides that check them, cut no walking.
    """
    return tuple(
        (e.start_s, e.end_s)
        for job in episode_jobs
        if _validated_freezing(job.result().unit.split("+"), units)
        for e in job.result().episodes
        if e.kind == "freezing"
    )


def _validated_freezing(names: list[str], units: Mapping[str, GaitUnit]) -> bool:
    """Whether the units ``names`` of a freezing detector are the kind it was validated on:
    a shank among them and no gyroscope (accelerometers only, as Daphnet's)."""
    found = [units[n] for n in names if n in units]
    return (
        len(found) == len(names)
        and any(u.segment == FREEZE_VALIDATED_SEGMENT for u in found)
        and all(u.gyr is None for u in found)
    )


def _unchecked_freezing(episodes: list[Episodes], units: Mapping[str, GaitUnit]) -> list[str]:
    """One note when freezing episodes came, without strides to check them, from units the
    detector was not validated on (:func:`_validated_freezing`): the trunk alone, or units
    with gyroscopes."""
    groups = [g for g in episodes if not _validated_freezing(g.unit.split("+"), units)]
    n = sum(e.kind == "freezing" for g in groups for e in g.episodes)
    if n == 0:
        return []
    used = [units[name] for g in groups for name in g.unit.split("+") if name in units]
    found = counted(n, "episode")
    if all(u.segment == "trunk" for u in used):
        return [
            "Freezing of gait from the trunk alone is not validated (it marks ordinary slow "
            f"walking as freezing): the {found} found are unchecked"
        ]
    names = list(dict.fromkeys(u.label for u in used))
    labels = names[0] if len(names) == 1 else f"{', '.join(names[:-1])} and {names[-1]}"
    return [
        f"Freezing of gait from {labels} without strides to check it is not validated: the "
        f"{found} found are unchecked"
    ]


def _detectors_dropped(units: Mapping[str, GaitUnit], plan: GaitPlan) -> bool:
    """Whether a check left out, on some unit, a sensor one of the plan's event detectors for
    its segment requires (not merely any sensor of a recording no detector suits)."""
    return any(
        set(info.requires) & set(u.dropped)
        for u in units.values()
        for info, _ in plan.events.get(u.segment, ())
    )


def _analyse_events(
    units: Mapping[str, GaitUnit],
    plan: GaitPlan,
    events: dict[tuple[str, str], Events],
    infos: dict[str, GaitAlgorithmInfo],
    turns: list[Turn],
    warnings: list[str],
    pool: Executor,
    episode_jobs: list[Job[Episodes]],
    turn_blind: bool = False,
) -> GaitResult:
    """Strides, bouts, parameters and the result from the events, turns and episodes
    (``turn_blind``: no turn detector suited a unit, said when strides are measured)."""
    sources = resolve_coinciding_swings(choose_sources(events, infos, units))
    strides = build_strides(sources, units)
    ctx = GaitContext(
        dict(units), strides, dict(events), tuple(turns),
        {side: (s.events.unit, s.events.algorithm) for side, s in sources.items()},
        _freezes(episode_jobs, units) if not sources and len(strides) == 0 else (),
    )  # fmt: skip
    bouts: tuple[Any, ...] = ()
    steps: StepBouts | None = None  # bouts of steps whose sides are unknown (no strides)
    for info, params in plan.bouts:
        out: BoutOutput = info.run(ctx, dict(params))  # type: ignore[misc]
        bouts, steps = out.bouts, out.steps
        apply_bouts(strides, out)
    if WALKING_TURNS_ONLY:
        turns = walking_turns(turns, strides, bouts)
    _mark_turning(strides, turns, units)
    turns = walker_turns(turns, units, _stride_time_s(strides))
    ctx = dataclasses.replace(ctx, turns=tuple(turns))
    warnings.extend(step_notes(events, units, steps, len(bouts)))
    nothing_left = not events and _detectors_dropped(units, plan)
    if nothing_left:
        warnings.append(NOTHING_LEFT)
    elif not events:
        warnings.append("no unit of this recording has an event detector (shank, trunk...)")
    elif not plan.bouts:
        warnings.append(BOUTS_NOT_ASSESSED)
    elif not bouts:
        min_strides = plan.params_of("walking_bouts").get("min_bout_strides")
        warnings.append(no_bout_note(min_strides, steps))

    values: dict[str, np.ndarray] = {}
    labels: dict[str, str] = {}
    col_units: dict[str, str] = {}
    parameters: dict[str, ParameterInfo] = {}
    cycles: dict[str, CycleSet] = {}
    measured = ~strides.excluded
    unmeasured = ~measured
    if turn_blind and measured.any():
        warnings.append(TURN_BLIND)
    estimates = [
        (info, params, submit(pool, estimate, info, ctx, dict(params)))
        for info, params in plan.parameters
    ]
    outputs = [(info, params, job.result()) for info, params, job in estimates]
    ran = {n for info, _, _ in outputs if not lacks_its_units(info, ctx) for n in info.outputs}
    blanked = iter(_blanked([c.values for _, _, out in outputs for c in out.columns], unmeasured))
    for info, params, output in outputs:
        lacking = lacks_its_units(info, ctx)  # its NaN columns: nobody estimated them
        for col in output.columns:
            v = next(blanked)
            algorithm = info.name
            earlier = values.get(col.name)
            if lacking:
                if earlier is None:
                    values[col.name], labels[col.name], col_units[col.name] = v, col.label, col.unit
                    parameters[col.name] = _not_estimated(col, info, col.name in ran)
                continue
            if earlier is not None and np.isfinite(earlier[~np.isfinite(v)]).any():
                # two estimators of one parameter (a shank and a foot unit): each fills its rows
                v = np.where(np.isfinite(v), v, earlier)
                algorithm = f"{info.name}+{parameters[col.name].algorithm}"
            values[col.name], labels[col.name], col_units[col.name] = v, col.label, col.unit
            parameters[col.name] = ParameterInfo(
                col.name, col.label, col.unit, algorithm, dict(params), col.description,
                col.circular, col.sides_comparable,
            )  # fmt: skip
        for cyc in output.cycles:
            keep = measured[cyc.stride]
            rows = cyc.stride[keep]
            cycles[cyc.id] = CycleSet(
                cyc.name, cyc.side, cyc.label, cyc.unit, rows, cyc.values[keep],
                cyc.algorithm or info.name, dict(params), strides.turning[rows].copy(),
            )  # fmt: skip
        warnings.extend(output.notes)
    episodes = [job.result() for job in episode_jobs]
    for found in episodes:
        warnings.extend(found.warnings)
    episodes, walked = drop_walked_through(episodes, strides, measured, values.get("stride_length"))
    if walked:
        warnings.append(walked)
    if len(strides) == 0:  # (no stride to check them: only the validated units' count)
        warnings.extend(_unchecked_freezing(episodes, units))

    base: dict[str, np.ndarray] = {
        "stride": np.arange(len(strides)), "side": strides.side.astype(object),
        "bout": strides.bout, "source": strides.source.astype(object), "ic_s": strides.ic,
        "fc_s": strides.fc, "next_ic_s": strides.next_ic, "mid_swing_s": strides.mid_swing,
        "opposite_ic_s": strides.opposite_ic, "opposite_fc_s": strides.opposite_fc,
        "turning": strides.turning, "excluded": strides.excluded,
        "reason": strides.reason.astype(object),
    }  # fmt: skip
    stride_units = {**_BASE_UNITS, **col_units}
    descriptions = dict(_BASE_DESCRIPTIONS)
    descriptions |= {
        k: f"{p.description} [{p.algorithm}]".strip() if p.algorithm else p.description
        for k, p in parameters.items()
    }  # fmt: skip
    table = Table(
        {**base, **values}, stride_units, descriptions,
        {"sources": {s: src.label for s, src in sources.items()}},
        {k: parameter_decimals(k, u) for k, u in col_units.items()},
    )  # fmt: skip
    straight = measured & ~strides.turning
    circular = {k for k, p in parameters.items() if p.circular}
    one_sided = {k for k, p in parameters.items() if not p.sides_comparable}
    every = {**events, **{(s.events.unit, s.events.algorithm): s.events for s in sources.values()}}
    used = {s.label for s in sources.values()}

    def overall() -> Table:
        return overall_table(
            strides, result.bouts, turns, values, steps, bool(plan.bouts) and not nothing_left,
            turns_assessed=not (turn_blind or nothing_left), strides_assessed=not nothing_left,
        )  # fmt: skip

    result = GaitResult(
        strides=table,
        tables={
            "events": lambda: events_table(every, used),
            "bouts": lambda: bouts_table(strides, bouts, values, steps),
            "turns": lambda: turns_table(turns),
            "summary": lambda: summarise(
                values, labels, col_units, strides.side, straight, list(values), circular, one_sided
            ),
            "overall": overall,
            "episodes": lambda: episodes_table(episodes),
        },
        cycles=cycles,
        parameters=parameters,
        sources={s: src.label for s, src in sources.items()},
        warnings=tuple(dict.fromkeys(warnings)),
        plan=plan,
    )
    return result

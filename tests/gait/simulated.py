"""Scoring gait analysis of simulated GaitWatch recordings against the simulator's truth.

Shared by ``tests/gait/test_simulated.py`` (short runs) and ``benchmarks/gait_validation.py``
(5 seeds). Detected events are matched to the nearest true event of the same side and kind
within ``MATCH_S``; strides are compared when both their contacts match a true stride's, and
only the truth's *steady* strides (full-amplitude straight walking, see docs/simulator.md)
are scored for length and angles.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cache
from typing import Any

import numpy as np

from gaitscope import gait, process
from gaitscope.gait import GaitResult
from gaitscope.simulate import GroundTruth, simulate

MATCH_S = 0.15

#: The hanging legs (``leg_model="hanging"``), the simulator's default these tests were written
#: on: for the tests whose expected behaviour was found on those recordings and has not been
#: re-examined on the planted legs (each names what the planted recording does instead).
HANGING = {"leg_model": "hanging"}


@dataclass(frozen=True)
class SimulationScore:
    """Errors of one simulated recording (detected − true)."""

    ic_mae_ms: float
    fc_mae_ms: float
    length_mae_pct: float
    cadence_error_spm: float
    arm_si_truth: float
    arm_si: float
    knee_ic_error_deg: float
    freezes: int
    strides_standing: int
    n_measured: int
    n_steady: int


def _mae_ms(found: np.ndarray, true: np.ndarray) -> float:
    found = found[np.isfinite(found)]
    if found.size == 0 or true.size == 0:
        return float("nan")
    j = np.clip(np.searchsorted(true, found), 1, true.size - 1)
    nearest = np.where(np.abs(true[j - 1] - found) < np.abs(true[j] - found), true[j - 1], true[j])
    err = found - nearest
    return float(1000 * np.mean(np.abs(err[np.abs(err) <= MATCH_S])))


def _si(right: float, left: float) -> float:
    return 100.0 * (right - left) / (0.5 * (right + left))


@cache
def analysed(seed: int, duration_s: float, **params: Any) -> tuple[GroundTruth, GaitResult]:
    """A simulated GaitWatch recording's truth and its gait analysis (default settings)."""
    sim = simulate("gaitwatch", duration_s, seed=seed, **params)
    return sim.truth, gait.analyse(process(sim.recording()))


def score_simulation(seed: int, duration_s: float = 120.0, **params: Any) -> SimulationScore:
    """Score one simulated recording (see the module docstring)."""
    truth, result = analysed(seed, duration_s, **params)
    st = result.strides
    measured = ~st["excluded"]
    ic_err, fc_err, length_err, knee_err = [], [], [], []
    arm = {"left": [], "right": []}
    true_arm = {"left": [], "right": []}
    n_steady = 0
    for side in ("left", "right"):
        rows = measured & (st["side"] == side)
        ev = truth.event_times[side]
        ic_err.append(_mae_ms(st["ic_s"][rows], np.asarray(ev["initial_contact"])))
        fc_err.append(_mae_ms(st["fc_s"][rows], np.asarray(ev["toe_off"])))
        strides = truth.strides[side]
        steady = [s for s in strides if s["steady"]]
        n_steady += len(steady)
        starts = np.array([s["start_s"] for s in strides])
        for i in np.flatnonzero(rows):
            j = int(np.argmin(np.abs(starts - st["ic_s"][i])))
            s = strides[j]
            if not (s["steady"] and abs(s["start_s"] - st["ic_s"][i]) < MATCH_S
                    and abs(s["stop_s"] - st["next_ic_s"][i]) < MATCH_S):  # fmt: skip
                continue
            if np.isfinite(st["stride_length"][i]):
                length_err.append(100 * (st["stride_length"][i] - s["length_m"]) / s["length_m"])
            if "knee_flexion_ic" in st and np.isfinite(st["knee_flexion_ic"][i]):
                knee_err.append(st["knee_flexion_ic"][i] - s["knee_flexion_ic_deg"])
            if "arm_swing" in st and np.isfinite(st["arm_swing"][i]):
                arm[side].append(st["arm_swing"][i])
                true_arm[side].append(s["arm_swing_deg"])
    cadence_true = np.mean(
        [s["cadence_spm"] for side in truth.strides.values() for s in side if s["steady"]]
    )
    standing = [a for a in truth.activities if a["kind"] in ("stand", "pause", "freeze")]
    inside = sum(
        int(np.sum(measured & (st["ic_s"] < a["stop_s"]) & (st["next_ic_s"] > a["start_s"])
                   & (st["next_ic_s"] - st["ic_s"] < a["stop_s"] - a["start_s"] + 1.0)
                   & (st["ic_s"] >= a["start_s"]) & (st["next_ic_s"] <= a["stop_s"])))
        for a in standing
    )  # fmt: skip
    return SimulationScore(
        ic_mae_ms=float(np.nanmean(ic_err)),
        fc_mae_ms=float(np.nanmean(fc_err)),
        length_mae_pct=float(np.mean(np.abs(length_err))) if length_err else float("nan"),
        cadence_error_spm=result.value("cadence_spm") - float(cadence_true),
        arm_si_truth=_si(np.mean(true_arm["right"]), np.mean(true_arm["left"])),
        arm_si=_si(np.mean(arm["right"]), np.mean(arm["left"])),
        knee_ic_error_deg=float(np.mean(knee_err)) if knee_err else float("nan"),
        freezes=sum(a["kind"] == "freeze" for a in truth.activities),
        strides_standing=inside,
        n_measured=int(measured.sum()),
        n_steady=n_steady,
    )


def truth_walks(truth: GroundTruth) -> list[np.ndarray]:
    """The true contacts (both feet, in time order) of each stretch of walking between the
    simulator's pauses and freezes."""
    ic = np.sort(
        np.concatenate([truth.event_times[s]["initial_contact"] for s in ("left", "right")])
    )
    stops = [
        (a["start_s"], a["stop_s"]) for a in truth.activities if a["kind"] in ("pause", "freeze")
    ]
    cut = np.zeros(ic.shape[0], dtype=bool)  # a stretch starts at the first contact after a stop
    for _, stop in stops:
        after = np.searchsorted(ic, stop)
        if 0 < after < ic.shape[0]:
            cut[after] = True
    return [w for w in np.split(ic, np.flatnonzero(cut)) if w.shape[0] > 1]


@dataclass(frozen=True)
class TrunkSides:
    """Trunk steps against the truth's contacts of either foot, each step matched to the
    nearest within ``within_s``: the steps, those matched, those on the contact's side, the
    contacts, and the matched steps' median delay (ms, the step after the contact)."""

    n_steps: int
    n_matched: int
    n_correct: int
    n_contacts: int
    delay_ms: float


def trunk_sides(truth: GroundTruth, result: GaitResult, within_s: float = 0.1) -> TrunkSides:
    """The ``trunk_acc`` initial contacts of ``result`` scored by :class:`TrunkSides`."""
    sides = ("right", "left")
    contacts = np.concatenate([truth.event_times[s]["initial_contact"] for s in sides])
    side = np.repeat(sides, [len(truth.event_times[s]["initial_contact"]) for s in sides])
    ev = result.events
    steps = ev.where((ev["algorithm"] == "trunk_acc") & (ev["kind"] == "initial_contact"))
    gap = steps["time_s"][:, None] - contacts[None, :]
    nearest = np.argmin(np.abs(gap), axis=1)
    delay = gap[np.arange(len(steps)), nearest]
    matched = np.abs(delay) < within_s
    correct = steps["side"][matched] == side[nearest[matched]]
    median = float(1000 * np.median(delay[matched])) if matched.any() else float("nan")
    return TrunkSides(len(steps), int(matched.sum()), int(correct.sum()), len(contacts), median)


def curve_errors(truth: GroundTruth, result: GaitResult, segment: str) -> tuple[list[float], float]:
    """GaitScope's cycle curves of ``segment`` ("shank", "thigh": their pitch; "knee": its
    flexion) against the truth over the same contacts (deg): for each measured stride whose
    contacts both match a steady true stride's within :data:`MATCH_S`, the mean over its 101
    points of curve − truth; and the largest absolute error at any point of any such stride."""
    st = result.strides
    levels, worst = [], 0.0
    for side in ("left", "right"):
        if segment == "knee":
            cyc = result.cycles[f"{side}/knee_flexion"]
            curve = np.asarray(truth.knee_flexion[side])
        else:
            cyc = result.cycles[f"{side}/{segment}_pitch"]
            curve = np.asarray(truth.angles[f"{side}_{segment}"]["pitch"])
        steady = [s for s in truth.strides[side] if s["steady"]]
        starts = np.array([s["start_s"] for s in steady])
        stops = np.array([s["stop_s"] for s in steady])
        for k, row in enumerate(cyc.stride):
            ic, nxt = st["ic_s"][row], st["next_ic_s"][row]
            j = int(np.argmin(np.abs(starts - ic)))
            if abs(starts[j] - ic) > MATCH_S or abs(stops[j] - nxt) > MATCH_S:
                continue
            e = cyc.values[k] - np.interp(np.linspace(ic, nxt, 101), truth.time, curve)
            levels.append(float(e.mean()))
            worst = max(worst, float(np.abs(e).max()))
    return levels, worst

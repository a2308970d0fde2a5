"""Realistic walking: the gait curves, rhythm, stride length, turns, arm swing, trunk sway and
the insoles' pressure roll-over, checked against the values gait analysis expects."""

from __future__ import annotations

from itertools import pairwise

import numpy as np
import pytest

from gaitscope.simulate import Simulation, simulate
from gaitscope.simulate.body.gait_constants import RAMP_S


def _straight_strides(sim: Simulation, side: str) -> list[dict]:
    p = sim.truth.parameters
    t_on = p["stand_start_s"] + RAMP_S
    t_off = p["duration_s"] - p["stand_end_s"] - RAMP_S
    turns = [
        (a["start_s"] - 1.0, a["stop_s"] + 1.0) for a in sim.truth.activities if a["kind"] == "turn"
    ]
    out = []
    for s in sim.truth.strides[side]:
        if s["start_s"] < t_on or s["stop_s"] > t_off:
            continue
        if any(a < s["stop_s"] and s["start_s"] < b for a, b in turns):
            continue
        out.append(s)
    return out


def test_thigh_pitch_at_contact_and_toe_off(clean_walk: Simulation) -> None:
    truth = clean_walk.truth
    for side in ("right", "left"):
        strides = _straight_strides(clean_walk, side)
        assert len(strides) >= 10
        thigh = truth.angles[f"{side}_thigh"]["pitch"]
        ic = [s["start"] for s in strides]
        to = [
            i
            for i in truth.events[side]["toe_off"]
            if any(s["start"] < i < s["stop"] for s in strides)
        ]
        assert np.mean(thigh[ic]) == pytest.approx(25.0, abs=2.0)
        assert np.mean(thigh[to]) == pytest.approx(-10.0, abs=2.0)


def test_knee_flexion_peaks_near_sixty_degrees_in_swing(clean_hanging_walk: Simulation) -> None:
    """The normative knee curve (Winter: 60° peak in swing), which the hanging legs follow; the
    planted legs' swing knee comes from the swing ankle's path and peaks at about 54°
    (docs/simulator.md, Limits)."""
    truth = clean_hanging_walk.truth
    for side in ("right", "left"):
        knee = truth.knee_flexion[side]
        toe_offs = truth.events[side]["toe_off"]
        for s in _straight_strides(clean_hanging_walk, side):
            to = [i for i in toe_offs if s["start"] < i < s["stop"]]
            assert len(to) == 1
            swing = knee[to[0] : s["stop"]]
            loading = knee[s["start"] : s["start"] + int(0.3 * (to[0] - s["start"]))]
            assert swing.max() == pytest.approx(60.0, abs=3.0)
            assert 12.0 < loading.max() < 25.0  # loading-response flexion
        # Shank pitch is thigh pitch minus knee flexion.
        diff = truth.angles[f"{side}_thigh"]["pitch"] - truth.angles[f"{side}_shank"]["pitch"]
        assert np.allclose(diff, knee)


def test_cadence_and_stride_length() -> None:
    sim = simulate(
        "gaitwatch", 80.0, seed=8, cadence_spm=96.0, speed_m_s=0.9, walkway_m=15.0, noise_scale=0.0
    )
    truth = sim.truth
    contacts = np.sort(
        np.concatenate(
            [
                truth.event_times["right"]["initial_contact"],
                truth.event_times["left"]["initial_contact"],
            ]
        )
    )
    step_s = np.diff(contacts)
    steady = step_s[3:-3]
    assert np.median(steady) == pytest.approx(60.0 / 96.0, rel=0.02)
    assert 0.005 < np.std(steady) / np.mean(steady) < 0.05  # stride variability present
    for side in ("right", "left"):
        strides = _straight_strides(sim, side)
        lengths = np.array([s["length_m"] for s in strides])
        durations = np.array([s["duration_s"] for s in strides])
        # Stride length = speed × stride time on straight walking.
        assert np.allclose(lengths, 0.9 * durations, rtol=0.03)
        assert np.mean(lengths) == pytest.approx(0.9 * 120.0 / 96.0, rel=0.03)


def test_turns_at_the_walkway_ends(clean_walk: Simulation) -> None:
    truth = clean_walk.truth
    turns = [a for a in truth.activities if a["kind"] == "turn"]
    assert len(turns) >= 3
    for k, turn in enumerate(turns):
        change = truth.heading[turn["stop"]] - truth.heading[turn["start"]]
        assert change == pytest.approx(180.0 if k % 2 == 0 else -180.0, abs=1e-3)
    # Between two turns the pelvis walks straight for the walkway's length.
    xy = truth.pelvis_position[:, :2]
    for a, b in pairwise(turns):
        path = np.sum(np.linalg.norm(np.diff(xy[a["stop"] : b["start"]], axis=0), axis=1))
        assert path == pytest.approx(truth.parameters["walkway_m"], rel=0.02)
    # The trunk turns with the walker.
    yaw = truth.angles["trunk"]["yaw"]
    assert yaw[turns[0]["stop"]] - yaw[turns[0]["start"]] == pytest.approx(180.0, abs=8.0)


def test_arms_swing_against_their_own_leg(clean_walk: Simulation) -> None:
    truth = clean_walk.truth
    walk = np.zeros(clean_walk.n_samples, dtype=bool)
    for a in truth.activities:
        if a["kind"] == "walk":
            walk[a["start"] : a["stop"]] = True
    for side, other in (("right", "left"), ("left", "right")):
        arm = truth.angles[f"{side}_arm"]["pitch"][walk]
        own = truth.angles[f"{side}_thigh"]["pitch"][walk]
        opposite = truth.angles[f"{other}_thigh"]["pitch"][walk]
        assert np.corrcoef(arm, own)[0, 1] < -0.8
        assert np.corrcoef(arm, opposite)[0, 1] > 0.8
        assert np.ptp(arm) == pytest.approx(2 * 15.0, abs=3.0)


def test_trunk_sways_at_step_and_stride_frequency(clean_walk: Simulation) -> None:
    truth = clean_walk.truth
    strides = _straight_strides(clean_walk, "right")
    i0, i1 = strides[0]["start"], strides[-1]["stop"]
    fs = truth.fs
    stride_hz = 1.0 / np.mean([s["duration_s"] for s in strides])
    for name, expected in (("pitch", 2 * stride_hz), ("roll", stride_hz)):
        x = truth.angles["trunk"][name][i0:i1]
        x = x - x.mean()
        spectrum = np.abs(np.fft.rfft(x * np.hanning(x.size), 16 * x.size))
        freqs = np.fft.rfftfreq(16 * x.size, 1 / fs)
        assert freqs[np.argmax(spectrum)] == pytest.approx(expected, rel=0.05)
    # The lower back rolls with the pelvis, whose swing side drops in single support: left side
    # down (negative roll) through right single support (opposite toe off at 0.10 of the
    # cycle to the opposite contact at 0.50), right side down through left single support; it
    # rolls over in the 0.15 s after each contact, towards the swing side, and turns towards
    # it (a left turn, negative yaw about the heading, after a right contact).
    roll = truth.angles["trunk"]["roll"]
    turn = truth.angles["trunk"]["yaw"] - truth.heading
    lag = round(0.15 * fs)
    for side, sign, offset in (("right", -1.0, 0.0), ("left", 1.0, 0.5)):
        single = [s["start"] + int((offset + share) * (s["stop"] - s["start"]))
                  for s in strides for share in (0.25, 0.35, 0.45)]  # fmt: skip
        assert sign * np.mean(roll[single]) > 2.0, side
        contacts = [s["start"] for s in _straight_strides(clean_walk, side)]
        assert len(contacts) >= 10
        assert sign * np.mean([roll[c + lag] - roll[c] for c in contacts]) > 1.5, side
        assert sign * np.mean([turn[c + lag] - turn[c] for c in contacts]) > 0.5, side


def test_pressure_rolls_from_heel_to_metatarsals_to_hallux(insole_walk: Simulation) -> None:
    truth = insole_walk.truth
    cells = ("hallux", "met1", "met5", "heel")
    for side in ("right", "left"):
        load = truth.pressure_load[f"{side}_foot"]
        contacts = truth.events[side]["initial_contact"]
        toe_offs = truth.events[side]["toe_off"]
        t_contacts = np.asarray(truth.event_times[side]["initial_contact"])
        for ic in contacts[2:-2]:
            to = next(i for i in toe_offs if i > ic)
            stance = load[ic : to + 1]
            onset = {c: int(np.argmax(stance[:, k] > 0.05)) for k, c in enumerate(cells)}
            peak = {c: int(np.argmax(stance[:, k])) for k, c in enumerate(cells)}
            assert onset["heel"] <= onset["met5"] <= onset["met1"] < onset["hallux"]
            assert peak["heel"] < peak["met5"] <= peak["met1"] <= peak["hallux"]
        # Nothing loads a foot in swing.
        for t_to in truth.event_times[side]["toe_off"][2:-2]:
            t_next = t_contacts[t_contacts > t_to][0]
            swing = (truth.time > t_to) & (truth.time < t_next)
            assert swing.sum() >= 5 and np.all(load[swing] < 1e-9)

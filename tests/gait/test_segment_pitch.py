"""The shank's and thigh's own pitch level: the leg's rotation over the still ankle taken out of
the accelerometer's tilt at mid-stance (:mod:`gaitscope.gait.parameters._anchor_gravity`)."""

from __future__ import annotations

import numpy as np
import pytest

from gaitscope import gait, process
from gaitscope.gait import GaitConfig, GaitResult
from gaitscope.gait.parameters._anchor_gravity import corrected_shank, corrected_thigh
from gaitscope.simulate import GroundTruth, simulate
from tests.gait.simulated import curve_errors

G = 9.80665
FS = 1000.0


def _angle(t: np.ndarray, mean: float, amp: float, hz: float, phase: float) -> np.ndarray:
    return mean + amp * np.sin(2 * np.pi * hz * t + phase)


def _specific_force(pos: np.ndarray, pitch: np.ndarray, dt: float) -> tuple[np.ndarray, ...]:
    """Body X, Z specific force (g) of a point moving along ``pos`` (N, 2: forward, down; m)
    on a segment of ``pitch`` (rad): its acceleration by finite differences, gravity added."""
    acc = np.gradient(np.gradient(pos, dt, axis=0), dt, axis=0)
    f, d = acc[:, 0], acc[:, 1] - G  # NED: specific force = a - g, g = +G down
    x = f * np.cos(pitch) - d * np.sin(pitch)  # X body = (cos, -sin), Z body = (sin, cos)
    z = f * np.sin(pitch) + d * np.cos(pitch)
    return x / G, z / G


def _up(pitch: np.ndarray) -> np.ndarray:
    """Unit vector (forward, down) up a segment of ``pitch`` (-Z body)."""
    return -np.column_stack([np.sin(pitch), np.cos(pitch)])


def test_a_shank_rotating_over_a_still_ankle_tilts_as_it_is_pitched() -> None:
    """A rigid shank pitching ±20° at 1 Hz about a fixed ankle, its unit 0.27 m up: the raw
    tilt is off by up to a few degrees, the corrected one within 0.01° of the pitch."""
    t = np.arange(0.0, 2.0, 1.0 / FS)
    theta = _angle(t, -0.1, 0.35, 1.0, 0.3)
    rate = np.gradient(theta, t)
    x, z = _specific_force(0.27 * _up(theta), theta, 1.0 / FS)
    anchors = np.arange(200, 1800, 100, dtype=np.int64)
    cx, cz = corrected_shank(rate, x, z, t, anchors, 5, 0.27)
    w = anchors[:, None] + np.arange(-5, 6)
    raw = np.rad2deg(np.arctan2(x[w], -z[w]) - theta[w])
    fixed = np.rad2deg(np.arctan2(cx[w], -cz[w]) - theta[w])
    assert np.abs(raw).max() > 2.0
    assert np.abs(fixed).max() < 0.01
    outside = np.setdiff1d(np.arange(t.shape[0]), w.ravel())
    assert np.array_equal(cx[outside], x[outside]) and np.array_equal(cz[outside], z[outside])


def test_a_thigh_over_a_planted_shank_tilts_as_it_is_pitched() -> None:
    """Two links from a fixed ankle: shank 0.43 m, thigh unit 0.21 m above the knee, each
    pitching at its own rate; the thigh's corrected tilt within 0.01° of its pitch."""
    t = np.arange(0.0, 2.0, 1.0 / FS)
    shank = _angle(t, -0.1, 0.35, 1.0, 0.3)
    thigh = _angle(t, 0.1, 0.3, 1.0, 1.1)
    knee = 0.43 * _up(shank)
    s_x, s_z = _specific_force(0.27 * _up(shank), shank, 1.0 / FS)
    x, z = _specific_force(knee + 0.21 * _up(thigh), thigh, 1.0 / FS)
    anchors = np.arange(200, 1800, 100, dtype=np.int64)

    cx, cz = corrected_thigh(
        np.gradient(thigh, t), x, z, t, np.gradient(shank, t), s_x, s_z, t,
        anchors, 5, 0.27, 0.43, 0.21,
    )  # fmt: skip
    w = anchors[:, None] + np.arange(-5, 6)
    assert np.abs(np.rad2deg(np.arctan2(x[w], -z[w]) - thigh[w])).max() > 2.0
    assert np.abs(np.rad2deg(np.arctan2(cx[w], -cz[w]) - thigh[w])).max() < 0.01
    outside = np.setdiff1d(np.arange(t.shape[0]), w.ravel())
    assert np.array_equal(cx[outside], x[outside]) and np.array_equal(cz[outside], z[outside])


def test_a_thigh_reads_its_shank_on_the_shank_s_own_clock() -> None:
    """The shank sampled at 200 Hz from 3 ms after the thigh's 1 kHz start, the two links
    as above (the knee accelerating at up to 0.6 g, the thigh's tilt as read 20° or more
    off): read at the shank's nearest samples, the thigh tilts within 1° of its pitch (up
    to 2 ms apart, the knee's acceleration differs by about 0.01 g: 0.6° at most)."""
    t = np.arange(0.0, 2.0, 1.0 / FS)
    shank = _angle(t, -0.1, 0.35, 1.0, 0.3)
    thigh = _angle(t, 0.1, 0.3, 1.0, 1.1)
    s_x, s_z = _specific_force(0.27 * _up(shank), shank, 1.0 / FS)
    x, z = _specific_force(0.43 * _up(shank) + 0.21 * _up(thigh), thigh, 1.0 / FS)
    own = np.arange(3, t.shape[0], 5)
    anchors = np.arange(200, 1800, 100, dtype=np.int64)
    cx, cz = corrected_thigh(
        np.gradient(thigh, t), x, z, t, np.gradient(shank, t)[own], s_x[own], s_z[own],
        t[own], anchors, 5, 0.27, 0.43, 0.21,
    )  # fmt: skip
    w = anchors[:, None] + np.arange(-5, 6)
    assert np.abs(np.rad2deg(np.arctan2(x[w], -z[w]) - thigh[w])).max() > 20.0
    assert np.abs(np.rad2deg(np.arctan2(cx[w], -cz[w]) - thigh[w])).max() < 1.0


@pytest.fixture(scope="module")
def planted() -> tuple[GroundTruth, object]:
    """A 40 s default walker whose legs stand on their planted feet (the ankle still at
    mid-stance, as the correction assumes)."""
    sim = simulate("gaitwatch", 40.0, seed=1, leg_model="planted")
    return sim.truth, process(sim.recording())


def _levels(truth: GroundTruth, result: GaitResult, segment: str) -> np.ndarray:
    """Per steady stride, the mean over the cycle of GaitScope's pitch curve − the truth's
    pitch over the same contacts (deg)."""
    return np.asarray(curve_errors(truth, result, segment)[0])


@pytest.mark.parametrize("segment", ["shank", "thigh"])
def test_simulated_segment_pitch_level(planted: tuple[GroundTruth, object], segment: str) -> None:
    """Planted legs (seeds 1-3 of 60 s, VALIDATION.md "Shank and thigh pitch level"): the
    accelerometer as read put the shank 3.1-3.2° and the thigh 4.1-4.2° above the truth over
    the cycle; with the rotation removed −0.4° both (about −0.25° of it is the units' 3-4 cm
    forward of the segment's axis, whose ω²·offset the correction does not model). The
    accelerometer as read is main's code before the correction."""
    truth, processed = planted
    kept = _levels(truth, gait.analyse(processed, GaitConfig.model_validate(
        {"parameters": {"leg_angles": {"anchor_rotation": "keep"}}})), segment)  # fmt: skip
    removed = _levels(truth, gait.analyse(processed), segment)
    assert len(removed) > 20 and len(kept) == len(removed)
    assert np.mean(kept) > 2.5  # the cause, shown on the same recording
    assert abs(np.mean(removed)) < 1.0 and np.abs(removed).max() < 1.5, (
        np.mean(removed),
        np.abs(removed).max(),
    )

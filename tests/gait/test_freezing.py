"""Freezing of gait: synthetic walking, trembling and standing; Daphnet; the simulator."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from gaitscope import gait, process
from gaitscope.gait import GaitUnit, get_algorithm
from gaitscope.gait._types import Episode, Episodes, StrideFrame
from gaitscope.gait.episodes._walked_through import drop_walked_through
from tests.conftest import require
from tests.gait import freeze_oracle

FS = 64.0


def _leg(segment: str, seed: int) -> GaitUnit:
    """Walking (1 Hz steps, 0.3 g) 0–40 s, trembling in place (6 Hz, 0.2 g) 40–50 s, walking
    50–80 s, standing still (sensor noise) 80–110 s."""
    t = np.arange(0, 110, 1 / FS)
    noise = np.random.default_rng(seed).normal(0, 0.002, (2, t.shape[0]))
    walk = ((t < 40) | ((t >= 50) & (t < 80))) * 0.3 * np.sin(2 * np.pi * 1.0 * t)
    tremble = ((t >= 40) & (t < 50)) * 0.2 * np.sin(2 * np.pi * 6.0 * t)
    z = -1.0 + walk + tremble + noise[0]
    return GaitUnit(segment, segment.title(), "center", segment, FS, t,
                    acc={"x": 0.5 * walk + noise[1], "z": z})  # fmt: skip


def test_fused_detector_finds_the_trembling_and_not_the_standing() -> None:
    info = get_algorithm("freezing")
    assert info.multi_unit and info.family == "episodes"
    out = info.run([_leg("shank", 1), _leg("thigh", 2)], info.validate({}))
    assert len(out.episodes) == 1
    ep = out.episodes[0]
    assert 38.0 <= ep.start_s <= 42.0 and 48.0 <= ep.end_s <= 52.0
    standing = (out.window_time > 82) & (out.window_time < 108)
    walking = (out.window_time > 5) & (out.window_time < 35)
    assert np.all(out.window_score[standing] < 0.5) and np.all(out.window_score[walking] < 0.5)
    assert out.unit == "shank+thigh"


def test_dead_unit_is_left_out_of_the_fusion() -> None:
    dead = GaitUnit("trunk", "Trunk", "center", "trunk", FS, np.arange(0, 110, 1 / FS),
                    acc={"z": np.full(int(110 * FS), -1.0)})  # fmt: skip
    fused, single = get_algorithm("freezing"), get_algorithm("freeze_index")
    out = fused.run([_leg("shank", 1), dead], fused.validate({}))
    assert "Trunk: its vertical accelerometer is dead" in out.warnings[0]
    assert len(out.episodes) == 1 and out.unit == "shank"
    alone = single.run(dead, single.validate({}))
    assert alone.episodes == () and "no freezing assessed" in alone.warnings[0]


def test_daphnet_freezes_are_found_with_the_shipped_settings(data_dir: Path) -> None:
    from tests.gait.foot_datasets import daphnet_path, daphnet_windows, read_daphnet

    require(daphnet_path("S03R02"))
    result = process(read_daphnet("S03R02"))
    out = gait.analyse(result)
    assert len(out.episodes) >= 3 and set(out.episodes["algorithm"]) == {"freezing"}
    from gaitscope.gait import units_from_result

    units = units_from_result(result)
    info = get_algorithm("freezing")
    found = info.run([units[u] for u in ("shank", "thigh", "trunk")], info.validate({}))
    labels = daphnet_windows(result.recording, found.window_time)
    predicted = found.window_score > 0.5
    freeze, calm = labels == 2, labels == 1
    assert predicted[freeze].mean() >= 0.85  # sensitivity
    assert (~predicted[calm]).mean() >= 0.75  # specificity (this walk's is the lowest: 83 %)


def test_simulated_parkinsonian_freezes_are_found() -> None:
    from gaitscope.simulate import simulate

    sim = simulate("gaitwatch", 60.0, seed=2, preset="parkinson")
    freezes = [(a["start_s"], a["stop_s"]) for a in sim.truth.activities if a["kind"] == "freeze"]
    assert freezes
    ep = gait.analyse(process(sim.recording())).episodes
    assert ep.units["duration_s"] == "s" and "0-1" in ep.descriptions["score"]  # its column help
    spans = list(zip(ep["start_s"], ep["end_s"], strict=True))
    for a, b in freezes:
        assert any(s < b and a < e for s, e in spans)
    for s, e in spans:
        assert any(s < b and a < e for a, b in freezes)


def test_band_powers_equal_those_of_the_whole_spectrum_of_every_window() -> None:
    """The freeze detectors gather their windows in numba, a block at a time, and transform
    only the bins the bands use: each window's powers equal, to the bit, those of the code
    first written (every window at once, the whole spectrum), for centres inside, at the edges
    and wholly outside the signal, at several rates, window lengths and bands."""
    from gaitscope.gait.episodes._freeze_features import (
        BLOCK_WINDOWS,
        FREEZE_HZ,
        LOCOMOTOR_HZ,
        windowed_band_powers,
    )
    from tests.gait.freeze_oracle import band_powers, frames

    rng = np.random.default_rng(3)
    x = rng.normal(size=20_000).cumsum()
    for fs, n in ((200.0, 800), (64.0, 256), (128.0, 512), (100.0, 401), (20.0, 8)):
        for count in (1, 7, BLOCK_WINDOWS, 2 * BLOCK_WINDOWS + 17):
            centres = np.concatenate(
                [rng.integers(-2 * n, x.shape[0] + 2 * n, count), np.arange(-n - 3, n + 3),
                 np.arange(x.shape[0] - n - 3, x.shape[0] + n + 3)]
            ).astype(np.intp)  # fmt: skip
            for bands in ((LOCOMOTOR_HZ, FREEZE_HZ), ((0.5, 3.0), (3.0, 8.0), (0.5, 8.0)),
                          ((fs, 2 * fs),)):  # fmt: skip
                want = band_powers(frames(x, centres, n), fs, bands)
                got = windowed_band_powers(x, centres, n, fs, bands)
                assert len(got) == len(want)
                assert all(np.array_equal(g, w) for g, w in zip(got, want, strict=True)), (
                    fs,
                    n,
                    count,
                    bands,
                )


def test_one_unit_s_fused_score_is_that_of_two_identical_units() -> None:
    """The fused index is the mean of the units' log indices: one unit's vote alone (taken as
    is, without ``nanmean``) scores every window exactly as two identical units do."""
    info = get_algorithm("freezing")
    one = info.run([_leg("shank", 1)], info.validate({}))
    two = info.run([_leg("shank", 1), _leg("shank", 1)], info.validate({}))
    assert one.window_score is not None and two.window_score is not None
    assert np.array_equal(one.window_score, two.window_score)
    spans = [[(e.start_s, e.end_s, e.score) for e in out.episodes] for out in (one, two)]
    assert spans[0] == spans[1] and len(spans[0]) == 1


def test_a_dead_vertical_accelerometer_is_one_without_two_different_finite_values() -> None:
    """The numba check equals the NumPy expression it replaced (fewer than two finite values,
    or a finite range of 0), on constant, NaN, infinite, ±0 and live signals."""
    from gaitscope.gait.episodes._freeze_windows import _varies

    rng = np.random.default_rng(5)
    cases = [np.zeros(0), np.array([1.0]), np.array([np.nan, 2.0, np.inf]), np.full(50, 3.0),
             np.array([0.0, -0.0]), np.array([np.nan, 1.0, np.nan, 1.0 + 1e-15]),
             np.array([-np.inf, np.inf]), rng.normal(size=100)]  # fmt: skip
    for _ in range(200):
        x = rng.choice([0.0, 1.0, np.nan, np.inf, -np.inf, 2.5], size=rng.integers(0, 6))
        cases.append(x)
    for x in cases:
        finite = x[np.isfinite(x)]
        dead = finite.shape[0] < 2 or float(np.ptp(finite)) == 0.0
        assert _varies(x) is (not dead), x


def test_the_running_mean_of_votes_repeats_the_edge_values_as_np_pad_does() -> None:
    from gaitscope.gait.episodes._freeze_windows import smoothed_votes

    rng = np.random.default_rng(8)
    for size, windows in ((0, 3), (1, 3), (5, 3), (40, 4), (40, 7), (3, 9), (60, 1), (1, 1)):
        fused = rng.normal(size=size)
        fused[size // 2 :: 7] = [np.nan, np.inf, -np.inf][size % 3]  # windows without a vote
        x = np.where(np.isfinite(fused), fused, -np.inf)  # the detector's NumPy statements
        half = windows // 2
        if size and windows > 1:
            padded = np.pad(x, (half, windows - 1 - half), mode="edge")
            want = np.convolve(padded, np.ones(windows) / windows, mode="valid")
        else:
            want = x
        got = smoothed_votes(fused, windows)
        assert np.array_equal(got, want, equal_nan=True), (size, windows)
        assert got is not fused and not np.isnan(got).any()


def test_the_freezing_score_is_the_logistic_of_the_smaller_margin() -> None:
    from gaitscope.gait.episodes._freeze_windows import freeze_score

    rng = np.random.default_rng(9)
    log_fi, log_power = rng.normal(size=300), rng.normal(-4.0, 2.0, size=300)
    log_fi[:10], log_power[5:15] = np.nan, np.nan  # one margin NaN, or both
    log_fi[20:25], log_power[25:30] = -np.inf, np.inf
    log_power[30] = np.log(6.7e-3)  # on the threshold: margin 0
    a = (log_fi - np.log(1.5)) / 0.2  # the detectors' NumPy statements
    b = (log_power - np.log(6.7e-3)) / 0.5
    want = 1.0 / (1.0 + np.exp(-np.minimum.reduce((a, b))))
    got = freeze_score(log_fi, log_power, 1.5, 6.7e-3, 0.2, 0.5)
    assert np.array_equal(got, want, equal_nan=True)
    one = np.isnan(a) != np.isnan(b)
    assert np.array_equal(np.signbit(got[one]), np.signbit(want[one]))
    assert np.isnan(got[:15]).all() and ((got > 0.5) & (got < 1.0)).any() and (got < 0.5).any()
    assert freeze_score(np.zeros(0), np.zeros(0), 1.5, 6.7e-3, 0.2, 0.5).shape == (0,)


def _strides(spans: dict[str, list[tuple[float, float]]]) -> StrideFrame:
    """Measured strides of each side from (initial contact, next initial contact) pairs (s)."""
    rows = [(side, a, b) for side, pairs in spans.items() for a, b in pairs]
    n = len(rows)
    nan = np.full(n, np.nan)
    return StrideFrame(
        side=np.array([r[0] for r in rows]), source=np.array(["test"] * n),
        ic=np.array([r[1] for r in rows]), fc=nan, next_ic=np.array([r[2] for r in rows]),
        mid_swing=nan, opposite_ic=nan, opposite_fc=nan, excluded=np.zeros(n, bool),
        reason=np.array([""] * n, dtype=object), turning=np.zeros(n, bool),
        bout=np.zeros(n, np.int64),
    )  # fmt: skip


def _freezes(*spans: tuple[float, float]) -> list[Episodes]:
    found = tuple(Episode("freezing", a, b, "shank+thigh") for a, b in spans)
    return [Episodes("freezing", "shank+thigh", "freezing", {}, found)]


def test_a_freeze_both_legs_walk_through_is_dropped_and_counted() -> None:
    """Both legs stride (1 s strides, alternating) over 10-20 s: a 'freeze' at 12-15 s there
    is walking; one at 30-33 s, where no stride is, stays."""
    walk = {"left": [(t, t + 1.0) for t in np.arange(10.0, 20.0)],
            "right": [(t + 0.5, t + 1.5) for t in np.arange(9.0, 20.0)]}  # fmt: skip
    st = _strides(walk)
    kept, note = drop_walked_through(_freezes((12.0, 15.0), (30.0, 33.0)), st,
                                     ~st.excluded, None)  # fmt: skip
    assert [(e.start_s, e.end_s) for e in kept[0].episodes] == [(30.0, 33.0)]
    assert note == (
        "1 possible freezing episode (3.0 s) dropped: both legs kept making measured strides "
        "through it (walking, not a freeze)"
    )


def test_short_strides_one_leg_or_partial_cover_keep_the_freeze() -> None:
    """Shuffling (covering strides under half the side's median length), one leg only, or
    strides covering under 80 % of the episode: the episode stays, no note."""
    walk = {"left": [(t, t + 1.0) for t in np.arange(0.0, 20.0)],
            "right": [(t + 0.5, t + 1.5) for t in np.arange(0.0, 20.0)]}  # fmt: skip
    st = _strides(walk)
    length = np.where((st.ic >= 11.0) & (st.ic < 15.0), 0.2, 1.2)  # short from 11 to 15 s
    kept, note = drop_walked_through(_freezes((12.0, 15.0)), st, ~st.excluded, length)
    assert len(kept[0].episodes) == 1 and note is None
    one_leg = _strides({"left": walk["left"]})
    kept, note = drop_walked_through(_freezes((5.0, 8.0)), one_leg, ~one_leg.excluded, None)
    assert len(kept[0].episodes) == 1 and note is None
    gap = _strides({"left": walk["left"], "right": walk["right"][:6]})  # right ends at 6.5 s
    kept, note = drop_walked_through(_freezes((5.0, 10.0)), gap, ~gap.excluded, None)
    assert len(kept[0].episodes) == 1 and note is None  # right covers 1.5 of 5 s


def test_a_freeze_whose_covering_strides_have_no_length_stays() -> None:
    """Strides covering a freeze whose lengths are not reported (a sagittal shank's turning
    strides, the stride into a freeze) cannot show whether the walker shuffled: the episode
    stays. It was dropped as walked through, so a GaitWatch walker's freeze in a turn
    vanished once turning strides lost their lengths."""
    walk = {"left": [(t, t + 1.0) for t in np.arange(0.0, 20.0)],
            "right": [(t + 0.5, t + 1.5) for t in np.arange(0.0, 20.0)]}  # fmt: skip
    st = _strides(walk)
    length = np.where((st.ic >= 8.0) & (st.ic < 13.0), np.nan, 1.2)  # 8-13 s: no length
    kept, note = drop_walked_through(_freezes((9.0, 12.0)), st, ~st.excluded, length)
    assert len(kept[0].episodes) == 1 and note is None
    length = np.where((st.ic >= 8.0) & (st.ic < 13.0), 1.1, 1.2)  # lengths there: walking
    kept, note = drop_walked_through(_freezes((9.0, 12.0)), st, ~st.excluded, length)
    assert kept[0].episodes == () and note is not None


def test_the_walked_through_kernel_equals_the_numpy_statements() -> None:
    """The one-pass check against the NumPy statements it replaces (``freeze_oracle``): strides
    in and out of time order, NaN contacts, excluded rows, a side without strides, lengths
    absent, NaN or tied, episodes empty, reversed or covering over 128 strides (the pairwise
    sum's halves), ends on contacts."""
    rng = np.random.default_rng(7)
    checked = dropped = 0
    for trial in range(600):
        n = int(rng.choice([0, 1, 3, 40, 300]))
        ic = np.cumsum(rng.uniform(0.4, 0.6, n))  # the sides alternating, ~1 s strides
        if trial % 2:
            ic = np.round(ic, 1)  # contacts tied, episode ends on contacts
        nxt = ic + rng.uniform(0.9, 1.1, n)
        side = np.where(np.arange(n) % 2 == 0, "left", "right")
        if trial % 6 == 0:
            side = rng.choice(np.array(["left", "right"]), n)
        if trial % 5 == 0:
            shuffled = rng.permutation(n)
            ic, nxt = ic[shuffled], nxt[shuffled]
        if trial % 7 == 0 and n:
            ic[rng.integers(0, n, 2)] = np.nan
            nxt[rng.integers(0, n, 2)] = np.nan
        measured = rng.random(n) > (0.0 if trial % 3 else 0.2)
        length: np.ndarray | None = None
        if trial % 4:
            spread = 1.0 if trial % 8 == 1 else rng.uniform(0.9, 1.1, n)  # 1: tied lengths
            length = rng.choice([0.3, 1.2, 1.3], n) * spread
            length[rng.random(n) < 0.1] = np.nan
        end_time = float(np.nanmax(nxt)) if np.isfinite(nxt).any() else 10.0
        spans = []
        for _ in range(int(rng.integers(0, 6))):
            a = float(np.round(rng.uniform(-1.0, end_time + 1.0), 1))
            spans.append((a, a + float(rng.choice([rng.uniform(0.5, 6.0), 200.0, 0.0, -1.0]))))
        freezes = tuple(Episode("freezing", a, b, "u") for a, b in spans)
        other = (Episode("other", 0.0, 5.0, "u"),)
        found = [Episodes("freezing", "u", "freezing", {}, freezes),
                 Episodes("other", "u", "other", {}, other)]  # fmt: skip
        st = StrideFrame(
            side=side, source=np.array(["x"] * n), ic=ic, fc=np.full(n, np.nan), next_ic=nxt,
            mid_swing=np.full(n, np.nan), opposite_ic=np.full(n, np.nan),
            opposite_fc=np.full(n, np.nan), excluded=~measured,
            reason=np.array([""] * n, dtype=object), turning=np.zeros(n, bool),
            bout=np.zeros(n, np.int64),
        )  # fmt: skip
        want = freeze_oracle.walked_through(spans, side, ic, nxt, measured, length)
        kept, note = drop_walked_through(found, st, measured, length)
        left = [(e.start_s, e.end_s) for e in kept[0].episodes]
        if want is None or not any(want):
            assert left == spans and note is None
        else:
            assert left == [s for s, w in zip(spans, want, strict=True) if not w]
            assert note is not None and note.startswith(f"{sum(want)} possible freezing episode")
            dropped += sum(want)
        assert [(e.start_s, e.end_s) for e in kept[1].episodes] == [(0.0, 5.0)]
        checked += len(spans)
    assert dropped > 50 and checked > 2 * dropped, (dropped, checked)  # both outcomes met


def test_no_freezing_inside_the_walkway_passes_of_a_post_stroke_walker() -> None:
    """UNISS S022 (post-stroke, no Parkinson's) walks the GAITRite passes with measured strides
    on both legs; the freeze index alone called 9.5 s of those passes freezing."""
    from tests.gait.datasets import uniss_dir, uniss_passes, uniss_recording

    require(uniss_dir())
    result = gait.analyse(process(uniss_recording("S022")))
    ep = result.episodes
    inside = 0.0
    for p in uniss_passes("S022"):
        a, b = float(p.contacts.min()), float(p.contacts.max())
        inside += sum(max(0.0, min(b, e) - max(a, s)) for s, e in zip(ep["start_s"], ep["end_s"],
                                                                        strict=True))  # fmt: skip
    assert inside <= 2.0, inside
    assert any("dropped: both legs kept making measured strides" in w for w in result.warnings)

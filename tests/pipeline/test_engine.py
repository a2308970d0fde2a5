"""The processing engine: progress, cancellation, caching, determinism, accuracy, errors."""

from __future__ import annotations

import threading
from pathlib import Path

import numpy as np
import pytest

import gaitscope
from gaitscope.exceptions import CalibrationError, CancelledError, GaitScopeError, ParameterError
from gaitscope.pipeline import ProcessingConfig, ResultCache, process


def test_progress_is_monotonic_and_names_stages(gaitwatch_rec: gaitscope.Recording) -> None:
    events: list[tuple[float, str]] = []
    process(gaitwatch_rec, progress=lambda f, s: events.append((f, s)), cache=ResultCache())
    fractions = [f for f, _ in events]
    assert fractions == sorted(fractions) and fractions[-1] == 1.0 and fractions[0] == 0.0
    stages = [s for _, s in events]
    assert "Calibrating right shank" in stages and "Calibrating center trunk" in stages
    assert "Orienting left thigh (kf)" in stages and stages[-1] == "Done"


def test_one_unit_without_orientation_is_calibrated_in_the_calling_thread(
    gaitwatch_rec: gaitscope.Recording,
) -> None:
    threads: list[int] = []

    def report(fraction: float, stage: str) -> None:
        threads.append(threading.get_ident())

    config = {"units": ["trunk"], "orientation": {"trunk": {}}}
    one = process(gaitwatch_rec, config, progress=report, cache=ResultCache())
    assert list(one.units) == ["trunk"] and not one.units["trunk"].orientation
    assert threads and set(threads) == {threading.get_ident()}
    threads.clear()  # two units: a pool of worker threads
    process(gaitwatch_rec, {"units": ["trunk", "right_shank"]}, progress=report,
            cache=ResultCache())  # fmt: skip
    assert set(threads) - {threading.get_ident()}


def test_cancel_stops_at_the_next_stage(gaitwatch_rec: gaitscope.Recording) -> None:
    cancel = threading.Event()
    seen: list[str] = []

    def report(fraction: float, stage: str) -> None:
        seen.append(stage)
        cancel.set()  # the user presses Cancel as soon as processing starts

    with pytest.raises(CancelledError):
        process(gaitwatch_rec, progress=report, cancel=cancel, cache=ResultCache())
    total_stages = sum(
        1 + len(gaitwatch_rec.device.orientation_algorithms(u)) for u in gaitwatch_rec.units
    )
    assert len(seen) < total_stages / 2


def test_changing_one_unit_recomputes_only_that_unit(gaitwatch_rec: gaitscope.Recording) -> None:
    cache: ResultCache = ResultCache()
    first = process(gaitwatch_rec, cache=cache)
    assert (cache.hits, cache.misses) == (0, 7)
    cfg = {"orientation": {"right_shank": {"acc": {}, "gyro": {}, "kf": {"alpha": 50}}}}
    second = process(gaitwatch_rec, cfg, cache=cache)
    assert (cache.hits, cache.misses) == (6, 8)
    assert second.units["left_shank"] is first.units["left_shank"]
    a = first.signal("right_shank/pitch/kf").values
    b = second.signal("right_shank/pitch/kf").values
    assert not np.allclose(a, b)
    np.testing.assert_array_equal(
        first.signal("right_shank/pitch/acc").values, second.signal("right_shank/pitch/acc").values
    )


def test_deterministic(gaitwatch_rec: gaitscope.Recording) -> None:
    a = process(gaitwatch_rec, cache=ResultCache())
    b = process(gaitwatch_rec, cache=ResultCache())
    assert list(a.signals) == list(b.signals)
    for sid in a.signals:
        np.testing.assert_array_equal(a.signals[sid].values, b.signals[sid].values)


def _rmse(a: np.ndarray, b: np.ndarray) -> float:
    return float(np.sqrt(np.nanmean((a - b) ** 2)))


def test_the_chain_recovers_the_ground_truth(
    gaitwatch_walk: tuple[Path, dict[str, np.ndarray]], gaitwatch_rec: gaitscope.Recording
) -> None:
    """Raw counts from the simulator, calibrated with the shipped lab set, then oriented.

    The gyro-integrated pitch checks calibration gains, biases and axis signs end to end; the
    accelerometer pitch while standing still checks the gravity convention.
    """
    _, truth = gaitwatch_walk
    res = process(gaitwatch_rec)
    standing = gaitwatch_rec.time < 3.0
    for unit in ("right_shank", "right_thigh", "left_shank", "left_thigh"):
        true_pitch = truth[f"angles/{unit}/pitch"]
        assert np.ptp(true_pitch) > 30  # a real gait excursion, not a flat line
        assert _rmse(res.signal(f"{unit}/pitch/gyro").values, true_pitch) < 1.5
        acc = res.signal(f"{unit}/pitch/acc").values
        assert _rmse(acc[standing], true_pitch[standing]) < 1.0
        assert _rmse(res.signal(f"{unit}/pitch/kf").values, true_pitch) < 12.0
    knee = res.signal("right_knee/flexion/gyro").values
    assert _rmse(knee, truth["knee_flexion/right"]) < 2.0
    assert 50 < np.nanmax(knee) < 75  # about 60° in swing
    # Arm swing by integration (A.Int), on the straight walk before the first turn (in turns
    # the arm gyroscope also sees the body's yaw, which the swing angle excludes).
    straight = gaitwatch_rec.time < 12.0
    arm = res.signal("left_arm/pitch/int").values[straight]
    true_arm = truth["angles/left_arm/pitch"][straight]
    assert np.ptp(true_arm) > 20
    assert _rmse(arm - arm[0], true_arm - true_arm[0]) < 1.0


@pytest.mark.parametrize(
    ("config", "error", "message"),
    [
        ({"units": ["left_ear"]}, GaitScopeError, "has no unit 'left_ear'"),
        ({"units": []}, GaitScopeError, "no unit selected"),
        ({"orientation": {"right_shank": {"kalman": {}}}}, ParameterError, "kalman"),
        (
            {"orientation": {"right_shank": {"kf": {"alpha": -5}}}},
            ParameterError,
            "right_shank: .*'alpha'.*below the minimum",
        ),
        (
            {"orientation": {"right_shank": {"kf": {"gamma": 1}}}},
            ParameterError,
            "unknown parameter gamma",
        ),
        (
            {"orientation": {"right_shank": {"hpf": {}}}},
            ParameterError,
            "does not apply to the shank unit",
        ),
        (
            {"units": ["trunk"], "orientation": {"right_shank": {"kf": {}}}},
            GaitScopeError,
            "not selected",
        ),
        ({"frame": "NWU"}, GaitScopeError, "frame"),
        (
            {"spikes": [{"unit": "trunk", "axis": "w", "add": [1]}], "units": ["trunk"]},
            GaitScopeError,
            "axis 'w'",
        ),
        ({"calibration_set": "no-such-set"}, CalibrationError, "no calibration set 'no-such-set'"),
    ],
)
def test_bad_configurations(
    gaitwatch_rec: gaitscope.Recording, config: dict, error: type, message: str
) -> None:
    with pytest.raises(error, match=message):
        process(gaitwatch_rec, config, cache=ResultCache())


def test_missing_calibration_entry_names_unit_and_set(
    tmp_path: Path, gaitwatch_rec: gaitscope.Recording
) -> None:
    from gaitscope.calibration import load_set

    shipped = load_set("gaitwatch-lab-2014")
    partial = tmp_path / "partial"
    partial.mkdir()
    (partial / "set.yaml").write_text(
        (shipped.path / "set.yaml").read_text().replace("gaitwatch-lab-2014", "partial")
    )
    for (unit, _sensor), path in shipped.files.items():
        if unit != "left_arm":
            (partial / path.name).write_text(path.read_text())
    with pytest.raises(
        CalibrationError, match=r"'partial'.*no calibration for unit 'left_arm' sensor 'gyr'"
    ):
        process(gaitwatch_rec, {"calibration_set": str(partial)}, cache=ResultCache())
    res = process(
        gaitwatch_rec, {"calibration_set": str(partial), "units": ["trunk"]}, cache=ResultCache()
    )
    assert "trunk/yaw/ekf" in res.signals


def test_spike_edits_change_the_calibrated_magnetometer(gaitwatch_rec: gaitscope.Recording) -> None:
    base = process(gaitwatch_rec, {"units": ["trunk"]}, cache=ResultCache())
    cfg = {
        "units": ["trunk"],
        "spikes": [{"unit": "trunk", "axis": "y", "add": list(range(1000, 1040))}],
    }
    edited = process(gaitwatch_rec, cfg, cache=ResultCache())
    mask = edited.units["trunk"].spikes["mag"]
    assert mask[1000:1040, 1].all()
    y0 = base.signal("trunk/mag/y/cal").values
    y1 = edited.signal("trunk/mag/y/cal").values
    # Replaced by linear interpolation between the unflagged neighbours.
    t = gaitwatch_rec.time
    expected = np.interp(t[1000:1040], t[[999, 1040]], y0[[999, 1040]])
    np.testing.assert_allclose(y1[1000:1040], expected, rtol=1e-9)
    np.testing.assert_array_equal(y1[:990], y0[:990])


def test_config_file_round_trip(tmp_path: Path, gaitwatch_rec: gaitscope.Recording) -> None:
    path = tmp_path / "config.yaml"
    path.write_text(
        "units: [right_shank, trunk]\n"
        "orientation:\n  right_shank: {kf: {alpha: 500, beta: 0.01}, acc: {}}\n"
        "frame: ENU\n"
    )
    cfg = ProcessingConfig.load(path)
    res = process(gaitwatch_rec, cfg, cache=ResultCache())
    explicit = res.plan.to_config()
    assert explicit.orientation["right_shank"]["kf"]["alpha"] == 500
    assert list(explicit.orientation["trunk"]) == ["acc", "gyro", "mag", "kf", "double_kf", "ekf"]
    assert explicit.frame == "ENU"
    again = process(gaitwatch_rec, explicit, cache=ResultCache())
    np.testing.assert_array_equal(
        again.signal("trunk/yaw/ekf").values, res.signal("trunk/yaw/ekf").values
    )
    bad = tmp_path / "bad.yaml"
    bad.write_text("units: right_shank\ncolour: red\n")
    with pytest.raises(
        GaitScopeError, match=r"bad.yaml: invalid processing configuration: units: .*colour"
    ):
        ProcessingConfig.load(bad)


def test_an_algorithm_s_parameters_on_every_unit_that_runs_it() -> None:
    """``with_algorithm_params``: what ``gaitscope process --kf.alpha 500`` uses."""
    from gaitscope.devices import load_device

    device = load_device("gaitwatch")
    chosen = ProcessingConfig(
        units=["right_shank", "right_arm"], orientation={"right_arm": {"gyro": {}}}
    )
    assert chosen.with_algorithm_params({"kf": {}}, device) is chosen  # nothing given
    config = chosen.with_algorithm_params({"kf": {"alpha": 500.0}}, device)
    assert config.orientation["right_shank"]["kf"]["alpha"] == 500.0  # the device's default KF
    assert config.orientation["right_arm"] == {"gyro": {}}  # the user's choice, without a KF
    with pytest.raises(ParameterError, match=r"Madgwick \(madgwick\), which no selected unit"):
        chosen.with_algorithm_params({"madgwick": {"beta": 0.1}}, device)
    with pytest.raises(ParameterError, match="unknown orientation algorithm 'nope'"):
        chosen.with_algorithm_params({"nope": {"x": 1}}, device)


def test_the_moving_mask_is_computed_when_first_read(gaitwatch_rec: gaitscope.Recording) -> None:
    from gaitscope.pipeline._plausibility import moving_mask

    config = {"units": ["trunk"], "orientation": {"trunk": {}}}
    unit = process(gaitwatch_rec, config, cache=ResultCache()).units["trunk"]
    assert "moving" not in vars(unit)  # no orientation angle to check: nobody read it
    inputs = unit.moving_source.args[1]  # type: ignore[union-attr]
    assert inputs._made == []  # nor the orientation inputs it is computed from
    gyr = unit.calibrated["gyr"]
    expected = moving_mask(gaitwatch_rec.fs, [gyr.values[:, k] for k in range(len(gyr.axes))])
    assert expected is not None and expected.any() and not expected.all()
    np.testing.assert_array_equal(unit.moving, expected)
    assert unit.moving is unit.moving  # computed once
    assert len(inputs._made) == 1 and inputs.signals is inputs._made[0]


def test_the_calibration_fingerprint_without_a_set_is_the_digest_of_nothing(
    gaitwatch_rec: gaitscope.Recording,
) -> None:
    """Without a calibration set a unit hashes no entry (the cache key of an uncalibrated unit
    is what it was); with one, the entries it uses make it differ per unit."""
    import hashlib

    from gaitscope.calibration import load_set
    from gaitscope.pipeline._engine import calibration_fingerprint

    empty = hashlib.sha256().hexdigest()
    assert calibration_fingerprint(None, gaitwatch_rec, "trunk") == empty
    shipped = load_set("gaitwatch-lab-2014")
    prints = {u: calibration_fingerprint(shipped, gaitwatch_rec, u) for u in gaitwatch_rec.units}
    assert empty not in prints.values() and len(set(prints.values())) == len(prints)


def test_the_same_file_through_another_device_description_is_processed_again(
    tmp_path: Path,
) -> None:
    """A corrected device description (here the gyroscopes' raw unit) changes the data: one
    cache gave the first description's processed signals for the second read of the same file
    (keys held the file's digest and the processing plan, not the description)."""
    import math

    from tests.conftest import require
    from tests.gait.datasets import UNISS_DEVICE_FILE, uniss_dir

    path = require(uniss_dir() / "S001-dataMIMU.mat")
    text = UNISS_DEVICE_FILE.read_text()
    rad = tmp_path / "uniss-rad.yaml"
    rad.write_text(text.replace("raw_unit: deg/s, unit: deg/s", "raw_unit: rad/s, unit: deg/s"))
    cache: ResultCache = ResultCache()
    first = process(gaitscope.read(path, UNISS_DEVICE_FILE), {"units": ["right_shank"]},
                    cache=cache)  # fmt: skip
    second = process(gaitscope.read(path, rad), {"units": ["right_shank"]}, cache=cache)
    assert cache.hits == 0
    deg = np.asarray(first.units["right_shank"].calibrated["gyr"].values)
    scaled = np.asarray(second.units["right_shank"].calibrated["gyr"].values)
    np.testing.assert_allclose(scaled, deg * (180.0 / math.pi), rtol=1e-9)

"""Gait analysis speed (BENCHMARKS.md, "gait"): ratios measured in one run.

Run from the project root (mobgap's side needs the peers environment, see VALIDATION.md):

    .venv/bin/python benchmarks/bench_gait.py
    GAITSCOPE_DATA=../shared/data .venv-peers/bin/python benchmarks/bench_gait.py

1. A one-hour 200 Hz GaitWatch recording (7 units, simulated once into ``.benchmarks/``):
   ``process()`` warm (numba compiled, a fresh result cache each time) and what
   ``gait.analyse`` adds to it (target: at most 0.3 s on a quiet machine).
2. The foot pipeline on gaitmap's example data (both feet, 204.8 Hz, calibrated signals):
   GaitScope's ``gait.analyse`` (foot events, strides, zero-velocity trajectories, turns,
   bouts, summary) vs gaitmap's documented pipeline (gravity alignment, BarthDtw, Rampp
   events, StrideLevelTrajectory, spatial parameters), both warm, interleaved
   (target: GaitScope at least 100x faster).
3. The lower-back pipeline on the same UNISS-UNIGE recordings: GaitScope (reading done,
   processing + gait analysis of the lower-back unit alone, every table and the warnings
   read) vs mobgap's ``MobilisedPipelineHealthy`` (target: GaitScope at least 100x faster).
"""

from __future__ import annotations

import os
import statistics
import sys
import time
import warnings
from collections.abc import Callable
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

import gaitscope  # noqa: E402
from gaitscope import gait, process  # noqa: E402
from gaitscope.gait._result import LAZY_TABLES  # noqa: E402
from gaitscope.pipeline import ResultCache  # noqa: E402
from gaitscope.simulate import simulate  # noqa: E402

HOUR = ROOT / ".benchmarks" / "gait_hour.mat"
REPEATS = 3


def _median_time(run: object, repeats: int = REPEATS) -> tuple[float, float]:
    times = []
    for _ in range(repeats):
        t = time.perf_counter()
        run()  # type: ignore[operator]
        times.append(time.perf_counter() - t)
    return statistics.median(times), min(times)


def bench_hour() -> None:
    if not HOUR.exists():
        HOUR.parent.mkdir(exist_ok=True)
        simulate("gaitwatch", 3600.0, seed=1).write(HOUR)
    rec = gaitscope.read(HOUR)
    result = process(rec, cache=ResultCache())
    gait.analyse(result)  # compile
    proc_med, proc_best = _median_time(lambda: process(rec, cache=ResultCache()))
    gait_med, gait_best = _median_time(lambda: gait.analyse(result))
    n = len(gait.analyse(result).strides)
    print(
        f"1-hour GaitWatch recording: {rec.n_samples} samples x {len(rec.units)} units, {n} strides"
    )
    print(f"  process() warm: median {proc_med:.3f} s, best {proc_best:.3f} s")
    print(f"  gait.analyse() warm: median {gait_med:.3f} s, best {gait_best:.3f} s "
          f"({gait_med / proc_med:.2f} x process; target: adds at most 0.3 s)")  # fmt: skip


def _validation(name: str) -> Any:
    """A benchmarks/ module, whether run as a script or as ``benchmarks.NAME``."""
    import importlib

    try:
        return importlib.import_module(f"benchmarks.{name}")
    except ImportError:  # run as a script: benchmarks is not a package
        sys.path.insert(0, str(ROOT / "benchmarks"))
        return importlib.import_module(name)


#: Interleaved rounds of the foot comparison (gaitmap takes ~2 s a round).
FOOT_ROUNDS = 5


def bench_foot() -> None:
    from tests.gait.foot_datasets import gaitmap_dir, read_gaitmap

    if not gaitmap_dir().is_dir():
        print("foot: gaitmap example data not found (set GAITSCOPE_DATA); skipped")
        return
    feet = _validation("gait_feet_sections.foot_imu")
    res = process(read_gaitmap(), cache=ResultCache())
    n = 2 * res.recording.n_samples

    def ours() -> None:
        # the result's tables are built when read: read what gaitmap gives (per-stride events
        # and spatial parameters); the summary, bouts and turns tables stay unbuilt
        result = gait.analyse(res, feet.FOOT_ONLY)
        len(result.strides), len(result.events)

    ours()
    print(f"foot IMUs, gaitmap example data (2 feet x {res.recording.n_samples} samples):")
    try:
        feet.gaitmap_pipeline(res)  # warm: gaitmap's imports and numba compilation
    except ImportError:
        med, _ = _median_time(ours, 20)
        print(f"  GaitScope gait.analyse: {1000 * med:.1f} ms ({n / med:,.0f} samples/s)")
        print("  gaitmap: not installed in this environment")
        return
    mine, peer, wall, cpu = [], [], [], []
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        for _ in range(FOOT_ROUNDS):  # interleaved: both see the same load
            ours_wall, ours_cpu = _timed(ours, 10)
            peer_wall, peer_cpu = _timed(lambda: feet.gaitmap_pipeline(res), 1)
            mine.append(ours_wall)
            peer.append(peer_wall)
            wall.append(peer_wall / ours_wall)
            cpu.append(peer_cpu / ours_cpu)
    _report("GaitScope gait.analyse (feet)", "gaitmap documented pipeline", n, mine, peer,
            wall, cpu)  # fmt: skip


def _report(
    name: str, peer_name: str, n: int, mine: list[float], peer: list[float],
    wall: list[float], cpu: list[float],
) -> None:  # fmt: skip
    m, p = statistics.median(mine), statistics.median(peer)
    print(f"  {name}: median {1000 * m:.1f} ms ({n / m:,.0f} samples/s)")
    print(f"  {peer_name}: median {1000 * p:.0f} ms ({n / p:,.0f} samples/s); GaitScope "
          f"{statistics.median(wall):.0f}x faster (median of {len(wall)} interleaved rounds, "
          f"range {min(wall):.0f}-{max(wall):.0f}x; CPU time {statistics.median(cpu):.0f}x, "
          f"range {min(cpu):.0f}-{max(cpu):.0f}x; target >= 100x)")  # fmt: skip


def read_everything(result: gait.GaitResult) -> None:
    """Every output of ``result`` read (its tables are built when first read): mobgap's
    pipeline gives contacts, strides, turns, per-walking-bout parameters, their flags and the
    aggregated parameters, so GaitScope's time holds the strides, events, bouts, turns,
    summaries and warnings (the flags' counterpart), and the freezing episodes the user gets
    (mobgap finds none) too."""
    len(result.strides), len(result.warnings)
    for name in LAZY_TABLES:
        len(result.table(name))


def bench_lower_back() -> None:
    from tests.gait.datasets import UNISS_SUBJECTS, uniss_dir, uniss_recording
    from tests.gait.recordings import subset

    if not uniss_dir().is_dir():
        print("lower back: UNISS-UNIGE data not found (set GAITSCOPE_DATA); skipped")
        return
    validation = _validation("gait_sections.uniss_back")
    recs = {s: subset(uniss_recording(s), units=("lower_back",)) for s in UNISS_SUBJECTS}
    n = sum(r.n_samples for r in recs.values())
    # calibration and gait only: the trunk's steps need no orientation (the description's
    # orientation defaults would add the KF and EKF, which mobgap does not run either)
    config = {"orientation": {"lower_back": {}}}

    def ours() -> None:
        for r in recs.values():
            read_everything(gait.analyse(process(r, config, cache=ResultCache())))

    # both sides' inputs made before the clock starts: GaitScope's recordings read, mobgap's
    # datasets built from the same calibrated signals (reading and converting them is not
    # mobgap's work; it was timed as mobgap's before, ~8 % of its time)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        inputs = [validation.mobgap_dataset(s, False) for s in UNISS_SUBJECTS]

    def theirs() -> None:
        for found in inputs:
            validation.run_mobgap(*found)

    ours()
    print(f"lower back, {len(recs)} UNISS recordings ({n} samples):")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        if inputs[0] is None:
            med, _ = _median_time(ours)
            print(f"  GaitScope process + gait.analyse: {med:.3f} s ({n / med:,.0f} samples/s)")
            print("  mobgap: not installed in this environment")
            return
        mine, peer, wall, cpu = [], [], [], []
        for _ in range(LOWER_BACK_ROUNDS):  # interleaved: both see the same load
            ours_wall, ours_cpu = _timed(ours, 3)
            peer_wall, peer_cpu = _timed(theirs, 1)
            mine.append(ours_wall)
            peer.append(peer_wall)
            wall.append(peer_wall / ours_wall)
            cpu.append(peer_cpu / ours_cpu)
    _report("GaitScope process + gait.analyse", "mobgap MobilisedPipelineHealthy", n, mine,
            peer, wall, cpu)  # fmt: skip


#: Interleaved rounds of the lower-back comparison (mobgap takes ~1.5-3 s a round; seven
#: rounds give a steadier median on a machine whose speed drifts).
LOWER_BACK_ROUNDS = 7


def _timed(run: Callable[[], None], repeats: int) -> tuple[float, float]:
    """Median wall and CPU seconds (every thread's) of ``repeats`` calls of ``run``."""
    walls, cpus = [], []
    for _ in range(repeats):
        start, cpu = time.perf_counter(), time.process_time()
        run()
        walls.append(time.perf_counter() - start)
        cpus.append(time.process_time() - cpu)
    return statistics.median(walls), statistics.median(cpus)


if __name__ == "__main__":
    print(f"load average at the start: {', '.join(f'{x:.1f}' for x in os.getloadavg())}")
    sections = sys.argv[1:] or ["hour", "foot", "lower_back"]
    for section in sections:
        {"hour": bench_hour, "foot": bench_foot, "lower_back": bench_lower_back}[section]()
    print(f"load average at the end: {', '.join(f'{x:.1f}' for x in os.getloadavg())}")

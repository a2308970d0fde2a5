"""Compile every numba kernel ahead of time, into the cache later runs load them from.

Compiling all of GaitScope's kernels takes ≈ 10 s; loading them from numba's cache takes
milliseconds. ``make install`` runs ``python -m gaitscope._warmup`` so that a new user's first
``gaitscope process`` (or the app's first "Next") is as fast as the second, and the test
session calls :func:`warm_up` once before its first test. The cache is the one every later
run uses (:mod:`gaitscope._numba_cache`).

The kernels are compiled for the argument types real runs give them by running the real code
on short simulated recordings: every built-in device the simulator models, in each of its
file formats (their readers hand the kernels different dtypes), processed with every
orientation algorithm each unit can run, and the gait analysis of their default processing.

It also compiles the package's Python bytecode (:func:`compile_bytecode`), as installing a
wheel does: an editable install leaves the sources uncompiled, and where Python does not
write ``__pycache__`` itself (``PYTHONDONTWRITEBYTECODE``, a read-only checkout) every
``gaitscope`` run compiled the ~180 modules of ``gaitscope process`` again, 0.1–0.2 s of
CPU before any work.
"""

from __future__ import annotations

import compileall
import contextlib
import tempfile
import time
from pathlib import Path
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from gaitscope.recording import Recording

#: Seconds of each simulated recording: long enough for every stage (rests, walking, turns,
#: and a walking bout: 12 s gave 4 strides and none, leaving the bouts' stride rows uncompiled).
DURATION_S = 20.0
#: Seconds of one more GaitWatch walk (200 Hz), longer than the trunk's one-call kernels
#: take (``gait._signal.ONE_CALL_SAMPLES``): its gait analysis runs them kernel by kernel, as
#: a longer recording (or a calibration session's) does.
LONG_S = 100.0
#: Built-in devices the simulator models, and the formats their recordings come in.
DEVICE_FORMATS = {"gaitwatch": ("mat", "mat73", "sd"), "ecnsole": ("csv",)}


def _signals(rec: Recording, unit: str, algorithms: list[str]) -> int:
    from gaitscope.pipeline import ProcessingConfig, ResultCache, process

    config = ProcessingConfig(units=[unit], orientation={unit: {n: {} for n in algorithms}})
    return len(process(rec, config, cache=ResultCache()).signals)


def _process_every_algorithm(rec: Recording) -> int:
    """Process ``rec`` with every algorithm each unit can run; return the number of signals."""
    from gaitscope.exceptions import GaitScopeError
    from gaitscope.orientation import list_algorithms

    n_signals = 0
    for unit in rec.units:
        spec = rec.device.unit(unit)
        names = [
            a.name
            for a in list_algorithms()
            if a.applies_to(spec.segment) and set(a.requires) <= set(spec.sensors)
        ]
        try:
            n_signals += _signals(rec, unit, names)
        except GaitScopeError:  # one of them cannot run on this unit: each on its own
            for name in names:  # those that cannot (a 3-D filter on a 2-axis unit) are skipped
                with contextlib.suppress(GaitScopeError):
                    n_signals += _signals(rec, unit, [name])
    return n_signals


def _calibrate(rec: Recording) -> None:
    """The calibration fits' kernels (rest detection) on every unit's accelerometer, and the
    affine map on whole (N, 3) samples, as a fit checks its result (processing applies it
    column by column)."""
    import numpy as np

    from gaitscope.calibration import detect_static, session_inputs
    from gaitscope.calibration.models.affine import affine

    affine(np.zeros((4, 3)), np.eye(3), np.zeros(3))
    for unit in rec.units:
        if "acc" not in rec.device.unit(unit).sensors:
            continue
        inputs = session_inputs(rec, unit, "acc")
        detect_static(inputs.values, time=rec.time, adc_range=inputs.adc_range)


def _ekf_on_si_copies() -> None:
    """The EKF the generic way (SI copies), which units with a dead or no magnetometer take
    and the simulated trunks, whose sensors all work, never do (they are read in place)."""
    import numpy as np

    from gaitscope.orientation import get_algorithm
    from gaitscope.orientation.algorithms.ekf import estimate_ekf

    n = 64
    gyr = np.zeros((n, 3))
    acc = np.tile([0.0, 0.0, -9.80665], (n, 1))
    mag = np.tile([0.2, 0.0, 0.4], (n, 1))
    params = {p.name: p.default for p in get_algorithm("ekf").params}
    estimate_ekf(gyr, acc, mag, 100.0, "NED", params)


def _gait(rec: Recording) -> int:
    """The gait layer's kernels (events, strides, parameters, and the tables' built when
    read: the summary's, the bouts') on the default processing."""
    from gaitscope.gait import analyse
    from gaitscope.gait._result import LAZY_TABLES
    from gaitscope.pipeline import ResultCache, process

    result = analyse(process(rec, cache=ResultCache()))
    for name in LAZY_TABLES:
        result.table(name)
    return len(result.strides)


def compile_bytecode(root: Path | None = None) -> bool:
    """Write the up-to-date ``__pycache__`` bytecode of every module under ``root`` (default:
    the installed ``gaitscope`` package); Python reads it even when it would not write it.
    Returns whether every module compiled."""
    folder = Path(__file__).resolve().parent if root is None else root
    return bool(compileall.compile_dir(folder, quiet=1, workers=1))


def warm_up(verbose: bool = False) -> float:
    """Run every kernel once (compiling it, or loading it from the cache); return seconds."""
    from gaitscope.readers import read
    from gaitscope.simulate import simulate

    start = time.perf_counter()
    _ekf_on_si_copies()
    with tempfile.TemporaryDirectory(prefix="gaitscope-warmup-") as tmp:
        for device, formats in DEVICE_FORMATS.items():
            sim = simulate(device, DURATION_S, seed=0)
            for fmt in formats:
                path = Path(tmp) / f"{device}.{fmt}"
                sim.write(path, fmt, truth=False)
                rec = read(path)
                n = _process_every_algorithm(rec)
                _calibrate(rec)
                strides = _gait(rec)
                if verbose:
                    print(
                        f"  {device} ({fmt}): {n} signals, {strides} strides, "
                        f"{time.perf_counter() - start:.1f} s"
                    )
        path = Path(tmp) / "gaitwatch-long.mat"
        simulate("gaitwatch", LONG_S, seed=0).write(path, "mat", truth=False)
        strides = _gait(read(path))
        if verbose:
            print(
                f"  gaitwatch, {LONG_S:g} s: {strides} strides, {time.perf_counter() - start:.1f} s"
            )
    return time.perf_counter() - start


if __name__ == "__main__":
    from gaitscope._numba_cache import cache_dir

    compile_bytecode()
    print(f"compiling GaitScope's numba kernels into {cache_dir()} ...", flush=True)
    seconds = warm_up(verbose=True)
    print(f"done in {seconds:.1f} s")

"""Start-up: ``import gaitscope`` is lazy, ``gaitscope --help`` and ``gaitscope info`` load no
numerical package they do not use, and every run finds the kernels in one cache folder.

Each check runs in a fresh interpreter (what is imported depends on what ran before).
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

from gaitscope.simulate import simulate
from tests.core.test_heap import MEASURABLE, REMADE_ARRAY_FAULTS

#: What the processing commands need and the describing ones must not load.
NUMERICS = ("numba", "scipy", "gaitscope.orientation", "gaitscope.pipeline")
WRITERS = ("matplotlib", "pyarrow", "h5py", "gaitscope.calibration", "gaitscope.exports")


def modules_after(code: str, env: dict[str, str] | None = None) -> set[str]:
    """The modules loaded once ``code`` has run in a fresh interpreter."""
    report = "import json, sys; sys.__stdout__.write(chr(0) + json.dumps(sorted(sys.modules)))"
    proc = subprocess.run(
        [sys.executable, "-c", f"{code}\n{report}"],
        capture_output=True,
        text=True,
        timeout=120,
        env={**os.environ, **(env or {})},
    )
    assert proc.returncode == 0, proc.stderr
    return set(json.loads(proc.stdout.rpartition("\0")[2]))


def cli(*args: str, one_shot: bool = False) -> str:
    """Code running ``gaitscope ARGS`` (``run`` returns the exit status, never exits); with
    ``one_shot`` as the console script runs it (the process ends with the command)."""
    return f"from gaitscope.cli import run\nrun({list(args)!r}, one_shot={one_shot})"


def process_then(
    tmp_path: Path, after: str, env: dict[str, str] | None = None, one_shot: bool = True
) -> str:
    """Run ``gaitscope process`` of a 12-second simulated walk to Parquet in a fresh
    interpreter (as the console script does, unless not ``one_shot``), then ``after``; the
    last line ``after`` printed (the run must have written)."""
    path = tmp_path / "walk.mat"
    simulate("gaitwatch", 12.0, seed=2).write(path, truth=False)
    out = tmp_path / "walk.parquet"
    code = cli("process", str(path), "--out", str(out), one_shot=one_shot) + "\n" + after
    proc = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, timeout=120, env=env
    )
    assert proc.returncode == 0, proc.stderr
    assert f"wrote {out}" in proc.stdout
    return proc.stdout.strip().splitlines()[-1]


def test_import_gaitscope_loads_nothing_until_a_name_is_used() -> None:
    loaded = modules_after("import gaitscope")
    assert not loaded & {*NUMERICS, *WRITERS, "pydantic", "gaitscope.readers"}
    loaded = modules_after("import gaitscope\nassert callable(gaitscope.read)")
    assert "gaitscope.readers" in loaded and "gaitscope.pipeline" not in loaded
    assert modules_after("from gaitscope import process") >= {"gaitscope.pipeline", "numba"}


def test_help_and_devices_load_no_numerical_package() -> None:
    for args in (["--help"], ["devices"]):
        loaded = modules_after(cli(*args))
        assert not loaded & {*NUMERICS, *WRITERS}, args


def test_process_help_loads_the_orientation_specs_only() -> None:
    """``process --help`` lists every orientation algorithm's ``--ALGORITHM.PARAMETER`` options,
    so it loads the orientation registry (and numba) — not the pipeline or any writer."""
    loaded = modules_after(cli("process", "--help"))
    assert "gaitscope.orientation" in loaded
    assert not loaded & {"gaitscope.pipeline", *WRITERS}


def test_info_loads_the_readers_only(tmp_path: Path) -> None:
    path = tmp_path / "walk.mat"
    simulate("gaitwatch", 12.0, seed=2).write(path, truth=False)
    loaded = modules_after(cli("info", str(path)))
    assert "gaitscope.readers" in loaded
    # numba stays: the readers' own kernels (magnetometer spline, spike and clipping scans).
    assert not loaded & {"gaitscope.orientation", "gaitscope.pipeline", *WRITERS}


#: What a data export does not use: the figure renderer and the layouts, the workspace, the
#: calibration fits and the calibration session, the vqf package (no default algorithm).
NOT_FOR_A_DATA_EXPORT = (
    "gaitscope.exports._figures",
    "gaitscope.exports._plot",
    "gaitscope.layout",
    "gaitscope.workspace",
    "gaitscope.calibration.fits.ellipsoid",
    "gaitscope.calibration.fits.gyro",
    "gaitscope.calibration.session.geomag",
    "gaitscope.calibration.storage.saving",
    "vqf",
)


def test_process_to_a_data_file_loads_no_figure_workspace_or_fit_module(tmp_path: Path) -> None:
    path = tmp_path / "walk.mat"
    simulate("gaitwatch", 12.0, seed=2).write(path, truth=False)
    out = tmp_path / "walk.parquet"
    loaded = modules_after(cli("process", str(path), "--out", str(out)))
    assert out.exists() and {"gaitscope.pipeline", "gaitscope.exports._writers"} <= loaded
    assert not loaded & set(NOT_FOR_A_DATA_EXPORT)
    # and what they provide still loads on use
    code = (
        "from gaitscope.calibration import fit_ellipsoid\n"
        "from gaitscope.exports import render_layout, FIGURE_FORMATS\n"
        "from gaitscope.orientation import estimate\n"
        "import numpy as np\n"
        "g = np.zeros((50, 3)); a = np.tile([0.0, 0.0, 9.81], (50, 1))\n"
        "estimate('vqf', fs=100.0, gyr=g, acc=a)"
    )
    assert {"gaitscope.exports._figures", "vqf", "gaitscope.calibration.fits.ellipsoid"} <= (
        modules_after(code)
    )


def test_a_second_process_run_loads_its_kernels_without_numbas_compiler(tmp_path: Path) -> None:
    """Once the kernels are cached (the first run compiles any that changed), ``process``
    loads them without numba's compiler modules (0.2 s of CPU: gaitscope._numba_cached_load),
    and no kernel on its path pulls one in through its compiled environment."""
    path = tmp_path / "walk.mat"
    simulate("gaitwatch", 12.0, seed=2).write(path, truth=False)
    code = cli("process", str(path), "--out", str(tmp_path / "walk.parquet"), "--force")
    modules_after(code)
    assert not modules_after(code) & {"numba.np.arraymath", "numba.typed.typeddict"}


def test_process_prints_its_lines_without_compiling_richs_highlighter(tmp_path: Path) -> None:
    """rich's ReprHighlighter compiles its patterns on first use (0.02 s); the lines
    ``gaitscope process`` prints are plain text and never need it."""
    last = process_then(
        tmp_path,
        "import re\nfrom rich.highlighter import ReprHighlighter\n"
        "patterns = {key[1] for key in re._cache}\n"
        "print('compiled' if patterns & set(ReprHighlighter.highlights) else 'plain')",
    )
    assert last == "plain"


def test_process_prints_emoji_codes_as_they_are_without_richs_emoji_table(
    tmp_path: Path,
) -> None:
    """``:smile:`` in a file name is printed as it is (not as an emoji), and rich's table of
    emoji names (4 ms) is never loaded."""
    path = tmp_path / "walk.mat"
    simulate("gaitwatch", 12.0, seed=2).write(path, truth=False)
    out = tmp_path / "walk:smile:.parquet"
    code = cli("process", str(path), "--out", str(out)) + (
        "\nimport sys\nprint('emoji table' if 'rich._emoji_codes' in sys.modules else 'none')"
    )
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr
    assert f"wrote {out} (" in proc.stdout
    assert proc.stdout.strip().splitlines()[-1] == "none"


def test_calibrate_loads_its_fits_when_run_only() -> None:
    assert "gaitscope.cli._calibrate" not in modules_after(cli("--help"))
    assert "gaitscope.calibration" in modules_after(cli("calibrate", "--help"))


@pytest.fixture
def no_numba_env(tmp_path: Path) -> dict[str, str]:
    """An environment without NUMBA_CACHE_DIR, whose XDG cache folder is under tmp_path."""
    env = {k: v for k, v in os.environ.items() if k != "NUMBA_CACHE_DIR"}
    return {**env, "XDG_CACHE_HOME": str(tmp_path / "xdg")}


def _run(code: str, env: dict[str, str]) -> str:
    proc = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, timeout=300, env=env
    )
    assert proc.returncode == 0, proc.stderr
    return proc.stdout.strip()


def test_the_kernel_cache_is_chosen_before_numba_loads(
    tmp_path: Path, no_numba_env: dict[str, str]
) -> None:
    code = (
        "import gaitscope, sys\n"
        "assert 'numba' not in sys.modules\n"
        "import numpy as np\n"
        "from gaitscope.recording import _quality\n"
        "from numba.core import config\n"
        "_quality._extreme_runs(np.zeros(5, np.int8), 0.0, 1.0, True, 2)\n"
        "print(config.CACHE_DIR)"
    )
    root = tmp_path / "xdg" / "gaitscope" / "numba"
    chosen = Path(_run(code, no_numba_env))
    # One folder keyed by the kernels' sources, under the root.
    assert chosen.parent == root and [p.name for p in root.iterdir()] == [chosen.name]
    assert chosen.name.startswith("kernels-") and len(chosen.name) == len("kernels-") + 16
    # The kernel went there (not to __pycache__ beside the sources), keyed by its folder.
    assert sorted(p.name.partition("_")[0][:6] for p in chosen.iterdir()) == ["owner-", "record"]
    assert list(chosen.glob("recording_*/_quality._extreme_runs-*.nbi"))
    # A child process inherits the keyed folder as its NUMBA_CACHE_DIR and keeps it.
    again = "import gaitscope, numba\nfrom numba.core import config\nprint(config.CACHE_DIR)"
    assert _run(again, {**no_numba_env, "NUMBA_CACHE_DIR": str(chosen)}) == str(chosen)
    # make clean-numba removes this installation's kernels (and only those).
    (chosen / "other_0123").mkdir()
    clear = "from gaitscope._numba_cache import clear\nprint(len(clear()))"
    assert _run(clear, no_numba_env) == "1"
    assert [p.name for p in chosen.iterdir()] == ["other_0123"]
    # A folder the user chose stays theirs: the keyed folder goes under it.
    mine = tmp_path / "mine"
    code = "import gaitscope, numba\nfrom numba.core import config\nprint(config.CACHE_DIR)"
    env = {**no_numba_env, "NUMBA_CACHE_DIR": str(mine)}
    assert _run(code, env) == str(mine / chosen.name)


def test_process_allocates_its_arrays_in_ordinary_pages(tmp_path: Path) -> None:
    """NumPy's huge-page advice is off once ``gaitscope process`` runs
    (:mod:`gaitscope._pages`): a one-hour recording's arrays are touched once, and the
    huge pages' compaction and zeroing cost 0.3-0.5 s of system time on a 2-core VM."""
    env = {k: v for k, v in os.environ.items() if k != "NUMPY_MADVISE_HUGEPAGE"}
    last = process_then(
        tmp_path,
        "from numpy._core import multiarray\nprint(multiarray._get_madvise_hugepage())",
        env,
    )
    assert last == "False"


@pytest.mark.skipif(not MEASURABLE, reason="glibc's malloc and per-thread page faults only")
def test_process_reuses_freed_memory_on_any_thread(tmp_path: Path) -> None:
    """Once ``gaitscope process`` runs, a freed array's memory is the next array's on any
    thread (:mod:`gaitscope._heap`) instead of being unmapped and faulted in anew."""
    env = {k: v for k, v in os.environ.items() if k != "NUMPY_MADVISE_HUGEPAGE"}
    after = REMADE_ARRAY_FAULTS + "print(remade_array_faults('another thread'))"
    assert int(process_then(tmp_path, after, env)) < 300


#: Four threads allocate at once, then glibc prints its heaps (arenas) on stderr.
ARENAS = """
import ctypes, threading
import numpy as np
start = threading.Barrier(4)
def job():
    start.wait()
    blocks = [np.ones(1000) for _ in range(100)]
threads = [threading.Thread(target=job) for _ in range(4)]
for t in threads:
    t.start()
for t in threads:
    t.join()
ctypes.CDLL(None).malloc_stats()
"""


@pytest.mark.skipif(not MEASURABLE, reason="glibc's malloc only")
def test_process_run_in_a_longer_lived_process_keeps_its_settings(tmp_path: Path) -> None:
    """``run(["process", ...])`` in a process that goes on (a notebook, a test, a server)
    leaves glibc's heaps, NumPy's huge pages and numba's LLVM-lock events as they were: its
    threads get heaps of their own, and the huge-page advice and the callbacks stay."""
    path = tmp_path / "walk.mat"
    simulate("gaitwatch", 12.0, seed=2).write(path, truth=False)
    env = {k: v for k, v in os.environ.items() if k != "NUMPY_MADVISE_HUGEPAGE"}
    arenas = {}
    for one_shot in (False, True):
        code = (
            cli("process", str(path), "--out", str(tmp_path / f"{one_shot}.csv"), one_shot=one_shot)
            + "\nfrom numpy._core import multiarray"
            + "\nfrom gaitscope._numba_lock_events import numba_lock_callbacks"
            + "\nprint(multiarray._get_madvise_hugepage(), len(numba_lock_callbacks()))"
            + ARENAS
        )
        proc = subprocess.run(
            [sys.executable, "-c", code], capture_output=True, text=True, timeout=120, env=env
        )
        assert proc.returncode == 0, proc.stderr
        huge, callbacks = proc.stdout.strip().splitlines()[-1].split()
        arenas[one_shot] = proc.stderr.count("Arena ")
        if not one_shot:
            assert huge == "True" and int(callbacks) > 0
    assert arenas[True] == 1 < arenas[False]  # one heap only where the process ends with it


#: Prints the thread count of the OpenBLAS that NumPy loaded ("none" without one).
BLAS_THREADS = """
import ctypes, numpy
maps = [line.split()[-1] for line in open('/proc/self/maps') if 'openblas' in line]
getter = None
for name in ('scipy_openblas_get_num_threads64_', 'openblas_get_num_threads64_',
             'openblas_get_num_threads'):
    getter = getter or (getattr(ctypes.CDLL(maps[0]), name, None) if maps else None)
print(getter() if getter else 'none')
"""


@pytest.mark.skipif(not Path("/proc/self/maps").exists(), reason="reads /proc/self/maps")
def test_a_command_runs_numpy_with_one_blas_thread(tmp_path: Path) -> None:
    """OpenBLAS's worker threads spin after NumPy loads (0.07-0.1 s of CPU per run on two
    cores); ``gaitscope`` runs with one (gaitscope.cli._blas_threads) unless the user chose."""
    env = {k: v for k, v in os.environ.items() if k != "OPENBLAS_NUM_THREADS"}
    code = "import gaitscope.cli\n" + BLAS_THREADS
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env)
    assert proc.returncode == 0, proc.stderr
    if proc.stdout.strip() == "none":
        pytest.skip("this NumPy is not linked with OpenBLAS")
    assert proc.stdout.strip() == "1"
    env["OPENBLAS_NUM_THREADS"] = "2"
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env)
    assert proc.stdout.strip() == "2", proc.stderr


def test_the_console_script_loads_a_command_without_a_full_collection(tmp_path: Path) -> None:
    """``gaitscope process`` loads ≈ 0.3 million long-lived objects (numba, the orientation
    registry, the typer options): the console script pauses the collector while they load and
    freezes them (gaitscope.cli._app._Collection), so no collection scans them all — one
    full collection and a dozen of the middle generation cost 0.05-0.07 s before."""
    path = tmp_path / "walk.mat"
    simulate("gaitwatch", 12.0, seed=2).write(path, truth=False)
    out = tmp_path / "walk.parquet"
    code = (
        "import gc, sys\n"
        "gc.callbacks.append(lambda phase, info: phase == 'stop' and "
        "sys.stderr.write(f\"gc{info['generation']}\\n\"))\n"
        "from gaitscope.cli import main\n"
        "sys.stderr.write('main\\n')\n"
        f"sys.argv = ['gaitscope', 'process', {str(path)!r}, '--out', {str(out)!r}]\n"
        "main()"
    )
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr
    assert f"wrote {out}" in proc.stdout
    during = proc.stderr.partition("main\n")[2].split()
    generations = [int(w[2:]) for w in during if w.startswith("gc")]
    assert generations and 2 not in generations, generations


def test_the_writers_library_imports_once_the_commands_own_modules_are_loaded(
    tmp_path: Path,
) -> None:
    """pyarrow imports on a thread of its own while the card is read (numba kernels without
    the GIL), not beside the pipeline's and readers' imports, which it only took turns with
    for the GIL and the import lock."""
    path = tmp_path / "walk.mat"
    simulate("gaitwatch", 12.0, seed=2).write(path, truth=False)
    out = tmp_path / "walk.parquet"
    code = (
        "import sys\n"
        "seen = []\n"
        "def hook(event, args):\n"
        "    if event == 'import' and str(args[0]).startswith('pyarrow') and not seen:\n"
        "        loaded = [m for m, name in (('gaitscope.pipeline', 'process'),\n"
        "                  ('gaitscope.readers', 'read')) if hasattr(sys.modules.get(m), name)]\n"
        "        seen.append(' '.join(loaded) or 'none')\n"
        "sys.addaudithook(hook)\n"
        + cli("process", str(path), "--out", str(out))
        + "\nprint(seen[0] if seen else 'no pyarrow')"
    )
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr
    assert f"wrote {out}" in proc.stdout
    assert proc.stdout.strip().splitlines()[-1] == "gaitscope.pipeline gaitscope.readers"


def test_process_runs_without_numbas_llvm_lock_events(tmp_path: Path) -> None:
    """numba's callbacks around every LLVM call (events for its compile timers) are dropped
    by ``gaitscope process`` (gaitscope._numba_lock_events): its cached kernels load with
    ≈ 4,400 LLVM calls. Importing GaitScope elsewhere keeps them."""
    check = (
        "from gaitscope._numba_lock_events import numba_lock_callbacks\n"
        "print(len(numba_lock_callbacks()))"
    )
    assert process_then(tmp_path, check) == "0"
    proc = subprocess.run(
        [sys.executable, "-c", "import gaitscope.pipeline\n" + check],
        capture_output=True, text=True, timeout=120,
    )  # fmt: skip
    assert proc.returncode == 0, proc.stderr
    if proc.stdout.strip() == "0":
        pytest.skip("this numba/llvmlite registers no LLVM-lock callbacks the way 0.6x does")
    assert proc.stdout.strip() == "1"  # numba's pair, as numba registers it

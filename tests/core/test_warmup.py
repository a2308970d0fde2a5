"""The ahead-of-time compilation (``make install``, the tests' session fixture) covers what
the commands run: after it, no command compiles a kernel for a new argument type."""

from __future__ import annotations

import sys
from pathlib import Path
from typing import Any

from numba.core.registry import CPUDispatcher

from gaitscope.simulate import simulate
from tests.cli.runner import invoke


def compiled() -> dict[str, set[object]]:
    """Every loaded GaitScope kernel and the argument types it is compiled for."""
    out: dict[str, set[object]] = {}
    for name, module in list(sys.modules.items()):
        if not name.startswith("gaitscope."):
            continue
        for attr, value in vars(module).items():
            if isinstance(value, CPUDispatcher) and value.__module__ == name:
                out[f"{name}.{attr}"] = set(value.signatures)
    return out


def test_no_command_compiles_what_the_warm_up_did_not(tmp_path: Path) -> None:
    before = compiled()  # the session fixture ran gaitscope._warmup.warm_up()
    walk, insoles = tmp_path / "walk.img", tmp_path / "insoles.csv"
    simulate("gaitwatch", 20.0, seed=8, with_calibration=True).write(walk, truth=False)
    simulate("ecnsole", 20.0, seed=8).write(insoles, truth=False)
    for args in (
        ["process", walk, "--out", tmp_path / "walk.parquet"],
        ["process", insoles, "--out", tmp_path / "insoles.h5"],
        ["convert", walk, "--out", tmp_path / "raw.mat"],
        ["calibrate", "acc3d", walk, "--unit", "trunk", "--out", tmp_path / "set"],
        ["calibrate", "acc1d", walk, "--unit", "right_shank", "--out", tmp_path / "set"],
        ["calibrate", "mag", walk, "--unit", "trunk", "--out", tmp_path / "set"],
        ["gait", walk, "--out", tmp_path / "walk-strides.csv"],
        ["gait", insoles, "--out", tmp_path / "insoles-strides.parquet"],
    ):
        assert invoke(*args).exit_code == 0, args
    after = compiled()
    new = {k: v - before.get(k, set()) for k, v in after.items() if v - before.get(k, set())}
    assert new == {}


def _unit(separate: bool, mag: str) -> Any:
    """A trunk's calibrated sensors: one column-major buffer per sensor (as the built-in
    calibrations leave them) or separate axes (``none``, ``matrix``…); its magnetometer
    working, dead (NaN) or absent."""
    import numpy as np

    from gaitscope.orientation import SegmentSignals

    n = 400
    t = np.arange(n) / 100.0
    rows = {
        "gyr": 20.0 * np.sin([t, 0.5 * t, 0.3 * t]),
        "acc": np.array([0.1 * np.sin(t), 0.0 * t, -np.ones(n)]),
        "mag": np.array([0.2, 0.0, 0.4])[:, None] + 0.0 * t,
    }
    if mag == "dead":
        rows["mag"][:] = np.nan
    sensors = {}
    for name, r in rows.items():
        if name == "mag" and mag == "absent":
            continue
        if separate:
            sensors[name] = {a: np.array(v) for a, v in zip("xyz", r, strict=True)}
        else:
            buffer = np.ascontiguousarray(r)
            buffer.setflags(write=False)
            sensors[name] = dict(zip("xyz", buffer, strict=True))
    return SegmentSignals(fs=100.0, segment="trunk", unit="trunk", **sensors)


def test_the_ekf_compiles_nothing_whatever_its_units_layout_or_magnetometer() -> None:
    """The trunk EKF reads calibrated column-major sensors in place; separate axes, a dead
    or an absent magnetometer take other ways, which the warm-up covers too."""
    from gaitscope.orientation import apply, get_algorithm

    params = {p.name: p.default for p in get_algorithm("ekf").params}
    before = compiled()
    for separate in (False, True):
        for mag in ("working", "dead", "absent"):
            apply("ekf", _unit(separate, mag), params)
    after = compiled()
    new = {k: v - before.get(k, set()) for k, v in after.items() if v - before.get(k, set())}
    assert new == {}


def test_the_bytecode_it_writes_is_read_where_python_writes_none(tmp_path: Path) -> None:
    """With PYTHONDONTWRITEBYTECODE (as under this project's runners) a module without a
    compiled ``__pycache__`` entry is compiled from source at every start."""
    import os
    import subprocess

    from gaitscope._warmup import compile_bytecode

    package = tmp_path / "somepkg"
    (package / "sub").mkdir(parents=True)
    (package / "__init__.py").write_text("")
    (package / "sub" / "__init__.py").write_text("")
    (package / "sub" / "mod.py").write_text("VALUE = 3\n")
    env = dict(os.environ, PYTHONDONTWRITEBYTECODE="1", PYTHONPATH=str(tmp_path))
    env.pop("PYTHONPYCACHEPREFIX", None)

    def imported() -> str:
        run = [sys.executable, "-v", "-c", "import somepkg.sub.mod as m; print(m.VALUE)"]
        done = subprocess.run(run, capture_output=True, text=True, env=env, check=True)
        assert done.stdout.strip() == "3"
        return done.stderr

    assert "mod.cpython" not in imported()  # nothing read, nothing written: compiled each time
    assert not list(package.rglob("*.pyc"))
    assert compile_bytecode(package)
    log = imported()
    assert f"matches {package / 'sub' / 'mod.py'}" in log
    assert len(list(package.rglob("*.pyc"))) == 3

"""Write ``identity.json``: gait results computed by the code *before* a speed change.

``tests/gait/test_identity.py`` compares the current code's results with these, column by
column (dtypes exactly; floats bit for bit on the machine that made them, to 1e-9 relative
on another CPU), so a speed-up cannot change a number unnoticed. The
expected values must come from the old code, never from the code under test: run this script
from a throw-away worktree of the commit before the change, e.g.::

    git worktree add --detach /tmp/gait-old 6e7e768
    cp tests/gait/reference/make_identity_reference.py /tmp/gait-old/tests/gait/reference/
    cd /tmp/gait-old && GAITSCOPE_DATA=$REPO/../shared/data PYTHONPATH=src:. \\
        $REPO/.venv/bin/python tests/gait/reference/make_identity_reference.py \\
        $REPO/tests/gait/reference/identity.json
    git worktree remove /tmp/gait-old

When the simulator changes (not the analysis), the simulated case's recording changes and the
old code's results for it no longer apply; its expected values are then remade by the same
old commit's analysis on the new recording, written to a file by the new simulator::

    $REPO/.venv/bin/python tests/gait/reference/make_identity_reference.py \
        --write-simulated-walk /tmp/walk.mat                      # in $REPO: the new simulator
    cd /tmp/gait-old && GAITSCOPE_DATA=... PYTHONPATH=src:. $REPO/.venv/bin/python \
        tests/gait/reference/make_identity_reference.py --simulated-walk /tmp/walk.mat \
        --only simulated_walk --merge $REPO/tests/gait/reference/identity.json \
        --note "why"                                              # the old analysis

``--merge`` keeps the other cases and the commit of the file, replaces the named case and
records under ``remade`` which commit analysed which recording (its digest) and why.

Cases: a simulated 7-unit GaitWatch walk (default processing and gait settings), and, when
``$GAITSCOPE_DATA`` holds them, gaitmap's two feet (the foot pipeline of bench_gait.py), a
UNISS-UNIGE recording (shanks and lower back) and a gaitpdb walk (pressure insoles). Tables are
stored exactly (JSON floats round-trip; NaN as NaN), cycle curves as SHA-256 digests of their
bytes with checksums a tolerance can compare, and each case's input as the digest of its raw
signals (the simulated case is skipped by the test when the simulator's output changed, since
the old code cannot be rerun on it).
"""

from __future__ import annotations

import hashlib
import json
import subprocess
import sys
from pathlib import Path
from typing import Any

import numpy as np

ROOT = Path(__file__).resolve().parents[3]
sys.path.insert(0, str(ROOT))

#: Result tables stored exactly.
TABLES = ("strides", "summary", "overall", "bouts", "turns", "events", "episodes")


def recording_digest(rec: Any) -> str:
    """SHA-256 of the recording's time stamps and raw signals (unit, sensor, values)."""
    h = hashlib.sha256(np.ascontiguousarray(rec.time, dtype=np.float64).tobytes())
    for unit in rec.units:
        for sensor in rec.sensors(unit):
            h.update(f"{unit}/{sensor}".encode())
            h.update(np.ascontiguousarray(rec.raw(unit, sensor).values).tobytes())
    return h.hexdigest()


def _cell(x: Any) -> Any:
    if isinstance(x, np.generic):
        x = x.item()
    return x


def table_json(table: Any) -> dict[str, Any]:
    """Columns with their dtype kind and values (floats exact through repr)."""
    return {
        name: {"dtype": str(np.asarray(v).dtype), "values": [_cell(x) for x in np.asarray(v)]}
        for name, v in table.columns.items()
    }


def cycles_json(cycles: dict[str, Any]) -> dict[str, Any]:
    """Per curve: its strides, shape, digest, and checksums that survive last-bit rounding.

    The checksums (per stride: the sum and the sum of squares of its 101 points; per point
    of the cycle: the sum over the strides; the positions of missing points) let the test
    compare curves to a relative tolerance where the digest differs because NumPy's
    transcendental functions round differently on another CPU.
    """
    out = {}
    for key, c in cycles.items():
        values = np.ascontiguousarray(c.values, dtype=np.float64)
        missing = np.isnan(values)
        finite = np.where(missing, 0.0, values)
        out[key] = {
            "stride": [int(s) for s in c.stride],
            "shape": list(values.shape),
            "sha256": hashlib.sha256(values.tobytes()).hexdigest(),
            "row_sum": finite.sum(axis=-1).tolist(),
            "row_sumsq": (finite * finite).sum(axis=-1).tolist(),
            "column_sum": finite.reshape(-1, values.shape[-1]).sum(axis=0).tolist(),
            "missing": np.flatnonzero(missing).tolist(),
        }
    return out


def result_json(result: Any, rec: Any) -> dict[str, Any]:
    return {
        "input_sha256": recording_digest(rec),
        "tables": {name: table_json(getattr(result, name)) for name in TABLES},
        "cycles": cycles_json(result.cycles),
        "sources": dict(result.sources),
        "warnings": list(result.warnings),
    }


#: The simulated case's walk: ``simulate("gaitwatch", **SIMULATED_WALK)``. Its legs are the
#: ``hanging`` model, the simulator's default when the reference was made (the case checks
#: that the analysis did not change, not the simulator; planted legs became the default later).
SIMULATED_WALK: dict[str, Any] = {"duration_s": 40.0, "seed": 3, "leg_model": "hanging"}


def cases(
    settings: dict[str, Any] | None = None, simulated_walk: str | None = None
) -> dict[str, Any]:
    """Case name → a zero-argument function giving (recording, gait result); ``settings``
    (gait configuration keys) are added to every case's configuration — the test's way of
    asking today's code for what an option's old behaviour gave (never set by :func:`main`);
    the simulated case reads ``simulated_walk`` (a GaitWatch file) instead of simulating when
    given."""
    import gaitscope
    from gaitscope import gait, process
    from gaitscope.pipeline import ResultCache
    from gaitscope.simulate import simulate
    from tests.gait.datasets import uniss_dir, uniss_recording
    from tests.gait.foot_datasets import gaitmap_dir, gaitpdb_path, read_gaitmap, read_gaitpdb

    def run(rec: Any, config: dict[str, Any] | None = None) -> tuple[Any, Any]:
        merged = {**(config or {}), **(settings or {})}
        return rec, gait.analyse(process(rec, cache=ResultCache()), merged or None)

    def walk() -> tuple[Any, Any]:
        if simulated_walk is not None:
            return run(gaitscope.read(simulated_walk, "gaitwatch"))
        return run(simulate("gaitwatch", **SIMULATED_WALK).recording())

    out: dict[str, Any] = {"simulated_walk": walk}
    if gaitmap_dir().is_dir():
        out["gaitmap_feet"] = lambda: run(read_gaitmap(), {"disabled": ["pressure_insole"]})
    if uniss_dir().is_dir():
        out["uniss_S001"] = lambda: run(uniss_recording("S001"))
    if gaitpdb_path("GaCo01_01").is_file():
        out["gaitpdb_GaCo01_01"] = lambda: run(read_gaitpdb("GaCo01_01"))
    return out


def _commit() -> str:
    return subprocess.run(
        ["git", "rev-parse", "HEAD"], cwd=ROOT, capture_output=True, text=True, check=False
    ).stdout.strip()


def main(argv: list[str]) -> None:
    import argparse

    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("path", nargs="?", default=str(Path(__file__).with_name("identity.json")))
    parser.add_argument(
        "--write-simulated-walk",
        metavar="FILE",
        help="only write the simulated case's recording (GaitWatch .mat) to FILE",
    )
    parser.add_argument(
        "--simulated-walk", metavar="FILE", help="the simulated case's recording, read from FILE"
    )
    parser.add_argument("--only", action="append", help="compute only these cases")
    parser.add_argument("--merge", metavar="JSON", help="replace the cases in this reference")
    parser.add_argument("--note", default="", help="why the cases were remade (with --merge)")
    args = parser.parse_args(argv)  # fmt: skip
    if args.write_simulated_walk:
        from gaitscope.simulate import simulate

        simulate("gaitwatch", **SIMULATED_WALK).write(args.write_simulated_walk, truth=False)
        print(f"wrote {args.write_simulated_walk} (simulator of commit {_commit()})")
        return
    commit = _commit()
    import gaitscope

    print(f"gaitscope from {gaitscope.__file__}, commit {commit}")
    target = Path(args.merge or args.path)
    out: dict[str, Any] = (
        json.loads(target.read_text(), parse_constant=float)
        if args.merge
        else {"commit": commit, "cases": {}}
    )
    for name, make in cases(simulated_walk=args.simulated_walk).items():
        if args.only and name not in args.only:
            continue
        rec, result = make()
        out["cases"][name] = result_json(result, rec)
        if args.merge:
            out.setdefault("remade", {})[name] = {
                "analysis_commit": commit,
                "recording": args.simulated_walk if name == "simulated_walk" else "as above",
                "input_sha256": out["cases"][name]["input_sha256"],
                "why": args.note,
            }
        print(f"{name}: {len(result.strides)} strides")
    target.write_text(json.dumps(out, indent=None, separators=(",", ":")) + "\n")


if __name__ == "__main__":
    main(sys.argv[1:])

"""Speed work changes no number: results equal those of the code before it.

Equal bit for bit on the machine that made the reference; elsewhere, floating-point values
may differ by rounding where NumPy's transcendental functions are not the C library's (SVML
on AVX-512 CPUs), so floats are compared to 1e-9 relative (a changed formula or a moved
event shows up far above that) and every integer, event index and text exactly. The cycle
curves are compared by their strides, shapes and missing points exactly and by checksums (per
stride the sum and sum of squares of its points, per point of the cycle the sum over strides)
to 1e-9 relative. Columns added since the reference are new values, not changed ones: the
reference's columns must be there, in their order.

The expected values in ``reference/identity.json`` were computed by the commit named in the
file (before the speed work of issue 14), by ``reference/make_identity_reference.py`` run in a
throw-away worktree of that commit — never by the code under test. When the simulator (not
the analysis) changed, the simulated case was remade by that same commit's analysis on the new
simulator's recording, written to a file and read by the old commit (the file's ``remade``
names the commit, the recording's digest and why).
"""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from tests.gait.reference.make_identity_reference import cases, result_json

REFERENCE = json.loads(
    (Path(__file__).parent / "reference" / "identity.json").read_text(), parse_constant=float
)
#: Labels renamed on purpose since the reference (reference value → today's).
RENAMED = {("overall", "label"): {"Cadence": "Cadence (from mean stride time)"}}
#: Warnings reworded on purpose since the reference (the sensors by name, not code).
REWORDED = {
    "Left Foot: Foot IMU events needs gyr, which the unit lacks":
        "Left Foot: Foot IMU events need a gyroscope, which the unit lacks",
    "Right Foot: Foot IMU events needs gyr, which the unit lacks":
        "Right Foot: Foot IMU events need a gyroscope, which the unit lacks",
}  # fmt: skip
#: Turns merged on purpose since the reference (issue 14 §6): the two feet's turns of one
#: walker turning the same way about a stride apart are one turn. Case → the reference's
#: turn rows that are one turn now (their union's span, the feet's mean angle, the larger
#: peak rate); the overall "Turns" count drops by one per merge.
MERGED_TURNS = {"gaitmap_feet": [(1, 2)]}
CASES = ("simulated_walk", "gaitmap_feet", "uniss_S001", "gaitpdb_GaCo01_01")
#: Defaults changed on purpose since the reference, asked back to their old behaviour here (the
#: new defaults are checked against the simulator's truth in ``test_simulated.py``): the leg
#: angles now come from the gyroscope anchored at mid-stance, the reference's from the KF; a
#: shank stride whose next stance lasts over twice its own now has no stride length (S001's
#: two strides into a stop; the simulated freezes' strides, VALIDATION.md "Simulated GaitWatch")
#: and a turning stride integrated in the sagittal plane has none (the simulated GaitWatch's).
OLD_BEHAVIOUR = {
    "parameters": {
        "leg_angles": {"angle_source": "orientation"},
        "shank_stride_length": {"max_next_stance": 1000.0, "sagittal_turns": "keep"},
    }
}
#: Rules of the stride builder changed on purpose since the reference, set back here (module
#: → constant → its old value): a stride holding two or more of the other foot's contacts
#: (a missed swing, two strides merged) no longer alternates (issue 14 §1; gaitpdb GaCo01_01's
#: stride 40 and S001's strides across the stops were measured).
#: Turns outside walking (calibration manoeuvres, standing) are no walker's turns and the
#: others are clipped to the walking they overlap (issue 14 §6): set back here too.
OLD_RULES = {
    "gaitscope.gait._strides": {"MOST_OPPOSITE_INSIDE": 1_000_000},
    "gaitscope.gait._analyse": {"WALKING_TURNS_ONLY": False},
}
#: Warnings no longer given on purpose: a unit's missing sensor is named only when no event
#: detector runs on it (a pressure-only foot's events come from pressure; no gyroscope needed).
DROPPED = {
    "Left Foot: Foot IMU events need a gyroscope, which the unit lacks",
    "Right Foot: Foot IMU events need a gyroscope, which the unit lacks",
}


def _same(a: Any, b: Any) -> bool:
    if isinstance(a, float) and isinstance(b, float):
        return math.isclose(a, b, rel_tol=1e-9, abs_tol=1e-12) or (math.isnan(a) and math.isnan(b))
    return type(a) is type(b) and a == b


def _merge_turns(expected: dict[str, Any], merges: list[tuple[int, int]]) -> dict[str, Any]:
    """The reference with the turn rows of :data:`MERGED_TURNS` merged (a copy)."""
    out = json.loads(json.dumps(expected))
    turns = out["tables"]["turns"]
    drop = set()
    for a, b in merges:
        col = {k: v["values"] for k, v in turns.items()}
        col["start_s"][a] = min(col["start_s"][a], col["start_s"][b])
        col["end_s"][a] = max(col["end_s"][a], col["end_s"][b])
        col["duration_s"][a] = col["end_s"][a] - col["start_s"][a]
        col["angle_deg"][a] = (col["angle_deg"][a] + col["angle_deg"][b]) / 2
        col["peak_rate_dps"][a] = max(col["peak_rate_dps"][a], col["peak_rate_dps"][b])
        col["unit"][a] = f"{col['unit'][a]}+{col['unit'][b]}"
        drop.add(b)
    for v in turns.values():
        v["values"] = [x for i, x in enumerate(v["values"]) if i not in drop]
    turns["turn"]["values"] = list(range(len(turns["turn"]["values"])))
    overall = out["tables"]["overall"]
    k = overall["label"]["values"].index("Turns")
    overall["value"]["values"][k] -= len(merges)
    return out


@pytest.mark.parametrize("name", CASES)
def test_results_equal_the_code_before_the_speed_work(
    name: str, monkeypatch: pytest.MonkeyPatch
) -> None:
    for module, rules in OLD_RULES.items():
        for constant, value in rules.items():
            monkeypatch.setattr(f"{module}.{constant}", value)
    makers = cases(OLD_BEHAVIOUR)
    if name not in makers:
        pytest.skip(f"{name}: its recording is not in $GAITSCOPE_DATA")
    expected = REFERENCE["cases"][name]
    if name in MERGED_TURNS:
        expected = _merge_turns(expected, MERGED_TURNS[name])
    rec, result = makers[name]()
    got = result_json(result, rec)
    if got["input_sha256"] != expected["input_sha256"]:
        assert name == "simulated_walk", f"{name}: the data file changed"
        pytest.skip("the simulator's output changed: the old code's results no longer apply")
    for table, columns in expected["tables"].items():
        mine = got["tables"][table]
        assert [c for c in mine if c in columns] == list(columns), table
        for col, want in columns.items():
            have = mine[col]
            renamed = RENAMED.get((table, col), {})
            want = {**want, "values": [renamed.get(v, v) for v in want["values"]]}
            assert have["dtype"] == want["dtype"], (table, col)
            assert len(have["values"]) == len(want["values"]), (table, col)
            bad = [
                i for i, (x, y) in enumerate(zip(have["values"], want["values"], strict=True))
                if not _same(x, y)
            ]  # fmt: skip
            assert not bad, (table, col, bad[:5], [have["values"][i] for i in bad[:5]],
                             [want["values"][i] for i in bad[:5]])  # fmt: skip
    # A curve's digest changes with last-bit rounding on another CPU: its strides, shape and
    # missing points must be the same, and its checksums equal to 1e-9 relative.
    assert got["cycles"].keys() == expected["cycles"].keys()
    for key, want_curve in expected["cycles"].items():
        have_curve = got["cycles"][key]
        for field in ("stride", "shape", "missing"):
            assert have_curve[field] == want_curve[field], (key, field)
        for field in ("row_sum", "row_sumsq", "column_sum"):
            have_sums = np.ravel(have_curve[field])
            want_sums = np.ravel(want_curve[field])
            scale = 1.0 + np.sqrt(np.ravel(want_curve["row_sumsq"]).sum())
            assert have_sums.shape == want_sums.shape, (key, field)
            assert np.allclose(have_sums, want_sums, rtol=1e-9, atol=1e-9 * scale), (key, field)
    assert got["sources"] == expected["sources"]
    kept = [REWORDED.get(w, w) for w in expected["warnings"]]
    assert got["warnings"] == [w for w in kept if w not in DROPPED]

"""Gait validation (VALIDATION.md, "Gait"): GaitScope beside baselines and peers, same data.

Run from the project root (the peers need their own environment, see VALIDATION.md):

    GAITSCOPE_DATA=../shared/data .venv/bin/python benchmarks/gait_validation.py
    GAITSCOPE_DATA=../shared/data .venv-peers/bin/python benchmarks/gait_validation.py

``--section`` runs one part: ``uniss-shank`` (shank units vs the GAITRite walkway, tuned
leave-one-subject-out; ``uniss-shank-nested`` also chooses the contact filter bands in the
folds; ``uniss-shank-group`` chooses them among the held-out subject's own group, from a grid
that reaches the impact's peak; ``uniss-shank-refine`` refines each contact per stride,
benchmarks/gait_shank_refine.py), ``uniss-back`` (the lower-back unit's steps and cadence, with
and without its gyroscope, with mobgap's default pipeline when it is installed),
``simulator`` (5 seeds against the simulator's truth), and the foot sections of
``benchmarks/gait_feet_validation.py`` (``gaitmap-foot``, ``gaitpdb-pressure``, ``daphnet-fog``,
``simulator-fog``, ``ecnsole``) and ``daphnet-steps``, ``simulator-steps``
(benchmarks/gait_steps_validation.py: the steps of unknown side).
Prints the Markdown tables of VALIDATION.md.
"""

from __future__ import annotations

import argparse
import dataclasses
import itertools
import sys
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from functools import cache
from pathlib import Path
from typing import Any

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from tests.gait.datasets import (  # noqa: E402
    UNISS_SUBJECTS,
    body_signal,
    uniss_group,
    uniss_passes,
    uniss_recording,
)
from tests.gait.walkway import Comparison, cadence_spm, compare_pass  # noqa: E402

from gaitscope import gait, process  # noqa: E402
from gaitscope.gait._config import plan_of_mapping  # noqa: E402
from gaitscope.gait._signal import lowpass  # noqa: E402
from gaitscope.pipeline import Result  # noqa: E402

GROUPS = ("elderly", "stroke")
#: Candidate parameters, chosen leave-one-subject-out (never on the subject scored).
EVENT_GRID: dict[str, list[Any]] = {"impact_fraction": [0.4, 0.5, 0.6, 0.7, 0.8]}
#: ``--section uniss-shank-nested``: the contact detector's filter bands chosen in the folds too.
NESTED_EVENT_GRID: dict[str, list[Any]] = {
    "impact_envelope_hz": [15.0, 25.0, 40.0],
    "impact_filter_hz": [5.0, 10.0, 15.0],
    **EVENT_GRID,
}
#: ``--section uniss-shank-group``: the nested grid with onsets up to the impact's peak, chosen
#: on the held-out subject's own group only (elderly on elderly, stroke on stroke).
GROUP_EVENT_GRID: dict[str, list[Any]] = {
    **NESTED_EVENT_GRID,
    "impact_fraction": [*EVENT_GRID["impact_fraction"], 0.9, 0.95],
}
LENGTH_GRID: dict[str, list[Any]] = {
    "ankle_distance_m": [0.04, 0.06, 0.08, 0.10, 0.12, 0.14],
    "mid_stance_fraction": [0.4, 0.5, 0.6],
}


def table(header: list[str], rows: list[list[Any]]) -> None:
    """Print a Markdown table."""
    print("| " + " | ".join(header) + " |")
    print("|" + "|".join("---" for _ in header) + "|")
    for row in rows:
        print("| " + " | ".join(_cell(c) for c in row) + " |")
    print()


def _cell(value: Any) -> str:
    if isinstance(value, float):
        return (
            "–"
            if not np.isfinite(value)
            else f"{value:.1f}"
            if abs(value) >= 10
            else f"{value:.2f}"
        )
    return str(value)


@cache
def processed(subject: str) -> Result:
    """The UNISS recording of one subject, processed with the defaults."""
    return process(uniss_recording(subject))


@dataclass(frozen=True)
class Detection:
    """What a method reports for one recording: contacts (s) and measured strides."""

    contacts: np.ndarray
    strides: list[tuple[float, float, str, float]]


def gaitscope_detection(subject: str, config: Mapping[str, Any]) -> Detection:
    """GaitScope's contacts (those of measured strides) and strides on one subject."""
    st = gait.analyse(processed(subject), config).strides
    measured = ~st["excluded"]
    contacts = np.unique(np.concatenate([st["ic_s"][measured], st["next_ic_s"][measured]]))
    length = st["stride_length"] if "stride_length" in st else np.full(len(st), np.nan)
    rows = np.flatnonzero(measured)
    strides = [(st["ic_s"][i], st["next_ic_s"][i], st["side"][i], length[i]) for i in rows]
    return Detection(contacts, strides)


def naive_detection(subject: str) -> Detection:
    """The issue's naive baseline: first minimum of the 5 Hz low-passed shank rate after each
    mid-swing peak (peaks above 50 deg/s, 0.4 s apart), no tuning, no stride checks."""
    rec = uniss_recording(subject)
    contacts, strides = [], []
    for side in ("left", "right"):
        rate = lowpass(body_signal(rec, f"{side}_shank", "gyr")[:, 1], 5.0, rec.fs)
        peaks = [
            i for i in range(1, rate.shape[0] - 1)
            if rate[i] > 50 and rate[i] >= rate[i - 1] and rate[i] > rate[i + 1]
        ]  # fmt: skip
        kept: list[int] = []
        for i in peaks:
            if kept and i - kept[-1] < 0.4 * rec.fs:
                if rate[i] > rate[kept[-1]]:
                    kept[-1] = i
                continue
            kept.append(i)
        side_ic = []
        for i in kept:
            j = i + 1
            while j < rate.shape[0] - 1 and not (rate[j] < rate[j - 1] and rate[j] <= rate[j + 1]):
                j += 1
            side_ic.append(rec.time[j])
        contacts += side_ic
        strides += [(a, b, side, np.nan) for a, b in itertools.pairwise(side_ic)]
    return Detection(np.sort(np.array(contacts)), strides)


def compare(subject: str, det: Detection, offset_s: float = 0.0) -> Comparison:
    """Pooled comparison of every walkway pass of one subject."""
    out = Comparison()
    for p in uniss_passes(subject):
        out.add(compare_pass(p, det.contacts, det.strides, offset_s))
    return out


def _configs(event: dict[str, Any], length: dict[str, Any] | None = None) -> dict[str, Any]:
    cfg: dict[str, Any] = {"events": {"shank": {"shank_gyro": event}}}
    if length is not None:
        cfg["parameters"] = {"shank_stride_length": length}
    return cfg


def _grid(grid: dict[str, list[Any]]) -> list[dict[str, Any]]:
    return [dict(zip(grid, combo, strict=True)) for combo in itertools.product(*grid.values())]


def _event_score(per_subject: list[Comparison]) -> float:
    """Mean stride-time MAE of the subjects + pooled timing SD (ms) + 100 ms per % of
    contacts missed or false."""
    pooled = Comparison()
    for c in per_subject:
        pooled.add(c)
    m = pooled.metrics()
    missed = pooled.n_reference - pooled.n_matched
    mae = float(np.mean([c.metrics()["duration_mae_ms"] for c in per_subject]))
    return mae + m["timing_sd_ms"] + 100.0 * (missed + pooled.n_false) / pooled.n_reference


def _pooled(subjects: list[str], fn: Callable[[str], Comparison]) -> Comparison:
    out = Comparison()
    for s in subjects:
        out.add(fn(s))
    return out


Key = tuple[tuple[str, Any], ...]


def _key(params: dict[str, Any]) -> Key:
    return tuple(sorted(params.items()))


@cache
def _detect(event: Key, length: Key, subject: str) -> Detection:
    return gaitscope_detection(subject, _configs(dict(event), dict(length) or None))


def _choose_events(train: list[str], grid: dict[str, list[Any]]) -> tuple[Key, float]:
    """The event parameters with the best score on ``train``, and the clock offset (s): the
    median timing bias of the training subjects."""
    scores = {
        _key(e): _event_score([compare(s, _detect(_key(e), (), s)) for s in train])
        for e in _grid(grid)
    }
    best = min(scores, key=lambda k: scores[k])
    biases = [compare(s, _detect(best, (), s)).metrics()["timing_bias_ms"] for s in train]
    return best, float(np.median(biases)) / 1000.0


def _choose_length(train: list[str], event: Key, offset: float) -> Key:
    """The stride-length parameters with the smallest pooled MAE (%) on ``train``."""

    def mae(p: dict[str, Any]) -> float:
        pooled = _pooled(train, lambda s: compare(s, _detect(event, _key(p), s), offset))
        return pooled.metrics()["length_mae_pct"]

    return _key(min(_grid(LENGTH_GRID), key=mae))


def loso_shank(
    grid: dict[str, list[Any]], same_group: bool = False
) -> tuple[dict[str, Comparison], dict[str, Comparison], list[list[Any]]]:
    """Held-out comparisons per group (every subject scored with parameters and clock offset
    chosen on the other six, or with ``same_group`` on the others of its group), the same
    without removing the offset, and the choices."""
    held = {g: Comparison() for g in GROUPS}
    raw = {g: Comparison() for g in GROUPS}
    chosen: list[list[Any]] = []
    for subject in UNISS_SUBJECTS:
        train = [s for s in UNISS_SUBJECTS if s != subject
                 and (not same_group or uniss_group(s) == uniss_group(subject))]  # fmt: skip
        event, offset = _choose_events(train, grid)
        length = _choose_length(train, event, offset)
        found = _detect(event, length, subject)
        held[uniss_group(subject)].add(compare(subject, found, offset))
        raw[uniss_group(subject)].add(compare(subject, found, 0.0))
        chosen.append(
            [subject, *dict(event).values(), *dict(length).values(), round(1000 * offset)]
        )
    return held, raw, chosen


def section_uniss_shank(grid: dict[str, list[Any]] = EVENT_GRID, same_group: bool = False) -> None:
    """Shank units vs the GAITRite walkway, per group (event parameters chosen on ``grid``,
    with ``same_group`` on the held-out subject's group only)."""
    print("### Shank units vs the GAITRite walkway (UNISS-UNIGE)\n")
    held, raw, chosen = loso_shank(grid, same_group)
    naive = {
        g: _pooled(
            [s for s in UNISS_SUBJECTS if uniss_group(s) == g],
            lambda s: compare(s, naive_detection(s)),
        )
        for g in GROUPS
    }
    header = ["group", "method", "IC sensitivity %", "false contacts", "timing bias ms",
              "timing SD ms", "stride time MAE ms", "stride length MAE %",
              "stride length bias ± SD %", "gait speed MAE %", "strides"]  # fmt: skip
    rows = []
    for g in GROUPS:
        for name, c in (
            ("naive baseline", naive[g]),
            ("GaitScope, raw clock", raw[g]),
            ("GaitScope, held-out", held[g]),
        ):
            m = c.metrics()
            spread = (
                f"{m['length_bias_pct']:+.2f} ± {m['length_sd_pct']:.2f}"
                if "length_bias_pct" in m
                else "–"
            )
            rows.append([g, name, m["sensitivity_pct"], int(m["false"]), m["timing_bias_ms"],
                         m["timing_sd_ms"], m["duration_mae_ms"], m.get("length_mae_pct", np.nan),
                         spread, m.get("velocity_mae_pct", np.nan),
                         int(m["n_strides"])])  # fmt: skip
    table(header, rows)
    print("Parameters chosen per held-out subject (on the other six):\n")
    table(["held out", *sorted(grid), *sorted(LENGTH_GRID), "clock offset ms"], chosen)


#: Trunk step-detector parameters, chosen leave-one-subject-out on the per-pass cadence.
TRUNK_GRID: dict[str, list[Any]] = {
    "step_prominence": [0.1, 0.2, 0.3],
    "min_periodicity": [0.1, 0.2, 0.3],
}


@dataclass
class Steps:
    """Per-pass step comparison of one method on one subject."""

    contacts: Comparison
    cadence_error: list[float]


def compare_steps(subject: str, contacts: np.ndarray) -> Steps:
    """Contacts and per-pass cadence (60·(n − 1)/(last − first), both systems) of one subject;
    a detected contact belongs to a pass within a quarter stride of its first and last."""
    out = Steps(Comparison(), [])
    for p in uniss_passes(subject):
        out.contacts.add(compare_pass(p, contacts, []))
        margin = 0.25 * float(np.median(p.stride_duration))
        inside = contacts[(contacts >= p.start_s - margin) & (contacts <= p.end_s + margin)]
        out.cadence_error.append(cadence_spm(inside) - cadence_spm(p.contacts))
    return out


def trunk_contacts(subject: str, params: Mapping[str, Any]) -> np.ndarray:
    """GaitScope's lower-back initial contacts (the trunk unit alone, as without leg units)."""
    res = processed(subject)
    cfg = {"events": {"shank": {}, "trunk": {"trunk_acc": dict(params)}}}
    ev = gait.analyse(res, cfg).events
    return np.asarray(
        ev["time_s"][(ev["unit"] == "lower_back") & (ev["kind"] == "initial_contact")]
    )


@cache
def _step_bout_contacts(subject: str, key: Key) -> np.ndarray:
    res = processed(subject)
    cfg = {"events": {"shank": {}, "trunk": {"trunk_acc": dict(key)}}}
    plan = plan_of_mapping(cfg, res.recording.device.gait, "device gait defaults")
    units = {  # the lower-back gyroscope (and magnetometer) dropped after reading
        u: dataclasses.replace(g, gyr=None, mag=None) if u == "lower_back" else g
        for u, g in gait.units_from_result(res, plan.orientation).items()
    }
    out = gait.analyse_units(units, plan)
    ev = out.events
    t = np.asarray(ev["time_s"][(ev["unit"] == "lower_back") & (ev["kind"] == "initial_contact")])
    inside = np.zeros(t.shape[0], dtype=bool)
    for start, end in zip(out.bouts["start_s"], out.bouts["end_s"], strict=True):
        inside |= (t >= start - 1e-9) & (t <= end + 1e-9)
    return t[inside]


def step_bout_contacts(subject: str, params: Mapping[str, Any]) -> np.ndarray:
    """The lower-back unit without its gyroscope: the contacts inside the walking bouts of
    steps whose sides are unknown (those its cadence and walking time come from)."""
    return _step_bout_contacts(subject, _key(dict(params)))


def mobgap_dataset(subject: str, impaired: bool) -> tuple[Any, Any, np.ndarray] | None:
    """mobgap's input for one subject — its Mobilise-D pipeline class (Healthy, or Impaired)
    and the lower-back data as its dataset — and the samples' times; None when mobgap is not
    installed. UNISS axes are already mobgap's sensor frame (x up, y medio-lateral, z
    forward); acc in m/s², gyr in deg/s."""
    try:
        import pandas as pd
        from mobgap.data import GaitDatasetFromData
        from mobgap.pipeline import MobilisedPipelineHealthy, MobilisedPipelineImpaired
    except ImportError:
        return None
    rec = uniss_recording(subject)
    acc = body_signal(rec, "lower_back", "acc")
    gyr = body_signal(rec, "lower_back", "gyr")
    # back from body axes (x forward, y right, z down) to mobgap's (x up, y, z forward)
    g = 9.80665
    cols = {"acc_x": -acc[:, 2] * g, "acc_y": acc[:, 1] * g, "acc_z": acc[:, 0] * g,
            "gyr_x": -gyr[:, 2], "gyr_y": gyr[:, 1], "gyr_z": gyr[:, 0]}  # fmt: skip
    ds = GaitDatasetFromData(
        {subject: {"LowerBack": pd.DataFrame(cols)}}, rec.fs,
        {subject: {"height_m": 1.70, "sensor_height_m": 0.93,
                   "cohort": "PFF" if impaired else "HA"}},
        {subject: {"measurement_condition": "laboratory"}}, single_sensor_name="LowerBack",
    )  # fmt: skip
    pipeline = MobilisedPipelineImpaired if impaired else MobilisedPipelineHealthy
    return pipeline, ds, rec.time


def run_mobgap(pipeline: Any, ds: Any, time: np.ndarray) -> np.ndarray:
    """The initial contacts (s) a new instance of mobgap's pipeline finds in its dataset (what
    the speed benchmark times: the data are read and converted before)."""
    ics = pipeline().safe_run(ds[0]).raw_ic_list_
    return np.sort(time[np.asarray(ics["ic"], dtype=int)]) if len(ics) else np.zeros(0)


def mobgap_contacts(subject: str, impaired: bool) -> np.ndarray | None:
    """mobgap's initial contacts of one subject's lower-back data (:func:`mobgap_dataset`);
    None when mobgap is not installed."""
    found = mobgap_dataset(subject, impaired)
    return None if found is None else run_mobgap(*found)


def _cadence_score(steps: list[Steps]) -> float:
    errors = np.abs(np.concatenate([s.cadence_error for s in steps]))
    return float(np.mean(np.where(np.isfinite(errors), errors, 100.0)))


def section_uniss_back() -> None:
    """The lower-back unit alone: contacts and per-pass cadence vs the walkway."""
    print("### Lower back vs the GAITRite walkway (UNISS-UNIGE): steps and cadence\n")
    methods: dict[str, dict[str, list[Steps]]] = {}
    chosen: dict[str, list[Any]] = {}
    for name, contacts_of in (
        ("GaitScope trunk_acc, held-out", trunk_contacts),
        ("GaitScope trunk_acc without gyroscope (step bouts), held-out", step_bout_contacts),
    ):
        held: dict[str, list[Steps]] = {g: [] for g in GROUPS}
        for subject in UNISS_SUBJECTS:
            train = [s for s in UNISS_SUBJECTS if s != subject]
            best = min(
                _grid(TRUNK_GRID),
                key=lambda p: _cadence_score([compare_steps(s, contacts_of(s, p)) for s in train]),
            )
            chosen.setdefault(subject, [subject]).extend(best.values())
            held[uniss_group(subject)].append(compare_steps(subject, contacts_of(subject, best)))
        methods[name] = held
    for impaired, name in (
        (False, "mobgap MobilisedPipelineHealthy"),
        (True, "mobgap MobilisedPipelineImpaired"),
    ):
        found = {s: mobgap_contacts(s, impaired) for s in UNISS_SUBJECTS}
        if any(v is None for v in found.values()):
            print(f"({name}: mobgap is not installed in this environment)\n")
            continue
        methods[name] = {
            g: [compare_steps(s, found[s]) for s in UNISS_SUBJECTS if uniss_group(s) == g]  # type: ignore[arg-type]
            for g in GROUPS
        }
    rows = []
    for g in GROUPS:
        for name, per_group in methods.items():
            pooled = _pooled_steps(per_group[g])
            m = pooled.contacts.metrics()
            err = np.abs(np.asarray(pooled.cadence_error))
            err = np.where(np.isfinite(err), err, np.inf)
            rows.append([g, name, m["sensitivity_pct"], int(m["false"]), m["timing_bias_ms"],
                         m["timing_sd_ms"], float(np.mean(err)), float(np.max(err)),
                         f"{int(np.sum(err <= 1))}/{err.shape[0]}"])  # fmt: skip
    table(["group", "method", "IC sensitivity %", "false contacts", "timing bias ms",
           "timing SD ms", "cadence MAE steps/min", "worst pass steps/min",
           "passes within 1 step/min"], rows)  # fmt: skip
    print("Trunk parameters chosen per held-out subject (with / without the gyroscope):\n")
    table(["held out", *TRUNK_GRID, *(f"{k} (no gyroscope)" for k in TRUNK_GRID)],
          list(chosen.values()))  # fmt: skip


def _pooled_steps(steps: list[Steps]) -> Steps:
    out = Steps(Comparison(), [])
    for s in steps:
        out.contacts.add(s.contacts)
        out.cadence_error.extend(s.cadence_error)
    return out


SIM_SEEDS = range(1, 6)
SIM_WALKERS = {"default walker": {}, "Parkinsonian preset": {"preset": "parkinson"}}


#: The simulator's leg model for the simulator section (``--leg-model``).
SIM_LEG_MODEL = {"leg_model": "hanging"}


def section_simulator() -> None:
    """GaitWatch recordings simulated over 5 seeds per walker, against the simulator's truth."""
    from tests.gait.simulated import score_simulation

    print("### Simulated GaitWatch recordings vs the simulator's truth\n")
    print(f"leg model: {SIM_LEG_MODEL['leg_model']}\n")
    header = ["walker", "seed", "IC mean abs ms", "FC mean abs ms", "stride length MAE %",
              "cadence error steps/min", "arm swing SI: truth / GaitScope %",
              "knee flexion at IC error deg", "freezes in truth", "strides while standing",
              "strides measured / steady in truth"]  # fmt: skip
    rows = []
    for walker, params in SIM_WALKERS.items():
        for seed in SIM_SEEDS:
            sc = score_simulation(seed, duration_s=120.0, **{**params, **SIM_LEG_MODEL})
            rows.append([walker, seed, sc.ic_mae_ms, sc.fc_mae_ms, sc.length_mae_pct,
                         sc.cadence_error_spm, f"{sc.arm_si_truth:.1f} / {sc.arm_si:.1f}",
                         sc.knee_ic_error_deg, sc.freezes, sc.strides_standing,
                         f"{sc.n_measured} / {sc.n_steady}"])  # fmt: skip
    table(header, rows)


SECTIONS: dict[str, Callable[[], None]] = {
    "simulator": section_simulator,
    "uniss-shank": section_uniss_shank,
    "uniss-shank-nested": lambda: section_uniss_shank(NESTED_EVENT_GRID),
    "uniss-shank-group": lambda: section_uniss_shank(GROUP_EVENT_GRID, same_group=True),
    "uniss-back": section_uniss_back,
}


def _refine_section() -> None:
    """``--section uniss-shank-refine`` (benchmarks/gait_shank_refine.py)."""
    from gait_shank_refine import section_uniss_shank_refine

    section_uniss_shank_refine()


SECTIONS["uniss-shank-refine"] = _refine_section


def _feet_sections() -> dict[str, Callable[[], None]]:
    """The foot-IMU, pressure, freezing and ECnsole sections (gait_feet_validation.py)."""
    from gait_feet_validation import FEET_SECTIONS

    return FEET_SECTIONS


SECTIONS.update(_feet_sections())


def _step_sections() -> dict[str, Callable[[], None]]:
    """Steps whose sides are unknown on Daphnet (gait_steps_validation.py)."""
    from gait_steps_validation import STEP_SECTIONS

    return STEP_SECTIONS


SECTIONS.update(_step_sections())


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--section", choices=list(SECTIONS), action="append")
    parser.add_argument(
        "--leg-model", choices=("hanging", "planted"), default="hanging",
        help="the simulator's leg model for --section simulator (default hanging)",
    )  # fmt: skip
    args = parser.parse_args()
    SIM_LEG_MODEL["leg_model"] = args.leg_model
    for name in args.section or list(SECTIONS):
        SECTIONS[name]()


if __name__ == "__main__":
    main()

"""The lower-back unit alone vs the GAITRite walkway (UNISS-UNIGE): steps and per-pass
cadence, with and without its gyroscope, beside mobgap's default pipelines when mobgap is
installed (``--section uniss-back``; ``bench_gait.py lower_back`` times the same mobgap run)."""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping
from dataclasses import dataclass
from functools import cache
from typing import Any

import numpy as np
from tests.gait.datasets import (
    UNISS_SUBJECTS,
    body_signal,
    uniss_group,
    uniss_passes,
    uniss_recording,
)
from tests.gait.walkway import Comparison, cadence_spm, compare_pass

from gait_sections.common import GROUPS, Key, _grid, _key, processed, table
from gaitscope import gait
from gaitscope.gait._config import plan_of_mapping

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

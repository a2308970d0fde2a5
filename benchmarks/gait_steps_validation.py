"""Steps whose sides are unknown (VALIDATION.md, lower back): the Daphnet recordings.

``--section daphnet-steps`` of ``benchmarks/gait_validation.py``: each Daphnet recording
(Parkinson's disease; ankle, thigh and trunk accelerometers, no gyroscope) analysed with the
defaults. No step reference exists: the steps, bouts, walking time and cadence are reported
for plausibility, beside the recording's labelled experiment time (video label 1 or 2) and
its labelled freezing time.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from gaitscope import gait, process


def section_daphnet_steps() -> None:
    """Per Daphnet recording: steps, bouts, walking time and cadence from the trunk's steps."""
    from tests.gait.foot_datasets import DAPHNET_FILES, read_daphnet

    from gait_validation import table

    print("### Daphnet (Parkinson's disease, accelerometers only): steps of unknown side\n")
    rows = []
    for name in DAPHNET_FILES:
        rec = read_daphnet(name)
        out = gait.analyse(process(rec))
        label = np.asarray(rec.raw("trunk", "reference")["freeze_label"])
        ev = out.events
        found = int(((ev["unit"] == "trunk") & (ev["kind"] == "initial_contact")).sum())
        bouts = out.bouts
        # walking time inside the labelled experiment: each bout's samples labelled 1 or 2
        in_experiment = 0.0
        for start, end in zip(bouts["start_s"], bouts["end_s"], strict=True):
            inside = (rec.time >= start) & (rec.time < end)
            in_experiment += float((label[inside] > 0).sum()) / rec.fs
        per_bout = np.asarray(bouts["cadence_spm"], dtype=float)
        rows.append([
            name, f"{rec.time[-1] - rec.time[0]:.0f}", f"{(label > 0).sum() / rec.fs:.0f}",
            f"{(label == 2).sum() / rec.fs:.0f}", found, int(out.value("n_steps")), len(bouts),
            f"{out.value('walking_time_s'):.0f}", f"{in_experiment:.0f}",
            out.value("step_cadence_spm"),
            f"{np.min(per_bout):.0f}-{np.max(per_bout):.0f}" if per_bout.size else "-",
            len(out.strides),
        ])  # fmt: skip
    table(["recording", "duration s", "experiment s (label 1-2)", "freezing s (label 2)",
           "steps found", "steps in bouts", "bouts", "walking time s",
           "walking time in the experiment s", "cadence steps/min", "bout cadences steps/min",
           "strides"], rows)  # fmt: skip


STEP_SECTIONS: dict[str, Callable[[], None]] = {"daphnet-steps": section_daphnet_steps}

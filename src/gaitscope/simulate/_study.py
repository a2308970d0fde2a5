"""A simulated study (:mod:`gaitscope.study`): recordings, a manifest and a study file.

Used by the tests and benchmarks, and to try ``gaitscope study run`` without data:

>>> from gaitscope.simulate import write_demo_study
>>> write_demo_study("demo-study", n_recordings=20, corrupt=2)   # doctest: +SKIP
PosixPath('demo-study/study.yaml')
"""

from __future__ import annotations

import csv
from pathlib import Path

GROUPS = ("PD", "HC")
CONDITIONS = ("normal", "fast")


def write_demo_study(
    folder: str | Path,
    n_recordings: int = 20,
    *,
    corrupt: int = 0,
    duration_s: float = 20.0,
    device: str = "ecnsole",
    seed: int = 0,
    fs_hz: float = 0.0,
) -> Path:
    """Write ``n_recordings`` simulated recordings (the last ``corrupt`` of them unreadable),
    ``manifest.csv`` (path, subject, session, condition, group, site) and ``study.yaml``.

    Subjects walk at speeds and cadences that differ by group and condition, so the cohort
    plots have something to show. ``fs_hz`` the sampling rate (0: the device's own; the
    ECnsole's 20 Hz gives stride times but no foot trajectory — no stride length or gait
    speed — below the 100 Hz it needs). Returns the study file's path.
    """
    from gaitscope.devices import load_device
    from gaitscope.simulate import format_for, simulate

    folder = Path(folder)
    (folder / "data").mkdir(parents=True, exist_ok=True)
    spec = load_device(device)
    ext = ".mat" if spec.format.kind == "gaitwatch" else ".csv"
    rows = []
    for i in range(n_recordings):
        group, condition = GROUPS[(i // 2) % 2], CONDITIONS[i % 2]
        subject = f"S{i // 2 + 1:02d}"
        path = folder / "data" / f"{subject}_{condition}{ext}"
        if i >= n_recordings - corrupt:
            # unreadable: text that is no device's format, or an empty file
            path.write_bytes(b"" if (i % 2) else b"this is not a recording\n1;2;3\n")
        else:
            speed = (0.9 if group == "PD" else 1.2) * (1.25 if condition == "fast" else 1.0)
            cadence = (100.0 if group == "PD" else 110.0) * (1.1 if condition == "fast" else 1.0)
            sim = simulate(
                spec, seed=seed + i, duration_s=duration_s, speed_m_s=speed,
                cadence_spm=cadence, fs_hz=fs_hz,
            )  # fmt: skip
            sim.write(path, format_for(path, spec, None), truth=False)
        rows.append(
            {"path": f"data/{path.name}", "subject": subject, "session": "1",
             "condition": condition, "group": group, "site": "lab-A" if i % 3 else "lab-B"}
        )  # fmt: skip
    with open(folder / "manifest.csv", "w", newline="", encoding="utf-8") as f:
        writer = csv.DictWriter(f, fieldnames=list(rows[0]), lineterminator="\n")
        writer.writeheader()
        writer.writerows(rows)
    study = folder / "study.yaml"
    study.write_text(
        f"name: simulated cohort ({n_recordings} recordings)\n"
        "recordings:\n  manifest: manifest.csv\n"
        f"device: {device}\n"
        "outputs:\n  folder: results\n",
        encoding="utf-8",
    )
    return study

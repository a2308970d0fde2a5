"""The foot IMU's per-stride trajectory at low sampling rates (gaitmap's data resampled).

``GAITSCOPE_DATA=../shared/data .venv/bin/python benchmarks/gait_foot_rates.py`` (about 30 s
at load average 13). gaitmap's example foot IMUs (204.8 Hz, both feet) are resampled to each
rate at four phases (0, ¼, ½, ¾ of the new sampling period) and read through a copy of
``benchmarks/devices/gaitmap-imu.yaml`` with that ``sampling_rate_hz``; GaitScope's foot
pipeline (defaults, pressure detector off, the low-rate guard off so that the values are
measured) runs on each. Two samplers:

* **point** — each sample is the signal's value at its instant (linear interpolation between
  the 204.8 Hz samples): a sensor read without an anti-aliasing filter, as the review did;
* **averaging** — each sample is the signal's mean over its sampling period (centred on its
  instant): an integrating sampler, the ideal anti-aliasing a sensor's averaging filter gives;
* **point, spline to 204.8 Hz** — the point samples interpolated back onto the original
  204.8 Hz instants by a not-a-knot cubic spline before the analysis (integration on a finer
  grid); **… accelerometer only** / **… gyroscope only** — only that sensor's channels so
  (the other at 204.8 Hz): which sensor's low rate breaks the stride.

Per reference stride (the 57 motion-capture strides of ``stride_events_sample.csv``, matched
as in VALIDATION.md "Foot IMUs vs motion capture"): stride length against the heel marker
(MAE, largest error, and the bias of the walk's mean stride length), turning angle against
the markers' heading change, and stride length, foot clearance and toe-off angle against the
same stride at the original 204.8 Hz (clearance and foot pitch have no marker reference
here). Per rate the worst of its phases (largest MAE, largest single error).
"""

from __future__ import annotations

import csv
import sys
import tempfile
from pathlib import Path
from typing import Any

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from tests.gait.foot_datasets import (  # noqa: E402
    DEVICES,
    GAITMAP_FS,
    MocapStride,
    _match,
    gaitmap_dir,
    gaitmap_strides,
)

import gaitscope  # noqa: E402
from gaitscope import gait, process  # noqa: E402

RATES = (20.0, 25.0, 40.0, 50.0, 64.0, 80.0, 100.0, 128.0)
PHASES = (0.0, 0.25, 0.5, 0.75)  # of the new sampling period
SAMPLERS = ("point", "averaging")
#: The spline variants (sampler name -> the channels replaced: 0-5 accelerometer, 6-11 gyroscope).
SPLINED = {
    "point, spline to 204.8 Hz": slice(0, 12),
    "point, spline to 204.8 Hz, accelerometer only": slice(0, 6),
    "point, spline to 204.8 Hz, gyroscope only": slice(6, 12),
}
SPLINE_RATES = (20.0, 50.0)
#: The per-stride values compared.
COLUMNS = ("stride_length", "foot_clearance", "turning_angle", "toe_off_angle")
#: Foot pipeline only, every value measured whatever the rate.
CONFIG: dict[str, Any] = {
    "disabled": ["pressure_insole"],
    "parameters": {"foot_trajectory": {"min_sampling_rate_hz": 1.0}},
}
#: Trustworthy per-stride stride lengths: MAE and largest single error against the markers (m).
MAX_MAE_M, MAX_ERROR_M = 0.05, 0.20


def _imu() -> tuple[list[str], list[str], np.ndarray]:
    with open(gaitmap_dir() / "imu_sample.csv", newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], rows[1], np.array(rows[2:], dtype=np.float64)


def resample(values: np.ndarray, fs: float, phase: float, sampler: str) -> tuple[np.ndarray, float]:
    """The (M, 12) channels of ``values`` (sample number, then 12 channels at 204.8 Hz) at
    ``fs`` Hz and the first sample's time (s); ``phase`` a fraction of the new period."""
    t0 = values[:, 0] / GAITMAP_FS
    x = values[:, 1:]
    period = 1.0 / fs
    start = (phase + (1.0 if sampler == "averaging" else 0.0)) * period
    t = np.arange(start, t0[-1] - period, period)
    if sampler == "point":
        return np.column_stack([np.interp(t, t0, x[:, c]) for c in range(x.shape[1])]), t[0]
    area = np.vstack([np.zeros(x.shape[1]), np.cumsum(0.5 * (x[1:] + x[:-1]) / GAITMAP_FS, 0)])
    hi = np.column_stack([np.interp(t + period / 2, t0, area[:, c]) for c in range(x.shape[1])])
    lo = np.column_stack([np.interp(t - period / 2, t0, area[:, c]) for c in range(x.shape[1])])
    return (hi - lo) / period, t[0]


def splined(
    values: np.ndarray, fs: float, phase: float, channels: slice
) -> tuple[np.ndarray, float]:
    """The original 204.8 Hz channels with ``channels`` replaced by their point samples at
    ``fs`` interpolated back by a not-a-knot cubic spline (within the samples' span), and
    the first sample's time (s)."""
    from scipy.interpolate import CubicSpline

    x, start = resample(values, fs, phase, "point")
    t = start + np.arange(x.shape[0]) / fs
    t0 = values[:, 0] / GAITMAP_FS
    inside = (t0 >= t[0]) & (t0 <= t[-1])
    out = values[inside, 1:].copy()
    out[:, channels] = CubicSpline(t, x, axis=0)(t0[inside])[:, channels]
    return out, float(t0[inside][0])


def _write(folder: Path, header: tuple[list[str], list[str]], x: np.ndarray, fs: float) -> Path:
    path = folder / f"imu_{fs:g}.csv"
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerows(header)
        w.writerows([k, *(f"{v:.6f}" for v in row)] for k, row in enumerate(x))
    device = folder / f"gaitmap-imu-{fs:g}.yaml"
    text = (DEVICES / "gaitmap-imu.yaml").read_text()
    device.write_text(text.replace("sampling_rate_hz: 204.8", f"sampling_rate_hz: {fs:g}"))
    return path


def per_stride(
    path: Path, device: Path | None, offset: float, refs: list[MocapStride]
) -> np.ndarray:
    """(57, 4) :data:`COLUMNS` of the GaitScope stride matched to each reference (NaN where
    none); ``offset`` (s) the recording's first sample on the 204.8 Hz clock."""
    rec = gaitscope.read(path, device) if device else gaitscope.read(path)
    st = gait.analyse(process(rec), CONFIG).strides
    table = {k: np.asarray(st[k]) for k in ("side", "excluded")}
    table["ic_s"] = np.asarray(st["ic_s"]) + offset
    table["next_ic_s"] = np.asarray(st["next_ic_s"]) + offset
    out = np.full((len(refs), len(COLUMNS)), np.nan)
    for i, r in enumerate(refs):
        k = _match(table, r)
        if k is not None and not table["excluded"][k]:
            out[i] = [st[c][k] for c in COLUMNS]
    return out


def scores(values: np.ndarray, base: np.ndarray, refs: list[MocapStride]) -> dict[str, float]:
    """Errors of one run's per-stride values (see the module docstring)."""
    length = np.array([r.length_m for r in refs])
    heading = np.array([r.heading_deg for r in refs])
    err = values[:, 0] - length
    ok = np.isfinite(err)
    d = np.abs(values - base)
    side = np.array([r.side for r in refs])
    per_foot = {
        f"{foot}_ok": float(np.mean(np.abs(err[ok & (side == foot)])) <= MAX_MAE_M
                            and np.max(np.abs(err[ok & (side == foot)])) <= MAX_ERROR_M)
        for foot in ("left", "right")
    }  # fmt: skip
    return {
        **per_foot,
        "n": int(ok.sum()),
        "len_mae": float(np.mean(np.abs(err[ok]))),
        "len_max": float(np.max(np.abs(err[ok]))),
        "mean_bias_pct": float(100 * (np.mean(values[ok, 0]) / np.mean(length[ok]) - 1)),
        "len_vs_orig": float(np.nanmean(d[:, 0])),
        "clearance_vs_orig": float(np.nanmean(d[:, 1])),
        "turn_mae": float(np.nanmean(np.abs(values[:, 2] - heading))),
        "toe_off_vs_orig": float(np.nanmean(d[:, 3])),
    }


def trustworthy(s: dict[str, float]) -> bool:
    """The criterion: stride-length MAE ≤ 5 cm and no stride off by more than 20 cm."""
    return s["len_mae"] <= MAX_MAE_M and s["len_max"] <= MAX_ERROR_M


def _row(sampler: str, fs: float, runs: list[dict[str, float]]) -> list[str]:
    worst = {k: max(r[k] for r in runs) for k in runs[0]}
    bias = max((r["mean_bias_pct"] for r in runs), key=abs)
    ok = all(trustworthy(r) for r in runs)
    feet = ["yes" if all(r[f"{foot}_ok"] for r in runs) else "no" for foot in ("left", "right")]
    return [
        sampler, f"{fs:g}", f"{len(runs)}", f"{min(r['n'] for r in runs)}",
        f"{100 * worst['len_mae']:.1f}", f"{100 * worst['len_max']:.1f}", f"{bias:+.1f}",
        f"{100 * worst['len_vs_orig']:.1f}", f"{100 * worst['clearance_vs_orig']:.1f}",
        f"{worst['turn_mae']:.1f}", f"{worst['toe_off_vs_orig']:.1f}", "yes" if ok else "no",
        " / ".join(feet),
    ]  # fmt: skip


def lowest_rate(rows: list[list[str]], foot: str, start: str | None = None) -> str | None:
    """The lowest rate of ``rows`` (point-sampled table rows, rates increasing) from which on
    every rate is trustworthy on ``foot``'s strides alone; with ``start``, that rate if every
    rate from ``start`` up is, else None."""
    column = ("left", "right").index(foot)
    good = [r[-1].split(" / ")[column] == "yes" for r in rows]
    rates = [r[1] for r in rows]
    if start is not None:
        k = rates.index(start)
        return start if all(good[k:]) else None
    return next((rates[k] for k in range(len(rows)) if all(good[k:])), None)


def main() -> None:
    refs = gaitmap_strides()
    head, axes, values = _imu()
    base = per_stride(gaitmap_dir() / "imu_sample.csv", DEVICES / "gaitmap-imu.yaml", 0.0, refs)
    rows = [_row("original", GAITMAP_FS, [scores(base, base, refs)])]
    with tempfile.TemporaryDirectory() as tmp:
        for sampler in SAMPLERS:
            for fs in RATES:
                runs = []
                for phase in PHASES:
                    x, offset = resample(values, fs, phase, sampler)
                    path = _write(Path(tmp), (head, axes), x, fs)
                    device = Path(tmp) / f"gaitmap-imu-{fs:g}.yaml"
                    runs.append(scores(per_stride(path, device, offset, refs), base, refs))
                rows.append(_row(sampler, fs, runs))
                print(" | ".join(rows[-1]), file=sys.stderr, flush=True)
        for name, channels in SPLINED.items():
            for fs in SPLINE_RATES:
                runs = []
                for phase in PHASES:
                    x, offset = splined(values, fs, phase, channels)
                    path = _write(Path(tmp), (head, axes), x, GAITMAP_FS)
                    runs.append(scores(per_stride(path, DEVICES / "gaitmap-imu.yaml", offset,
                                                  refs), base, refs))  # fmt: skip
                rows.append(_row(name, fs, runs))
                print(" | ".join(rows[-1]), file=sys.stderr, flush=True)
    header = ["sampler", "rate Hz", "phases", "strides (fewest)", "length MAE cm",
              "largest length error cm", "mean length bias %", "length vs 204.8 Hz cm",
              "clearance vs 204.8 Hz cm", "turning angle MAE °", "toe-off angle vs 204.8 Hz °",
              "per-stride trustworthy", "left foot / right foot alone"]  # fmt: skip
    print("| " + " | ".join(header) + " |")
    print("|" + "---|" * len(header))
    for r in rows:
        print("| " + " | ".join(r) + " |")
    print(
        f"\nWorst of the phases per rate; trustworthy: on every phase stride-length MAE ≤ "
        f"{100 * MAX_MAE_M:g} cm and no stride off by more than {100 * MAX_ERROR_M:g} cm "
        "against the markers (the last column: the criterion on one foot's strides)."
    )
    point = [r for r in rows if r[0] == "point"]
    for foot, other in (("left", "right"), ("right", "left")):
        lowest = lowest_rate(point, foot)
        holds = lowest is not None and lowest_rate(point, other, lowest) == lowest
        print(f"Lowest point-sampled rate trustworthy from there up on the {foot} foot: "
              f"{lowest or 'none'} Hz; on the {other} foot (held out) it "
              f"{'holds' if holds else 'does not hold'}.")  # fmt: skip


if __name__ == "__main__":
    main()

"""UNISS-UNIGE shank contacts with a per-stride refinement, every choice held out (issue 14).

``benchmarks/gait_validation.py --section uniss-shank-refine``. For each held-out subject the
contact detector's parameters and the clock offset are chosen on the other six exactly as in
``--section uniss-shank-nested``; then each refinement moves every contact of every subject
(training and held out, with the fold's parameters) and the clock offset is chosen again on
the training subjects. Refinements, none using the reference:

* ``impact peak`` — the contact moved to the transient envelope's (parabola-refined) peak
  after it (a feature of the impact's shape instead of a share of its size);
* ``template aligned`` — the per-stride sub-sample alignment of the envelope around each
  contact (±150 ms) to the median of that side's own envelopes, by cross-correlation over
  ±30 ms (1 ms steps, parabola-refined), three rounds, the lags' median kept at zero: the
  whole transient's shape times each contact, not one crossing.

The last row chooses the refinement in each fold too, by the nested section's score on the
training subjects.
"""

from __future__ import annotations

from collections.abc import Callable
from functools import cache
from typing import Any

import numpy as np
from tests.gait.datasets import UNISS_SUBJECTS, uniss_group
from tests.gait.walkway import Comparison

from gaitscope.gait import units_from_result
from gaitscope.gait._signal import lowpass_many
from gaitscope.gait.events.shank_gyro import _impact_axes, _impact_magnitude

#: The window around each contact, the lags tried and the alignment rounds.
HALF_WINDOW_S = 0.15
MAX_LAG_S = 0.03
ROUNDS = 3


def _parabola(x: np.ndarray, j: int) -> float:
    """Sub-sample position of the extremum of ``x`` at ``j``."""
    if j <= 0 or j >= x.shape[0] - 1:
        return float(j)
    a, b, c = x[j - 1], x[j], x[j + 1]
    den = a - 2 * b + c
    return j + (float(np.clip(0.5 * (a - c) / den, -0.5, 0.5)) if den != 0 else 0.0)


def _envelope(subject: str, side: str, params: dict[str, Any]) -> tuple[np.ndarray, np.ndarray]:
    """Sample times and the impact envelope of one shank, with the fold's filter bands."""
    import gait_sections.uniss_shank as gv

    unit = units_from_result(gv.processed(subject))[f"{side}_shank"]
    axes = _impact_axes(unit, params["impact_filter_hz"])
    lows = lowpass_many(axes, [params["impact_filter_hz"]] * len(axes), unit.fs)
    env = _impact_magnitude(unit, axes, lows, params["impact_envelope_hz"])
    assert env is not None, "the UNISS shanks have accelerometers"
    return unit.time, env


def impact_peak(t: np.ndarray, env: np.ndarray, contacts: np.ndarray) -> np.ndarray:
    """Each contact moved to the envelope's refined peak in the 120 ms after it."""
    idx = np.arange(t.shape[0], dtype=np.float64)
    fs = 1.0 / float(np.median(np.diff(t)))
    out = contacts.copy()
    for k, c in enumerate(contacts):
        i = int(np.searchsorted(t, c))
        stop = min(env.shape[0], i + round(0.12 * fs))
        if stop - i < 3:
            continue
        out[k] = np.interp(_parabola(env, i + int(np.argmax(env[i:stop]))), idx, t)
    return out


def template_aligned(t: np.ndarray, env: np.ndarray, contacts: np.ndarray) -> np.ndarray:
    """Each contact moved by its envelope's lag against the side's median envelope."""
    z = (env - np.mean(env)) / np.std(env)
    grid = np.arange(-HALF_WINDOW_S, HALF_WINDOW_S + 1e-9, 1 / 512)
    lags = np.arange(-MAX_LAG_S, MAX_LAG_S + 1e-9, 0.001)
    tau = np.zeros(contacts.shape[0])
    for _ in range(ROUNDS):
        windows = np.array([np.interp(c + tau[k] + grid, t, z) for k, c in enumerate(contacts)])
        template = np.median(windows, axis=0)
        for k, c in enumerate(contacts):
            score = np.array([np.interp(c + lag + grid, t, z) @ template for lag in lags])
            tau[k] = lags[0] + 0.001 * _parabola(score, int(np.argmax(score)))
        tau -= np.median(tau)
    return contacts + tau


REFINEMENTS: dict[str, Callable[[np.ndarray, np.ndarray, np.ndarray], np.ndarray] | None] = {
    "none (the nested detector)": None,
    "impact peak": impact_peak,
    "template aligned": template_aligned,
}


#: The row whose refinement each fold chooses on its training subjects.
CHOSEN = "chosen in each fold"


@cache
def _refined(event: Any, subject: str, name: str) -> Any:
    """The detection of one subject with the fold's parameters, its contacts refined."""
    import gait_sections.uniss_shank as gv

    det = gv._detect(event, (), subject)
    refine = REFINEMENTS[name]
    if refine is None:
        return det
    moved: dict[tuple[str, float], float] = {}
    for side in ("left", "right"):
        ics = np.unique([x for a, b, s, _ in det.strides if s == side for x in (a, b)])
        if ics.shape[0]:
            t, env = _envelope(subject, side, dict(event))
            moved |= dict(zip([(side, c) for c in ics], refine(t, env, ics), strict=True))
    strides = [(moved[(s, a)], moved[(s, b)], s, ln) for a, b, s, ln in det.strides]
    contacts = np.unique([x for a, b, _, _ in strides for x in (a, b)])
    return gv.Detection(contacts, strides)


def section_uniss_shank_refine() -> None:
    """Held-out shank contacts per group with each refinement (see the module)."""
    import gait_sections.uniss_shank as gv

    print("### Shank contacts refined per stride, held out (UNISS-UNIGE)\n")
    names = [*REFINEMENTS, CHOSEN]
    held = {(n, g): Comparison() for n in names for g in gv.GROUPS}
    chosen = []
    for subject in UNISS_SUBJECTS:
        train = [s for s in UNISS_SUBJECTS if s != subject]
        event, _ = gv._choose_events(train, gv.NESTED_EVENT_GRID)
        best = min(REFINEMENTS, key=lambda n: gv._event_score(
            [gv.compare(s, _refined(event, s, n)) for s in train]))  # fmt: skip
        chosen.append([subject, best])
        for name, use in (*((n, n) for n in REFINEMENTS), (CHOSEN, best)):
            biases = [gv.compare(s, _refined(event, s, use)).metrics()["timing_bias_ms"]
                      for s in train]  # fmt: skip
            offset = float(np.median(biases)) / 1000.0
            held[(name, uniss_group(subject))].add(
                gv.compare(subject, _refined(event, subject, use), offset)
            )
    rows = []
    for g in gv.GROUPS:
        for name in names:
            m = held[(name, g)].metrics()
            rows.append([g, name, m["sensitivity_pct"], m["timing_bias_ms"], m["timing_sd_ms"],
                         m["duration_mae_ms"], int(m["n_strides"])])  # fmt: skip
    gv.table(["group", "refinement", "IC sensitivity %", "timing bias ms", "timing SD ms",
              "stride time MAE ms", "strides"], rows)  # fmt: skip
    for g in gv.GROUPS:
        e = 1000 * np.abs(np.asarray(held[(CHOSEN, g)].duration))
        print(f"{g}, chosen in each fold: stride-time |error| median {np.median(e):.1f} ms, "
              f"95th percentile {np.percentile(e, 95):.1f} ms\n")  # fmt: skip
    print("Refinement chosen per held-out subject (on the other six, by the nested score):\n")
    gv.table(["held out", "refinement"], chosen)

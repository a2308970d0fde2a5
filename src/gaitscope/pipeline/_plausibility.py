"""Physical plausibility of processed angles: one table of ranges per segment and angle.

Every orientation angle and knee angle of the catalogue is checked against the range a human
segment can physically take (GaitScope's conventions, docs/conventions.md: pitch positive when
the distal end or the toes swing forward/up, knee flexion positive when the knee bends). When
more than :data:`MAX_OUTSIDE` of the checked samples lie outside, the signal carries an
``implausible`` warning naming the range, the share outside and the values seen, so that a
clinician never reads a ±200° foot pitch without a word.

The ranges are deliberately wide: they separate *impossible* from *possible*, not typical from
atypical. Ranges marked ``while_moving`` apply only where the unit is moving
(:func:`moving_mask`: walking, running, any activity), because at rest the wearer may lie,
kneel or sit, where a segment legitimately points anywhere. Each entry states where its bounds
come from.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numba import njit
from numpy.typing import ArrayLike, NDArray

from gaitscope.pipeline._signal import SignalWarning

#: Largest share of the checked samples that may fall outside a range without a warning (the
#: 99 % criterion of issue 11: a few samples of an impact are not a wrong estimate).
MAX_OUTSIDE = 0.01
#: Window (s) and thresholds of :func:`moving_mask`.
MOVING_WINDOW_S = 2.0
MOVING_GYR_STD = 10.0  # °/s
MOVING_ACC_STD = 0.05  # g


@dataclass(frozen=True)
class PhysicalRange:
    """The range one angle of one segment kind can take, in degrees, and why.

    Attributes
    ----------
    segment
        Segment kind (``foot``, ``shank``, ``thigh``, ``trunk``) or ``knee``.
    angle
        ``pitch``, ``roll`` or ``flexion``.
    low, high
        Bounds in degrees (GaitScope's sign conventions).
    while_moving
        Check only the samples where the unit moves (see the module docstring).
    source
        Why these bounds (anatomy, gait data).
    """

    segment: str
    angle: str
    low: float
    high: float
    while_moving: bool
    source: str

    @property
    def label(self) -> str:
        """ "−15…140°"-style text of the bounds."""
        return f"{self.low:+g}…{self.high:+g}°".replace("-", "−")


#: The table. Adding a segment kind or angle is one entry here.
RANGES: tuple[PhysicalRange, ...] = (
    PhysicalRange(
        "knee",
        "flexion",
        -15.0,
        140.0,
        False,
        "Anatomical limits of the knee: hyperextension rarely passes 10° (genu recurvatum "
        "beyond 15° is pathological) and passive flexion stops near 140° (normal range of "
        "motion 0–135/140°, AAOS); walking uses about 0–70°.",
    ),
    PhysicalRange(
        "shank",
        "pitch",
        -90.0,
        90.0,
        True,
        "Walking swings the shank about 30° forward (terminal swing) and 50° back (pre-swing) "
        "of the vertical, running somewhat more; beyond ±90° the ankle would be above the knee "
        "while the leg moves.",
    ),
    PhysicalRange(
        "thigh",
        "pitch",
        -60.0,
        130.0,
        True,
        "Walking swings the thigh about 20° back and 30° forward; sitting or climbing brings it "
        "to +90–110°. Hip extension stops near 20–30° (a trunk lean adds a little) and flexion "
        "near 120–130° with the knee bent.",
    ),
    PhysicalRange(
        "foot",
        "pitch",
        -100.0,
        60.0,
        True,
        "Toes up is positive: heel strike +15…+30°, toe-off −50…−75° in walking and more in "
        "running (ankle plantarflexion ~50° on an inclined shank); the sole never turns further "
        "toes-up than +60° or past −100° while the foot moves.",
    ),
    PhysicalRange(
        "foot",
        "roll",
        -60.0,
        60.0,
        True,
        "Inversion/eversion of the foot (subtalar 20–30° / 10–20°) on a tilted shank keeps the "
        "sole within about ±45° of level while walking; ±60° leaves room for uneven ground.",
    ),
    PhysicalRange(
        "trunk",
        "pitch",
        -60.0,
        60.0,
        True,
        "Issue 11: an upright walker's trunk leans a few degrees, stooped gait some 30–45°; "
        "beyond ±60° while moving the wearer is not walking upright.",
    ),
    PhysicalRange(
        "trunk",
        "roll",
        -60.0,
        60.0,
        True,
        "Issue 11: lateral trunk sway in walking is a few degrees (pathological gait up to about "
        "20–30°); beyond ±60° while moving the wearer is not walking upright.",
    ),
)


def ranges_table() -> str:
    """The Markdown table of :data:`RANGES` (docs/pipeline.md embeds it; a test checks)."""
    lines = ["| segment | angle | range | checked | why |", "|---|---|---|---|---|"]
    for r in RANGES:
        when = "while moving" if r.while_moving else "always"
        lines.append(f"| {r.segment} | {r.angle} | {r.label} | {when} | {r.source} |")
    return "\n".join(lines)


def physical_range(segment: str, angle: str) -> PhysicalRange | None:
    """The table's entry for ``segment`` and ``angle``, or None when it has none."""
    return next((r for r in RANGES if r.segment == segment and r.angle == angle), None)


#: Block length (s) of :func:`moving_mask`'s running statistics (a quarter of the window).
MOVING_BLOCK_S = MOVING_WINDOW_S / 4


@njit(cache=True, nogil=True)
def _block_sums(x: NDArray[np.float64], block: int) -> NDArray[np.float64]:
    """(n_blocks, 4): count, shift, Σ(x − shift), Σ(x − shift)² of each block's finite samples
    (the shift, the block's first finite value, keeps the sums free of cancellation)."""
    n = x.shape[0]
    n_blocks = (n + block - 1) // block
    out = np.zeros((n_blocks, 4))
    for b in range(n_blocks):
        shift = np.nan
        for i in range(b * block, min(n, (b + 1) * block)):
            v = x[i]
            if v == v:
                if shift != shift:
                    shift = v
                d = v - shift
                out[b, 0] += 1.0
                out[b, 2] += d
                out[b, 3] += d * d
        out[b, 1] = shift if shift == shift else 0.0
    return out


def _moving_std(x: NDArray[np.float64], block: int, blocks: int) -> NDArray[np.float64]:
    """Standard deviation over ``blocks`` blocks of ``block`` samples centred on each sample's
    block (NaN samples left out): a block-wise running statistic, about a millisecond for an
    hour at 200 Hz."""
    n = x.shape[0]
    sums = _block_sums(np.ascontiguousarray(x, dtype=np.float64), block)
    count, shift, s1, s2 = sums.T
    ref = shift[0] if count.size else 0.0
    # re-express every block's sums about one common origin
    delta = shift - ref
    s2 = s2 + 2.0 * delta * s1 + count * delta * delta
    s1 = s1 + count * delta
    n_blocks = count.size
    half = blocks // 2
    c = np.cumsum(np.vstack([np.zeros(3), np.column_stack([count, s1, s2])]), axis=0)
    lo = np.clip(np.arange(n_blocks) - half, 0, n_blocks)
    hi = np.clip(np.arange(n_blocks) + blocks - half, 0, n_blocks)
    cnt, t1, t2 = (c[hi] - c[lo]).T
    with np.errstate(invalid="ignore", divide="ignore"):
        mean = t1 / cnt
        var = np.where(cnt > 1, t2 / cnt - mean * mean, 0.0)
    return np.repeat(np.sqrt(np.maximum(var, 0.0)), block)[:n]


def moving_mask(
    fs: float, gyr: list[ArrayLike] | None = None, acc: list[ArrayLike] | None = None
) -> NDArray[np.bool_] | None:
    """(N,) True where the unit moves: over a :data:`MOVING_WINDOW_S` window (four blocks
    centred on the sample's block), some gyroscope axis varies by more than
    :data:`MOVING_GYR_STD` °/s (without a gyroscope: some accelerometer axis by more than
    :data:`MOVING_ACC_STD` g). None without any gyroscope or accelerometer axis."""
    block = max(1, round(MOVING_BLOCK_S * fs))
    blocks = max(1, round(MOVING_WINDOW_S / MOVING_BLOCK_S))
    mask: NDArray[np.bool_] | None = None
    # the gyroscope alone when there is one: it moves with every activity the accelerometer
    # sees, and one sensor costs half the time
    sources = ((gyr, MOVING_GYR_STD),) if gyr else ((acc, MOVING_ACC_STD),)
    for axes, limit in sources:
        for axis in axes or []:
            moving = _moving_std(np.asarray(axis, dtype=np.float64), block, blocks) > limit
            mask = moving if mask is None else mask | moving
    return mask


@njit(cache=True, nogil=True)
def _range_counts(
    x: NDArray[np.floating], low: float, high: float, moving: NDArray[np.bool_], use_moving: bool
) -> tuple[int, int, float, float]:
    """One pass over ``x``: how many samples are checked (finite, and moving when
    ``use_moving``), how many of them lie in ``[low, high]``, and their smallest and largest
    value."""
    n = 0
    inside = 0
    lo = np.inf
    hi = -np.inf
    for i in range(x.shape[0]):
        v = np.float64(x[i])
        if not np.isfinite(v) or (use_moving and not moving[i]):
            continue
        n += 1
        if low <= v <= high:
            inside += 1
        lo = min(lo, v)
        hi = max(hi, v)
    return n, inside, lo, hi


def check_range(
    values: ArrayLike, rng: PhysicalRange, moving: NDArray[np.bool_] | None
) -> SignalWarning | None:
    """An ``implausible`` warning when over :data:`MAX_OUTSIDE` of the checked samples lie
    outside ``rng`` (NaN samples are not checked).

    One compiled pass per signal (it runs on every angle of the catalogue, after the units'
    parallel work): about 1 ms of CPU for an hour at 200 Hz, half the time of the ten array
    passes of the equivalent NumPy expression."""
    if rng.while_moving and moving is None:
        return None
    x = np.ascontiguousarray(values)  # one memory layout: one compiled kernel per dtype
    if x.dtype.kind != "f":
        x = x.astype(np.float64)
    mask = np.zeros(0, dtype=bool) if moving is None else np.asarray(moving, dtype=bool)
    # read-only views (no copy): one compiled kernel whether a caller's arrays are writeable
    x, mask = x.view(), mask.view()
    x.setflags(write=False)
    mask.setflags(write=False)
    n, inside, lo, hi = _range_counts(x, rng.low, rng.high, mask, rng.while_moving)
    if n == 0:
        return None
    share = 1.0 - inside / n
    if share <= MAX_OUTSIDE:
        return None
    where = "of the samples while moving" if rng.while_moving else "of the samples"
    return SignalWarning(
        "implausible",
        f"{rng.angle} outside the {rng.segment}'s physical range {rng.label} in "
        f"{100 * share:.1f} % {where} (values {lo:.0f}…{hi:.0f}°): not a "
        "possible posture there; do not interpret these values",
    )

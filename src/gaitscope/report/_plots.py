"""The report's plots as SVG text, drawn from the report model (shared by HTML and PDF).

Matplotlib's SVG backend with text as paths (``svg.fonttype: path``): the plots need no
font on the reader's machine and look the same everywhere; a fixed hash salt and no date
make the SVG of the same model byte-identical. Colours follow clinical gait analysis: left
red, right green; the second session of a comparison dashed.
"""

from __future__ import annotations

import io
from collections.abc import Iterator
from dataclasses import dataclass
from typing import Any

import numpy as np
from matplotlib import rc_context
from matplotlib.axes import Axes
from matplotlib.collections import PolyCollection
from matplotlib.figure import Figure

from gaitscope.report._model import Curve, Interval, MagneticTrace, ReportModel

SIDE_COLOURS = {"left": "#d62728", "right": "#2ca02c"}
TURN_SHADE = "#c7c7c7"
NORMATIVE_SHADE = "#e3e3e3"
DISTURBED_SHADE = "#ffbb78"
_RC: Any = {  # matplotlib's rcParams keys are typed as literals
    "svg.fonttype": "path",
    "svg.hashsalt": "gaitscope-report",
    "font.family": "DejaVu Sans",
    "font.size": 8,
    "axes.spines.top": False,
    "axes.spines.right": False,
    "axes.grid": True,
    "grid.color": "#e5e5e5",
    "grid.linewidth": 0.6,
}
#: Strides per side drawn as dots (more: as a line), and the pause that breaks the line (s).
MAX_DOTS = 600
MAX_STRIDE_GAP_S = 4.0
#: Plot widths (inches) of a full-width and a half-width figure.
FULL_W, HALF_W = 7.0, 3.4


@dataclass(frozen=True)
class Plot:
    """One SVG plot with its id (file name in the PDF build) and caption."""

    id: str
    title: str
    caption: str
    svg: str
    half: bool = False


def _svg(fig: Figure) -> str:
    buf = io.StringIO()
    fig.savefig(buf, format="svg", metadata={"Date": None, "Creator": None})
    text = buf.getvalue()
    return text[text.index("<svg") :]  # no XML prolog or DOCTYPE: inline in HTML


def _figure(
    width: float, height: float, left: float = 0.6, bottom: float = 0.42, top: float = 0.12
) -> Figure:
    """A figure with fixed margins in inches (matplotlib's constrained layout drew every
    figure twice: 40 % of the report's time)."""
    fig = Figure(figsize=(width, height))
    fig.subplots_adjust(
        left=left / width,
        right=1 - 0.12 / width,
        bottom=bottom / height,
        top=1 - top / height,
        hspace=0.12,
    )
    return fig


def _nan(values: list[float | None]) -> np.ndarray:
    return np.array([np.nan if v is None else v for v in values], dtype=float)


def _shade(ax: Axes, periods: list[Interval], colour: str, label: str | None) -> None:
    """Full-height bands over ``periods`` as one collection (one ``axvspan`` each took 8 ms:
    6 s for the 400 turns of an hour)."""
    if not periods:
        return
    boxes = [[(p.start_s, 0), (p.start_s, 1), (p.end_s, 1), (p.end_s, 0)] for p in periods]
    ax.add_collection(
        PolyCollection(boxes, facecolors=colour, alpha=0.45, linewidths=0, label=label,
                       transform=ax.get_xaxis_transform()),
        autolim=False,
    )  # fmt: skip


def _curve_plot(name: str, mine: list[Curve], theirs: list[Curve]) -> Plot:
    with rc_context(_RC):
        fig = _figure(HALF_W, 2.3)
        ax = fig.add_subplot()
        x = np.linspace(0, 100, len(mine[0].mean))
        band = mine[0].band
        if band is not None:
            ax.fill_between(x, band.low, band.high, color=NORMATIVE_SHADE, lw=0,
                            label=f"normative ({band.source})")  # fmt: skip
        for c in sorted(mine, key=lambda c: c.side):
            m, s = _nan(c.mean), _nan(c.sd)
            colour = SIDE_COLOURS[c.side]
            ax.fill_between(x, m - s, m + s, color=colour, alpha=0.18, lw=0)
            ax.plot(x, m, color=colour, lw=1.4, label=f"{c.side} (n={c.n_strides})")
        for c in sorted(theirs, key=lambda c: c.side):
            ax.plot(x, _nan(c.mean), color=SIDE_COLOURS[c.side], lw=1.1, ls="--",
                    label=f"{c.side}, other session")  # fmt: skip
        ax.set_xlim(0, 100)
        ax.set_xlabel("gait cycle [%]")
        ax.set_ylabel(f"{mine[0].label} [{mine[0].unit}]")
        ax.legend(loc="best", fontsize=6.5, frameon=False)
        svg = _svg(fig)
    caption = (f"{mine[0].label}: mean ± SD over the strides, initial contact to the next "
               f"(0–100 %).")  # fmt: skip
    if mine[0].band is not None:
        b = mine[0].band
        caption += f" Grey: the normative band ({b.stratum}; {b.source})."
    if theirs:
        caption += " Dashed: the other session's mean."
    return Plot(f"curve_{name}", mine[0].label, caption, svg, half=True)


def curve_plots(model: ReportModel) -> list[Plot]:
    """One plot per cycle curve (knee flexion, shank and thigh pitch, foot pitch, pressure
    cells), both sides overlaid, the other session dashed."""
    names: dict[str, list[Curve]] = {}
    for c in model.curves:
        names.setdefault(c.name, []).append(c)
    other = model.comparison.curves if model.comparison else []
    return [_curve_plot(n, cs, [c for c in other if c.name == n]) for n, cs in names.items()]


def stride_plot(model: ReportModel) -> Plot | None:
    """Stride time and stride length, stride by stride over the recording; turns shaded,
    bouts' starts marked, strides not measured as crosses at the axis."""
    if not model.strides:
        return None
    has_length = any(v is not None for s in model.strides for v in s.stride_length)
    rows = 2 if has_length else 1
    turns = [Interval(start_s=t.start_s, end_s=t.end_s) for t in model.turns]
    with rc_context(_RC):
        fig = _figure(FULL_W, 1.9 * rows + 0.3)
        axes = fig.subplots(rows, 1, sharex=True, squeeze=False)[:, 0]
        keys = (("stride_time", "stride time [s]"), ("stride_length", "stride length [m]"))
        for ax, (key, label) in zip(axes, keys, strict=False):
            _shade(ax, turns, TURN_SHADE, "turn")
            ax.vlines([b.start_s for b in model.bouts], 0, 1, colors="#555555", lw=0.6,
                      linestyles=":", transform=ax.get_xaxis_transform())  # fmt: skip
            for s in model.strides:
                t, v = np.array(s.time_s), _nan(getattr(s, key))
                if t.shape[0] <= MAX_DOTS:
                    ax.plot(t, v, ".", ms=2.5, color=SIDE_COLOURS[s.side], label=s.side)
                else:  # one path, broken at pauses: an hour's 3000 dots took seconds in SVG
                    gaps = np.flatnonzero(np.diff(t) > MAX_STRIDE_GAP_S) + 1
                    ax.plot(np.insert(t, gaps, np.nan), np.insert(v, gaps, np.nan), "-",
                            lw=0.5, color=SIDE_COLOURS[s.side], label=s.side)  # fmt: skip
                bad = np.array(s.excluded)
                if bad.any():
                    ax.plot(t[bad], np.full(bad.sum(), np.nanmin(v) if np.isfinite(v).any() else 0),
                            "x", ms=3, color="#7f7f7f", label="not measured")  # fmt: skip
            ax.set_ylabel(label)
        handles, labels = axes[0].get_legend_handles_labels()
        unique = dict(zip(labels, handles, strict=True))
        axes[0].legend(unique.values(), unique.keys(), loc="upper right", fontsize=6.5,
                       ncols=4, frameon=False)  # fmt: skip
        axes[-1].set_xlabel("time [s]")
        svg = _svg(fig)
    return Plot("strides", "Stride by stride",
                "Every stride's value at its initial contact; grey bands: turns; dotted lines: "
                "starts of walking bouts.", svg)  # fmt: skip


def asymmetry_plot(model: ReportModel) -> Plot | None:
    """Left and right means of the core parameters as bars, relative to their mean."""
    rows = [r for r in model.summary if r.core and r.left.mean is not None
            and r.right.mean is not None and r.both.mean]  # fmt: skip
    if not rows:
        return None
    with rc_context(_RC):
        fig = _figure(HALF_W, 0.28 * len(rows) + 0.9, left=1.45, top=0.32)
        ax = fig.add_subplot()
        y = np.arange(len(rows))
        for k, side in enumerate(("left", "right")):
            rel = [100 * (getattr(r, side).mean / r.both.mean - 1) for r in rows]
            ax.barh(y + (k - 0.5) * 0.38, rel, height=0.36, color=SIDE_COLOURS[side],
                    label=side)  # fmt: skip
        ax.set_yticks(y, [r.label for r in rows])
        ax.invert_yaxis()
        ax.axvline(0, color="#333333", lw=0.8)
        ax.set_xlabel("side mean relative to both sides [%]")
        # above the bars, never over them (the largest asymmetry's bar reached its corner)
        ax.legend(fontsize=6.5, frameon=False, loc="lower left", bbox_to_anchor=(0.0, 1.0),
                  ncols=2, borderaxespad=0.2)  # fmt: skip
        svg = _svg(fig)
    return Plot("asymmetry", "Left and right",
                "Each side's mean relative to the mean of both sides (0 = symmetric).", svg,
                half=True)  # fmt: skip


def magnetic_plots(model: ReportModel) -> Iterator[Plot]:
    """Per unit with a magnetometer: the field's norm and dip, disturbed periods shaded."""
    for trace in model.quality.magnetic:
        yield _magnetic_plot(trace, model.header.unit_name(trace.unit))


def _magnetic_plot(trace: MagneticTrace, name: str) -> Plot:
    with rc_context(_RC):
        fig = _figure(FULL_W, 2.6)
        ax_n, ax_d = fig.subplots(2, 1, sharex=True)
        t = np.array(trace.time_s)
        for ax, values, ref, label in (
            (ax_n, trace.norm, trace.reference_norm, f"field norm [{trace.norm_unit}]"),
            (ax_d, trace.dip_deg, trace.reference_dip_deg, "dip [deg]"),
        ):
            _shade(ax, trace.disturbed, DISTURBED_SHADE, "disturbed")
            ax.plot(t, _nan(values)[: t.shape[0]], color="#1f77b4", lw=0.8)
            ax.axhline(ref, color="#333333", lw=0.6, ls="--", label="median")
            ax.set_ylabel(label)
        ax_n.legend(fontsize=6.5, frameon=False, loc="upper right", ncols=2)
        ax_d.set_xlabel("time [s]")
        svg = _svg(fig)
    caption = (
        f"{name}: shaded where the norm departs more than {trace.norm_tolerance_pct:g} % "
        f"or the dip more than {trace.dip_tolerance_deg:g}° from their medians for at least "
        f"0.5 s ({trace.disturbed_s:.1f} s in all): heading is unreliable there."
    )
    return Plot(f"magnetic_{trace.unit}", f"Magnetic field, {name}", caption, svg)


def all_plots(model: ReportModel) -> dict[str, list[Plot]]:
    """Every plot of the report by section."""
    strides = stride_plot(model)
    asym = asymmetry_plot(model)
    return {
        "curves": curve_plots(model),
        "variability": [p for p in (strides, asym) if p is not None],
        "quality": list(magnetic_plots(model)),
    }

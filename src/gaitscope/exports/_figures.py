"""Rendering figure layouts with matplotlib: PNG, SVG, PDF (one page per figure), EPS,
TIFF (LZW-compressed) and JPEG.

Each figure of a layout becomes a ``rows × cols`` grid of plots sharing the time axis, with the
figure's title, legends naming every signal with its unit, y labels with units and
"Time (s)" under the bottom row. Long signals are drawn from a min–max decimation to about
two points per horizontal pixel, so an hour-long 3×3 figure renders in about a second.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import NDArray

from gaitscope._io import atomic_path
from gaitscope.exceptions import GaitScopeError
from gaitscope.exports._decimate import minmax_decimate
from gaitscope.layout import Figure, Layout

if TYPE_CHECKING:
    from matplotlib.figure import Figure as MplFigure

FIGURE_FORMATS = ("png", "svg", "pdf", "eps", "tiff", "jpg")
_ALIASES = {"jpeg": "jpg", "tif": "tiff"}


def figure_format(fmt: str) -> str:
    """Normalise a figure format name; raise naming the allowed ones."""
    f = _ALIASES.get(fmt.lower().lstrip("."), fmt.lower().lstrip("."))
    if f not in FIGURE_FORMATS:
        raise GaitScopeError(
            f"unknown figure format {fmt!r}; expected one of {', '.join(FIGURE_FORMATS)}"
        )
    return f


#: ``lookup(signal_id) -> (time_s, values, display_name, unit)``; raises for unknown ids.
SignalLookup = Callable[[str], tuple[NDArray[np.float64], NDArray[Any], str, str]]


def _draw(
    fig_spec: Figure, lookup: SignalLookup, size_in: tuple[float, float], dpi: float, title: str
) -> MplFigure:
    from matplotlib.figure import Figure as MplFigure

    fig = MplFigure(figsize=size_in, dpi=dpi, layout="constrained")
    axes = fig.subplots(fig_spec.rows, fig_spec.cols, sharex=True, squeeze=False)
    n_out = int(2 * size_in[0] * dpi / fig_spec.cols)
    fig.suptitle(title)
    for k, cell in enumerate(fig_spec.cells):
        ax = axes[k // fig_spec.cols][k % fig_spec.cols]
        units: list[str] = []
        for sid in cell:
            t, v, name, unit = lookup(sid)
            td, vd = minmax_decimate(t, v, n_out)
            ax.plot(td, vd, linewidth=0.8, label=f"{name} [{unit}]" if unit else name)
            if unit and unit not in units:
                units.append(unit)
        if cell:
            ax.legend(loc="upper right", fontsize="x-small", framealpha=0.8)
        else:
            ax.text(
                0.5, 0.5, "(empty)", ha="center", va="center", transform=ax.transAxes, color="0.6"
            )
        ax.set_ylabel(", ".join(units))
        ax.grid(True, linewidth=0.3, alpha=0.6)
        if k // fig_spec.cols == fig_spec.rows - 1:
            ax.set_xlabel("Time (s)")
    return fig


def _save(fig: MplFigure, path: Path, fmt: str, dpi: float) -> None:
    kwargs: dict[str, Any] = {"format": "jpeg" if fmt == "jpg" else fmt, "dpi": dpi}
    if fmt == "tiff":
        kwargs["pil_kwargs"] = {"compression": "tiff_lzw"}
    elif fmt == "jpg":
        kwargs["pil_kwargs"] = {"quality": 92}
    fig.savefig(path, **kwargs)


def render_layout(
    layout: Layout,
    lookup: SignalLookup,
    out: str | Path,
    fmt: str = "png",
    *,
    figures: Sequence[int] | None = None,
    size_in: tuple[float, float] = (11.69, 8.27),
    dpi: float = 150,
    title: str = "",
    overwrite: bool = True,
) -> list[Path]:
    """Render figures of ``layout``.

    Parameters
    ----------
    layout
        The layout; ``figures`` picks figure numbers (all when None).
    lookup
        ``lookup(signal_id) -> (time_s, values, display_name, unit)``; raises for unknown ids.
    out
        For PDF, the file to write (one page per figure). For other formats, a file when one
        figure is rendered, else a folder receiving ``figure_<N>.<ext>``.
    fmt
        png, svg, pdf, eps, tiff or jpg.
    size_in, dpi
        Page size in inches (A4 landscape by default) and resolution.
    title
        Prefix of each figure's title (e.g. the recording's file name).

    Returns
    -------
    The files written (each written atomically).
    """
    fmt = figure_format(fmt)
    chosen = [layout.figure(n) for n in figures] if figures else list(layout.figures)
    if not chosen:
        raise GaitScopeError("the layout has no figure to render")
    for f in chosen:
        for cell in f.cells:
            for sid in cell:
                lookup(sid)  # fail early, before writing anything
    if not (0 < dpi <= 1200) or not all(0 < s <= 100 for s in size_in):
        raise GaitScopeError("figure size must be 0-100 inches and dpi 1-1200")
    out = Path(out)

    def heading(f: Figure) -> str:
        return f"{title} — {f.title}" if title else f.title

    if fmt == "pdf":
        from matplotlib.backends.backend_pdf import PdfPages

        target = out if out.suffix.lower() == ".pdf" else out / "figures.pdf"
        with atomic_path(target, overwrite=overwrite) as tmp, PdfPages(tmp) as pdf:
            for f in chosen:
                pdf.savefig(_draw(f, lookup, size_in, dpi, heading(f)))
        return [target]
    if len(chosen) == 1 and out.suffix:
        targets = [out]
    else:
        targets = [out / f"figure_{f.number}.{fmt}" for f in chosen]
    for f, target in zip(chosen, targets, strict=True):
        with atomic_path(target, overwrite=overwrite) as tmp:
            _save(_draw(f, lookup, size_in, dpi, heading(f)), tmp, fmt, dpi)
    return targets
